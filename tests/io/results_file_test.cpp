// ResultsWriter / read_results: round trips in both formats, the .partial → final-name protocol,
// and the errors a user or the recorder can run into. The HDF5 layout of docs/results.md is
// checked with the raw HDF5 C API, independently of the reader.
#include "raceway/io/results_file.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "raceway/core/error.hpp"
#include "support/scratch_directory.hpp"

namespace raceway::io {
namespace {

namespace fs = std::filesystem;

using test::ScratchDirectory;

std::vector<Channel> shaft_channels() {
  return {{"shaft.x", "m", "shaft displacement along x (vertical)"},
          {"shaft.y", "m", ""},
          {"bearing_1.force.x", "N", "ring force, \"quoted\", with a comma"}};
}

RunMetadata example_metadata() {
  RunMetadata metadata;
  metadata.program_version = "raceway 0.1.0";
  metadata.config_path = "examples/thesis_5dof.toml";
  // Comment lines, quotes, a blank line and a trailing newline must all survive.
  metadata.config_text =
      "# thesis case\n[simulation]\nduration = \"0.5 s\"\n\nintegrator = \"arkode\"  # default\n";
  metadata.text_attributes = {{"integrator", "arkode"}, {"looks_numeric", "20000"}};
  metadata.numeric_attributes = {{"sample_rate", 20000.0}, {"relative_tolerance", 1e-6}};
  return metadata;
}

// Values that stress a text round trip: negative zero, subnormal, extremes, 17-digit
// fractions, infinities.
double sample_value(std::size_t row, std::size_t channel) {
  switch ((row + channel) % 7) {
    case 0: return std::sin(0.1 * static_cast<double>(row) + static_cast<double>(channel));
    case 1: return -0.0;
    case 2: return std::numeric_limits<double>::denorm_min() * static_cast<double>(row + 1);
    case 3: return -std::numeric_limits<double>::max();
    case 4: return 1.0 / 3.0 + 1e-9 * static_cast<double>(row);
    case 5: return row % 2 == 0 ? std::numeric_limits<double>::infinity() : 1e-300;
    default: return -std::numeric_limits<double>::infinity();
  }
}

double sample_time(std::size_t row) {
  return static_cast<double>(row) / 20000.0;
}

void write_samples(ResultsWriter& writer, std::size_t rows) {
  std::vector<double> values(writer.channel_count());
  for (std::size_t row = 0; row < rows; ++row) {
    for (std::size_t c = 0; c < values.size(); ++c) values[c] = sample_value(row, c);
    writer.append(sample_time(row), values);
  }
}

bool bit_identical(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool exists(const std::string& path) {
  return fs::exists(path);
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string format_name(const ::testing::TestParamInfo<ResultsFormat>& info) {
  return info.param == ResultsFormat::hdf5 ? "hdf5" : "csv";
}

class ResultsFormatTest : public ::testing::TestWithParam<ResultsFormat> {
 protected:
  ScratchDirectory scratch_;
  std::string path_ = scratch_.file(GetParam() == ResultsFormat::hdf5 ? "run.h5" : "run.csv");
};

// float32 storage: every sample reads back as the float nearest the double written, and
// NaN/inf stay what they are.
TEST_P(ResultsFormatTest, Float32SamplesReadBackAsTheNearestFloat) {
  {
    ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam(), 7,
                         SignalStorage{.float32 = true, .compress = false});
    write_samples(writer, 100);
    const double special[3] = {std::nan(""), INFINITY, 1e300};
    writer.append(100.0, special);
    writer.finish(true, "ok");
  }
  const ResultsData data = read_results(path_);
  ASSERT_EQ(data.time.size(), 101u);
  for (std::size_t row = 0; row < 100; ++row) {
    EXPECT_TRUE(bit_identical(data.time[row], sample_time(row))) << row;  // time stays float64
    for (std::size_t c = 0; c < 3; ++c) {
      // HDF5 stores the float itself; CSV its shortest text, which reads back as a double
      // that rounds to that same float.
      const float expected = static_cast<float>(sample_value(row, c));
      if (GetParam() == ResultsFormat::hdf5) {
        ASSERT_TRUE(bit_identical(data.values[c][row], static_cast<double>(expected))) << row;
      } else {
        ASSERT_EQ(static_cast<float>(data.values[c][row]), expected) << row << " " << c;
      }
    }
  }
  EXPECT_TRUE(std::isnan(data.values[0][100]));
  EXPECT_EQ(data.values[1][100], INFINITY);
  EXPECT_EQ(data.values[2][100], INFINITY);  // beyond float range (IEEE rounding)
}

// 7-row chunks: 100 rows cross 14 chunk boundaries and end in a partial chunk; 105 rows end
// exactly on one.
TEST_P(ResultsFormatTest, ValuesAndUnitsRoundTripBitIdenticalAcrossChunks) {
  for (const std::size_t rows : {std::size_t{100}, std::size_t{105}}) {
    {
      ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam(), 7);
      EXPECT_EQ(writer.channel_count(), 3u);
      write_samples(writer, rows);
      EXPECT_EQ(writer.rows(), rows);
      writer.finish(true, "ok");
    }
    const ResultsData data = read_results(path_);
    ASSERT_EQ(data.time.size(), rows);
    ASSERT_EQ(data.channels.size(), 3u);
    ASSERT_EQ(data.values.size(), 3u);
    const std::vector<Channel> expected = shaft_channels();
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(data.channels[c].name, expected[c].name);
      EXPECT_EQ(data.channels[c].unit, expected[c].unit);
      EXPECT_EQ(data.channels[c].description, expected[c].description);
      ASSERT_EQ(data.values[c].size(), rows);
    }
    std::size_t mismatches = 0;
    for (std::size_t row = 0; row < rows; ++row) {
      if (!bit_identical(data.time[row], sample_time(row))) ++mismatches;
      for (std::size_t c = 0; c < 3; ++c) {
        if (!bit_identical(data.values[c][row], sample_value(row, c))) {
          ++mismatches;
          ADD_FAILURE() << "row " << row << " channel " << c << ": " << data.values[c][row]
                        << " != " << sample_value(row, c);
        }
      }
    }
    EXPECT_EQ(mismatches, 0u) << "rows = " << rows;
    EXPECT_EQ(&data.signal("shaft.y"), &data.values[1]);
  }
}

TEST_P(ResultsFormatTest, NanIsRecordedAsNan) {
  {
    ResultsWriter writer(path_, {{"shaft.x", "m", ""}}, {}, GetParam(), 4);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    writer.append(0.0, std::vector<double>{1.0});
    writer.append(1e-4, std::vector<double>{nan});
    writer.finish(false, "diverged: NaN in state");
  }
  const ResultsData data = read_results(path_);
  ASSERT_EQ(data.time.size(), 2u);
  EXPECT_EQ(data.values[0][0], 1.0);
  EXPECT_TRUE(std::isnan(data.values[0][1]));
}

TEST_P(ResultsFormatTest, NoRowsStillGivesChannelsAndUnits) {
  {
    ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam());
    writer.finish(false, "diverged before the first output sample");
  }
  const ResultsData data = read_results(path_);
  EXPECT_TRUE(data.time.empty());
  ASSERT_EQ(data.channels.size(), 3u);
  EXPECT_EQ(data.channels[2].unit, "N");
  EXPECT_TRUE(data.values[2].empty());
}

