// read_signal / list_signals: Raceway results (HDF5, CSV), plain CSV with and without a time
// column, MATLAB .mat (the CWRU files, skipped when absent), and the errors a user can meet.
#include "raceway/io/signal_input.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "raceway/core/error.hpp"
#include "raceway/io/results_file.hpp"
#include "support/scratch_directory.hpp"
#include "support/test_paths.hpp"

namespace raceway::io {
namespace {

namespace fs = std::filesystem;

using test::ScratchDirectory;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// A Raceway results file (both formats): the signal, its unit and f_s from the time column.
TEST(SignalInput, ReadsRacewayResultsInBothFormats) {
  const ScratchDirectory dir;
  for (const auto format : {ResultsFormat::hdf5, ResultsFormat::csv}) {
    const std::string path = dir.file(format == ResultsFormat::hdf5 ? "run.h5" : "run.csv");
    {
      ResultsWriter writer(path, {{"housing.acceleration.y", "m/s^2", ""}, {"shaft.x", "m", ""}},
                           {}, format);
      for (int i = 0; i < 100; ++i) {
        const double values[] = {std::sin(0.1 * i), 1e-6 * i};
        writer.append(i / 2000.0, values);
      }
      writer.finish(true, "ok");
    }
    const auto signal = read_signal(path, "housing.acceleration.y");
    EXPECT_EQ(signal.unit, "m/s^2");
    ASSERT_EQ(signal.values.size(), 100u);
    EXPECT_NEAR(signal.values[7], std::sin(0.7), 1e-12);
    EXPECT_NEAR(signal.sample_rate, 2000.0, 2000.0 * 1e-9);
    EXPECT_EQ(list_signals(path), (std::vector<std::string>{"housing.acceleration.y", "shaft.x"}));
    EXPECT_THROW(read_signal(path, "housing.acceleration.z"), InputError);
  }
}

TEST(SignalInput, ReadsPlainCsvWithTimeColumnOrGivenRate) {
  const ScratchDirectory dir;
  const std::string with_time = dir.file("with_time.csv");
  write_text(with_time,
             "# rig 3\nt,accel [g],speed [rpm]\n0,0.5,1800\n0.001,-0.5,1800\n0.002,0.25,1801\n");
  const auto signal = read_signal(with_time, "accel");
  EXPECT_EQ(signal.unit, "g");
  EXPECT_NEAR(signal.sample_rate, 1000.0, 1e-6);
  EXPECT_EQ(signal.values, (std::vector<double>{0.5, -0.5, 0.25}));
  EXPECT_EQ(list_signals(with_time), (std::vector<std::string>{"accel", "speed"}));

  const std::string no_time = dir.file("no_time.csv");
  write_text(no_time, "DE,FE\n1,2\n3,4\n5,6\n");
  EXPECT_NEAR(read_signal(no_time, "FE", 12000.0).values[2], 6.0, 0.0);
  try {
    read_signal(no_time, "FE");
    FAIL() << "no sample rate accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("--sample-rate"), std::string::npos) << error.what();
  }
  try {
    read_signal(no_time, "BA", 12000.0);
    FAIL() << "unknown column accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.valid(), "DE, FE");
    EXPECT_EQ(error.where().file, no_time);
  }
}

TEST(SignalInput, RejectsBadCsv) {
  const ScratchDirectory dir;
  const std::string ragged = dir.file("ragged.csv");
  write_text(ragged, "t,a\n0,1\n0.1\n");
  try {
    read_signal(ragged, "a");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().line, 3);
  }
  const std::string uneven = dir.file("uneven.csv");
  write_text(uneven, "t,a\n0,1\n0.1,2\n0.3,3\n");
  EXPECT_THROW(read_signal(uneven, "a"), InputError);
  EXPECT_NO_THROW(read_signal(uneven, "a", 10.0));  // a given rate overrides the time column
  EXPECT_THROW(read_signal(dir.file("missing.csv"), "a"), InputError);
  EXPECT_THROW(read_signal(uneven, "a", -1.0), InputError);
}

std::string cwru_directory() {
  for (const std::string& dir : {std::string(RACEWAY_SOURCE_DIR) + "/../shared/data/cwru",
                                 std::string("/work/shared/data/cwru")}) {
    if (fs::exists(dir + "/IR007_0.mat")) return dir;
  }
  return {};
}

// CWRU IR007_0.mat (MATLAB v5): X105_DE_time (g), X105RPM = 1797 (README table).
TEST(SignalInput, ReadsMatlabFileOfCwru) {
  const std::string dir = cwru_directory();
  if (dir.empty())
    GTEST_SKIP() << "CWRU data not found at " << RACEWAY_SOURCE_DIR << "/../shared/data/cwru";
  const std::string path = dir + "/IR007_0.mat";
  const auto signal = read_signal(path, "X105_DE_time", 12000.0);
  EXPECT_GT(signal.values.size(), 100000u);  // ≈ 10 s at 12 kHz
  EXPECT_DOUBLE_EQ(signal.sample_rate, 12000.0);
  EXPECT_DOUBLE_EQ(signal.scalars.at("X105RPM"), 1797.0);
  const auto names = list_signals(path);
  EXPECT_NE(std::find(names.begin(), names.end(), "X105_FE_time"), names.end());
  try {
    read_signal(path, "X105_DE_time");
    FAIL() << "a .mat without a sample-rate variable needs --sample-rate";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("--sample-rate"), std::string::npos);
  }
  try {
    read_signal(path, "X106_DE_time", 12000.0);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(error.valid().find("X105_DE_time"), std::string::npos) << error.valid();
  }
}

}  // namespace
}  // namespace raceway::io