TEST_P(ResultsFormatTest, AttributesRoundTrip) {
  {
    ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam(), 16);
    write_samples(writer, 40);
    // Late attributes: new keys, a replaced value, and a key that changes from text to number.
    writer.set_attribute("steps.accepted", 1234.0);
    writer.set_attribute("integrator", "cvode");
    writer.set_attribute("looks_numeric", 7.5);
    writer.set_attribute("note", "line one\nline \"two\"\ttabbed \\ backslash = sign");
    write_samples(writer, 3);
    writer.finish(true, "completed 0.5 s");
  }
  const ResultsData data = read_results(path_);
  const RunMetadata metadata = example_metadata();
  EXPECT_EQ(data.text_attributes.at("program_version"), metadata.program_version);
  EXPECT_EQ(data.text_attributes.at("config_path"), metadata.config_path);
  EXPECT_EQ(data.text_attributes.at("config_text"), metadata.config_text);
  EXPECT_EQ(data.text_attributes.at("status"), "completed 0.5 s");
  EXPECT_EQ(data.text_attributes.at("integrator"), "cvode");
  EXPECT_EQ(data.text_attributes.at("note"), "line one\nline \"two\"\ttabbed \\ backslash = sign");
  EXPECT_EQ(data.text_attributes.count("looks_numeric"), 0u);
  EXPECT_EQ(data.numeric_attributes.at("looks_numeric"), 7.5);
  EXPECT_EQ(data.numeric_attributes.at("complete"), 1.0);
  EXPECT_EQ(data.numeric_attributes.at("sample_rate"), 20000.0);
  EXPECT_EQ(data.numeric_attributes.at("relative_tolerance"), 1e-6);
  EXPECT_EQ(data.numeric_attributes.at("steps.accepted"), 1234.0);
  EXPECT_EQ(data.numeric_attributes.count("status"), 0u);
  EXPECT_EQ(data.text_attributes.count("complete"), 0u);
}

TEST_P(ResultsFormatTest, TextThatLooksNumericStaysText) {
  {
    ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam());
    writer.finish(true, "ok");
  }
  const ResultsData data = read_results(path_);
  EXPECT_EQ(data.text_attributes.at("looks_numeric"), "20000");
  EXPECT_EQ(data.numeric_attributes.count("looks_numeric"), 0u);
}

TEST_P(ResultsFormatTest, ConfigWithoutTrailingNewlineAndEmptyConfigRoundTrip) {
  for (const std::string& config : {std::string("a = 1\nb = 2"), std::string()}) {
    RunMetadata metadata;
    metadata.config_text = config;
    {
      ResultsWriter writer(path_, shaft_channels(), metadata, GetParam());
      writer.finish(true, "ok");
    }
    EXPECT_EQ(read_results(path_).text_attributes.at("config_text"), config);
  }
}

TEST_P(ResultsFormatTest, DestroyedWithoutFinishLeavesNoFile) {
  {
    ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam(), 8);
    write_samples(writer, 30);  // several chunks already on disk
    EXPECT_TRUE(exists(path_ + ".partial"));
  }
  EXPECT_FALSE(exists(path_));
  EXPECT_FALSE(exists(path_ + ".partial"));

  // The same when an exception unwinds past the writer (the dynamics loop throwing).
  try {
    ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam(), 8);
    write_samples(writer, 30);
    throw std::runtime_error("integrator failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(exists(path_));
  EXPECT_FALSE(exists(path_ + ".partial"));
}

TEST_P(ResultsFormatTest, IncompleteRunIsKeptAndMarked) {
  const std::string message = "diverged at t = 0.0123 s: displacement of shaft.x > 1 m";
  {
    ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam(), 8);
    write_samples(writer, 20);
    writer.finish(false, message);
  }
  ASSERT_TRUE(exists(path_));
  EXPECT_FALSE(exists(path_ + ".partial"));
  const ResultsData data = read_results(path_);
  EXPECT_EQ(data.numeric_attributes.at("complete"), 0.0);
  EXPECT_EQ(data.text_attributes.at("status"), message);
  EXPECT_EQ(data.time.size(), 20u);
}

TEST_P(ResultsFormatTest, FinalNameAppearsOnlyInFinish) {
  // An older result under the final name stays intact until the new one replaces it.
  { std::ofstream(path_) << "previous results"; }
  ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam(), 8);
  write_samples(writer, 50);
  EXPECT_TRUE(exists(path_ + ".partial"));
  EXPECT_EQ(read_text_file(path_), "previous results");
  writer.finish(true, "ok");
  EXPECT_TRUE(exists(path_));
  EXPECT_FALSE(exists(path_ + ".partial"));
  EXPECT_EQ(read_results(path_).time.size(), 50u);
}

TEST_P(ResultsFormatTest, PartialFileIsReadableWhileRunning) {
  // After a chunk flush the .partial can be inspected (a long run, or one that was killed).
  ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam(), 10);
  write_samples(writer, 25);
  const ResultsData data = read_results(path_ + ".partial");
  EXPECT_EQ(data.time.size(), 20u);  // two full chunks; five rows still buffered
  EXPECT_EQ(data.numeric_attributes.at("complete"), 0.0);
  EXPECT_EQ(data.text_attributes.at("status"), "running");
  writer.finish(true, "ok");
}

TEST_P(ResultsFormatTest, MissingDirectoryGivesInputErrorNamingThePath) {
  const std::string path = scratch_.file("no_such_directory/run.out");
  try {
    ResultsWriter writer(path, shaft_channels(), example_metadata(), GetParam());
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("does not exist"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(exists(path + ".partial"));
}

TEST_P(ResultsFormatTest, WrongNumberOfValuesThrowsInvalidArgument) {
  ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam());
  EXPECT_THROW(writer.append(0.0, std::vector<double>{1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(writer.append(0.0, std::vector<double>{1.0, 2.0, 3.0, 4.0}), std::invalid_argument);
  EXPECT_EQ(writer.rows(), 0u);
  writer.append(0.0, std::vector<double>{1.0, 2.0, 3.0});
  EXPECT_EQ(writer.rows(), 1u);
  writer.finish(true, "ok");
}

TEST_P(ResultsFormatTest, UseAfterFinishIsALogicError) {
  ResultsWriter writer(path_, shaft_channels(), example_metadata(), GetParam());
  writer.finish(true, "ok");
  EXPECT_THROW(writer.append(0.0, std::vector<double>{1.0, 2.0, 3.0}), std::logic_error);
  EXPECT_THROW(writer.set_attribute("late", 1.0), std::logic_error);
  EXPECT_THROW(writer.finish(true, "again"), std::logic_error);
  EXPECT_TRUE(exists(path_));  // still there: the destructor of a finished writer keeps it
}

INSTANTIATE_TEST_SUITE_P(Results, ResultsFormatTest,
                         ::testing::Values(ResultsFormat::hdf5, ResultsFormat::csv), format_name);

TEST(ResultsWriter, RejectsBadChannelsKeysAndChunkSize) {
  const ScratchDirectory scratch;
  const std::string path = scratch.file("run.h5");
  const auto make = [&](std::vector<Channel> channels) {
    ResultsWriter writer(path, std::move(channels), {});
  };
  EXPECT_THROW(make({{"shaft.x", "m", ""}, {"shaft.x", "m", ""}}), std::invalid_argument);
  EXPECT_THROW(make({{"", "m", ""}}), std::invalid_argument);
  EXPECT_THROW(make({{"shaft/x", "m", ""}}), std::invalid_argument);
  EXPECT_THROW(make({{"shaft,x", "m", ""}}), std::invalid_argument);
  EXPECT_THROW(make({{"shaft.x", "", ""}}), std::invalid_argument);  // units always
  EXPECT_THROW(make({{"shaft.x", "m]", ""}}), std::invalid_argument);
  EXPECT_THROW(ResultsWriter(path, shaft_channels(), {}, ResultsFormat::hdf5, 0),
               std::invalid_argument);
  RunMetadata reserved;
  reserved.numeric_attributes = {{"complete", 1.0}};
  EXPECT_THROW(ResultsWriter(path, shaft_channels(), reserved), std::invalid_argument);
  EXPECT_FALSE(exists(path + ".partial"));

  ResultsWriter writer(path, shaft_channels(), {});
  EXPECT_THROW(writer.set_attribute("status", "mine"), std::invalid_argument);
  EXPECT_THROW(writer.set_attribute("has space", 1.0), std::invalid_argument);
  EXPECT_THROW(writer.set_attribute("", "x"), std::invalid_argument);
  writer.finish(true, "ok");
}

TEST(ResultsReader, UnknownSignalListsTheKnownOnes) {
  const ScratchDirectory scratch;
  const std::string path = scratch.file("run.h5");
  {
    ResultsWriter writer(path, shaft_channels(), {});
    writer.finish(true, "ok");
  }
  const ResultsData data = read_results(path);
  try {
    data.signal("shaft.z");
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("shaft.z"), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean shaft.x"), std::string::npos) << message;
    for (const Channel& channel : shaft_channels()) {
      EXPECT_NE(message.find(channel.name), std::string::npos) << message;
    }
  }
}

TEST(ResultsReader, MissingBrokenAndForeignFilesGiveInputErrors) {
  const ScratchDirectory scratch;
  const auto error_of = [](const std::string& path) -> std::string {
    try {
      read_results(path);
    } catch (const InputError& error) {
      return error.what();
    }
    return "no error";
  };
  const std::string missing = scratch.file("missing.h5");
  EXPECT_NE(error_of(missing).find("missing.h5: no such file"), std::string::npos);

  const std::string fake_h5 = scratch.file("fake.h5");
  std::ofstream(fake_h5) << "not hdf5";
  EXPECT_NE(error_of(fake_h5).find("not an HDF5 file"), std::string::npos) << error_of(fake_h5);

  const std::string short_row = scratch.file("short_row.csv");
  std::ofstream(short_row) << "# complete = 1\ntime [s],a [m],b [N]\n0,1,2\n1e-3,4\n";
  EXPECT_NE(error_of(short_row).find("short_row.csv:4: 2 values"), std::string::npos)
      << error_of(short_row);

  const std::string not_number = scratch.file("not_number.csv");
  std::ofstream(not_number) << "time [s],a [m]\n0,abc\n";
  EXPECT_NE(error_of(not_number).find("not_number.csv:2:"), std::string::npos)
      << error_of(not_number);

  const std::string no_time = scratch.file("no_time.csv");
  std::ofstream(no_time) << "t [s],a [m]\n0,1\n";
  EXPECT_NE(error_of(no_time).find("expected \"time [s]\""), std::string::npos)
      << error_of(no_time);

  // An HDF5 file that is not a results file.
  const std::string other_h5 = scratch.file("other.h5");
  const hid_t file = H5Fcreate(other_h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Fclose(file), 0);
  EXPECT_NE(error_of(other_h5).find("not a Raceway results file"), std::string::npos)
      << error_of(other_h5);
}

// --- The HDF5 layout of docs/results.md, checked with the HDF5 C API directly.

std::string string_attribute(hid_t object, const char* name) {
  const hid_t attribute = H5Aopen(object, name, H5P_DEFAULT);
  if (attribute < 0) return "<missing>";
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  char* data = nullptr;
  std::string value = "<unreadable>";
  if (H5Aread(attribute, type, &data) >= 0 && data != nullptr) value = data;
  H5free_memory(data);
  H5Tclose(type);
  H5Aclose(attribute);
  return value;
}

double numeric_attribute(hid_t object, const char* name) {
  const hid_t attribute = H5Aopen(object, name, H5P_DEFAULT);
  double value = std::numeric_limits<double>::quiet_NaN();
  if (attribute >= 0) H5Aread(attribute, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(attribute);
  return value;
}

// An extendible, chunked float64 dataset of `rows` samples; `deflated`: shuffle + gzip when the
// library has the filter, else no filter at all.
void expect_dataset(hid_t parent, const char* name, hsize_t rows, hsize_t chunk_rows,
                    bool deflated) {
  SCOPED_TRACE(name);
  const hid_t dataset = H5Dopen2(parent, name, H5P_DEFAULT);
  ASSERT_GE(dataset, 0);
  const hid_t type = H5Dget_type(dataset);
  EXPECT_GT(H5Tequal(type, H5T_IEEE_F64LE), 0);
  H5Tclose(type);
  const hid_t space = H5Dget_space(dataset);
  hsize_t dims[1] = {0};
  hsize_t max_dims[1] = {0};
  EXPECT_EQ(H5Sget_simple_extent_ndims(space), 1);
  H5Sget_simple_extent_dims(space, dims, max_dims);
  EXPECT_EQ(dims[0], rows);
  EXPECT_EQ(max_dims[0], H5S_UNLIMITED);
  H5Sclose(space);
  const hid_t creation = H5Dget_create_plist(dataset);
  EXPECT_EQ(H5Pget_layout(creation), H5D_CHUNKED);
  hsize_t chunk[1] = {0};
  EXPECT_EQ(H5Pget_chunk(creation, 1, chunk), 1);
  EXPECT_EQ(chunk[0], chunk_rows);
  if (!deflated || H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0) {
    EXPECT_EQ(H5Pget_nfilters(creation), 0);
  } else {
    EXPECT_GE(H5Pget_filter_by_id2(creation, H5Z_FILTER_SHUFFLE, nullptr, nullptr, nullptr, 0,
                                   nullptr, nullptr),
              0);
    unsigned flags = 0;
    std::size_t count = 1;
    unsigned level = 0;
    unsigned filter_config = 0;
    EXPECT_GE(H5Pget_filter_by_id2(creation, H5Z_FILTER_DEFLATE, &flags, &count, &level, 0, nullptr,
                                   &filter_config),
              0);
    EXPECT_GE(level, 1u);
    EXPECT_LE(level, 4u);
  }
  H5Pclose(creation);
  H5Dclose(dataset);
}

TEST(ResultsHdf5Layout, MatchesTheDocumentedLayout) {
  const ScratchDirectory scratch;
  const std::string path = scratch.file("run.h5");
  {
    ResultsWriter writer(path, shaft_channels(), example_metadata(), ResultsFormat::hdf5, 32);
    write_samples(writer, 70);
    writer.set_attribute("wall_time", 0.25);
    writer.finish(true, "ok");
  }
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(string_attribute(file, "program_version"), "raceway 0.1.0");
  EXPECT_EQ(string_attribute(file, "config_path"), "examples/thesis_5dof.toml");
  EXPECT_EQ(string_attribute(file, "config_text"), example_metadata().config_text);
  EXPECT_EQ(string_attribute(file, "status"), "ok");
  EXPECT_EQ(string_attribute(file, "integrator"), "arkode");
  EXPECT_EQ(numeric_attribute(file, "complete"), 1.0);
  EXPECT_EQ(numeric_attribute(file, "sample_rate"), 20000.0);
  EXPECT_EQ(numeric_attribute(file, "wall_time"), 0.25);

  expect_dataset(file, "time", 70, 32, true);
  const hid_t time = H5Dopen2(file, "time", H5P_DEFAULT);
  EXPECT_EQ(string_attribute(time, "unit"), "s");
  H5Dclose(time);

  const hid_t signals = H5Gopen2(file, "signals", H5P_DEFAULT);
  ASSERT_GE(signals, 0);
  for (const Channel& channel : shaft_channels()) {
    // Uncompressed: gzip costs 25-40x the write time for ~20 % (results_file.cpp).
    expect_dataset(signals, channel.name.c_str(), 70, 32, false);
    const hid_t dataset = H5Dopen2(signals, channel.name.c_str(), H5P_DEFAULT);
    EXPECT_EQ(string_attribute(dataset, "unit"), channel.unit);
    EXPECT_EQ(string_attribute(dataset, "description"), channel.description);
    H5Dclose(dataset);
  }
  H5Gclose(signals);
  H5Fclose(file);
}

// Variable-length string attributes: a configuration far beyond the 64 KiB an HDF5 compact
// attribute can hold (a long PSD or force table) is stored whole.
TEST(ResultsHdf5Layout, LargeConfigTextIsStoredWhole) {
  const ScratchDirectory scratch;
  const std::string path = scratch.file("run.h5");
  RunMetadata metadata;
  for (int i = 0; i < 10000; ++i) {
    metadata.config_text += "psd = [[" + std::to_string(i) + ", 1.0e-3]]  # row\n";
  }
  ASSERT_GT(metadata.config_text.size(), 200000u);
  {
    ResultsWriter writer(path, shaft_channels(), metadata);
    writer.finish(true, "ok");
  }
  EXPECT_EQ(read_results(path).text_attributes.at("config_text"), metadata.config_text);
}

// The CSV layout of docs/results.md, line by line.
TEST(ResultsCsvLayout, MatchesTheDocumentedLayout) {
  const ScratchDirectory scratch;
  const std::string path = scratch.file("run.csv");
  RunMetadata metadata;
  metadata.program_version = "raceway 0.1.0";
  metadata.config_path = "case.toml";
  metadata.config_text = "[simulation]\nduration = 0.1";
  metadata.numeric_attributes = {{"sample_rate", 20000}};
  {
    ResultsWriter writer(path, {{"shaft.x", "m", "vertical"}, {"shaft.y", "m", ""}}, metadata,
                         ResultsFormat::csv);
    writer.append(0.0, std::vector<double>{0.1, -2.5e-6});
    writer.append(5e-5, std::vector<double>{1.0 / 3.0, 0.0});
    writer.finish(true, "ok");
  }
  EXPECT_EQ(read_text_file(path),
            "# program_version = \"raceway 0.1.0\"\n"
            "# config_path = \"case.toml\"\n"
            "# complete = 0\n"
            "# status = \"running\"\n"
            "# sample_rate = 20000\n"
            "# description: shaft.x = \"vertical\"\n"
            "# config: [simulation]\n"
            "# config: duration = 0.1\n"
            "time [s],shaft.x [m],shaft.y [m]\n"
            "0,0.10000000000000001,-2.5000000000000002e-06\n"
            "5.0000000000000002e-05,0.33333333333333331,0\n"
            "# complete = 1\n"
            "# status = \"ok\"\n");
}

}  // namespace
}  // namespace raceway::io

namespace raceway::io {
namespace {

// Issue 14's figure: 50 s at 20 kHz of 5 float32 channels fits in < 25 MB (1e6 rows: 20 MB of
// samples + the compressed time axis); and compression (shuffle + gzip) keeps values exact and
// shrinks a smooth signal.
TEST(ResultsStorage, FiftySecondsOfFiveFloat32ChannelsFitIn25MB) {
  test::ScratchDirectory scratch;
  const std::vector<Channel> channels = {{"shaft.x", "m", "a"},
                                         {"shaft.y", "m", "b"},
                                         {"shaft.z", "m", "c"},
                                         {"upper.force.z", "N", "d"},
                                         {"lower.force.z", "N", "e"}};
  const std::size_t rows = 1000000;  // 50 s at 20 kHz
  for (const bool compress : {false, true}) {
    const std::string path = scratch.file(compress ? "packed.h5" : "plain.h5");
    {
      ResultsWriter writer(path, channels, example_metadata(), ResultsFormat::hdf5, 4096,
                           SignalStorage{.float32 = true, .compress = compress});
      std::array<double, 5> row{};
      for (std::size_t i = 0; i < rows; ++i) {
        const double t = static_cast<double>(i) / 20000.0;
        for (std::size_t c = 0; c < 5; ++c) row[c] = 1e-6 * std::sin(2.0 * 3.14159 * 280.0 * t + c);
        writer.append(t, row);
      }
      writer.finish(true, "ok");
    }
    const auto bytes = std::filesystem::file_size(path);
    EXPECT_LT(bytes, 25u * 1000u * 1000u) << path;
    if (compress) {
      EXPECT_LT(bytes, std::filesystem::file_size(scratch.file("plain.h5")));
      const ResultsData data = read_results(path);
      const double t = 123457.0 / 20000.0;
      EXPECT_EQ(
          data.values[2][123457],
          static_cast<double>(static_cast<float>(1e-6 * std::sin(2.0 * 3.14159 * 280.0 * t + 2))));
    }
  }
}

}  // namespace
}  // namespace raceway::io
