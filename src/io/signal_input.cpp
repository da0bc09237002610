// Signal input for analysis: .mat (libmatio), Raceway results (io::read_results), plain CSV.
// See include/raceway/io/signal_input.hpp.
#include "raceway/io/signal_input.hpp"

#include <fmt/core.h>
#include <matio.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string_view>

#include "raceway/core/error.hpp"
#include "raceway/io/results_file.hpp"

namespace raceway::io {
namespace {

enum class Format { mat, results, plain_csv };

constexpr double kMaxSampleMagnitude = 1e100;

[[noreturn]] void fail(const std::string& path, const std::string& key, const std::string& value,
                       const std::string& problem, const std::string& valid = {}) {
  throw InputError({path, 0}, key, value, problem, valid);
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
    text.remove_suffix(1);
  }
  return text;
}

bool parse_number(std::string_view text, double& value) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    fields.push_back(trim(line.substr(begin, comma - begin)));
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return fields;
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

Format detect_format(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "file", path, "cannot open the file");
  char head[8] = {};
  in.read(head, sizeof head);
  const std::string_view start(head, static_cast<std::size_t>(in.gcount()));
  if (start.starts_with("MATLAB")) return Format::mat;
  if (start == std::string_view("\x89HDF\r\n\x1a\n", 8)) return Format::results;
  // Finding 21: a file named .h5 without the HDF5 signature was read as a CSV and its bytes
  // echoed; a binary file is never a CSV either.
  const std::string extension = lower(std::filesystem::path(path).extension().string());
  if (extension == ".h5" || extension == ".hdf5" || extension == ".hdf") {
    fail(path, "file", path, "not an HDF5 file (no HDF5 signature at its start)",
         "a Raceway results file written by `raceway run`");
  }
  {
    in.clear();
    in.seekg(0);
    char block[4096];
    in.read(block, sizeof block);
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      const auto byte = static_cast<unsigned char>(block[i]);
      if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') {
        fail(path, "file", path,
             fmt::format("a binary file (byte {} is 0x{:02x}), not a CSV, HDF5 or MATLAB file", i,
                         byte),
             "a Raceway results file, a MATLAB .mat file or a CSV text file");
      }
    }
  }
  // CSV: the first line that is neither empty nor a '#' comment is the header.
  in.clear();
  in.seekg(0);
  std::string line;
  while (std::getline(in, line)) {
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    const auto fields = split(text);
    return fields.front() == "time [s]" || fields.front() == "time" ? Format::results
                                                                    : Format::plain_csv;
  }
  fail(path, "file", path, "empty file: no header line",
       "a .mat file, a Raceway results file or a CSV with a header line");
}

// Δt from a time vector, checked uniform within 0.1 %.
double rate_from_time(const std::string& path, const std::vector<double>& time) {
  if (time.size() < 2) fail(path, "time", "", "fewer than 2 samples", "a signal of >= 2 samples");
  const double step = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  if (!(step > 0.0)) fail(path, "time", "", "time does not increase", "increasing sample times");
  for (std::size_t i = 1; i < time.size(); ++i) {
    const double dt = time[i] - time[i - 1];
    if (std::abs(dt - step) > 1e-3 * step) {
      fail(path, "time", fmt::format("step {} s at sample {}", dt, i),
           fmt::format("not uniformly sampled (mean step {} s)", step),
           "uniform sampling; resample the record or give --sample-rate");
    }
  }
  return 1.0 / step;
}

// ----- MATLAB .mat through libmatio

struct MatCloser {
  void operator()(mat_t* mat) const { Mat_Close(mat); }
};
struct VarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

std::size_t element_count(const matvar_t& var) {
  std::size_t count = 1;
  for (int d = 0; d < var.rank; ++d) count *= var.dims[d];
  return count;
}

bool is_real_numeric(const matvar_t& var) {
  return var.class_type >= MAT_C_DOUBLE && var.class_type <= MAT_C_UINT64 && !var.isComplex &&
         !var.isLogical;
}

bool is_vector(const matvar_t& var) {
  if (var.rank != 2) return false;
  return (var.dims[0] == 1 || var.dims[1] == 1) && element_count(var) >= 2;
}

std::vector<double> to_doubles(const matvar_t& var) {
  const std::size_t n = element_count(var);
  std::vector<double> out(n);
  const auto copy = [&](const auto* data) {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<double>(data[i]);
  };
  switch (var.class_type) {
    case MAT_C_DOUBLE: copy(static_cast<const double*>(var.data)); break;
    case MAT_C_SINGLE: copy(static_cast<const float*>(var.data)); break;
    case MAT_C_INT8: copy(static_cast<const std::int8_t*>(var.data)); break;
    case MAT_C_UINT8: copy(static_cast<const std::uint8_t*>(var.data)); break;
    case MAT_C_INT16: copy(static_cast<const std::int16_t*>(var.data)); break;
    case MAT_C_UINT16: copy(static_cast<const std::uint16_t*>(var.data)); break;
    case MAT_C_INT32: copy(static_cast<const std::int32_t*>(var.data)); break;
    case MAT_C_UINT32: copy(static_cast<const std::uint32_t*>(var.data)); break;
    case MAT_C_INT64: copy(static_cast<const std::int64_t*>(var.data)); break;
    case MAT_C_UINT64: copy(static_cast<const std::uint64_t*>(var.data)); break;
    default: break;
  }
  return out;
}

// Level-5 MAT files (MathWorks, "MAT-File Format", ch. 1): a 128-byte header, then data elements,
// each an 8-byte tag (type, byte count) or a 4-byte small element (count in the upper 16 bits).
// libmatio allocates what a tag declares before reading it (fuzz_signal_mat: 2 and 5 GB from a
// 600-byte file), so every top-level element, and every subelement of an uncompressed matrix,
// must fit in what encloses it. Compressed elements are bounded by the variable-size check of
// scan_mat.
void check_mat_elements(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 128 || bytes.compare(124, 2, std::string("\x00\x01", 2)) != 0) return;
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  const auto damaged = [&](std::size_t at, std::uint64_t declared, std::uint64_t room) {
    fail(path, "file", path,
         fmt::format("damaged .mat file: the element at byte {} declares {} bytes, {} remain", at,
                     declared, room),
         "an undamaged MATLAB .mat file");
  };
  constexpr std::uint32_t mi_matrix = 14;
  std::size_t at = 128;
  while (at + 8 <= bytes.size()) {
    const std::uint32_t type = u32(at);
    const std::uint64_t size = u32(at + 4);
    const std::uint64_t room = bytes.size() - at - 8;
    if (size > room) damaged(at, size, room);
    if (type == mi_matrix) {
      std::size_t sub = at + 8;
      const std::size_t end = at + 8 + static_cast<std::size_t>(size);
      while (sub + 4 <= end) {
        const std::uint32_t word = u32(sub);
        if ((word >> 16) != 0) {  // small element: 4 bytes of data in the tag's second half
          sub += 8;
          continue;
        }
        if (sub + 8 > end) break;
        const std::uint64_t n = u32(sub + 4);
        if (n > end - sub - 8) damaged(sub, n, end - sub - 8);
        sub += 8 + static_cast<std::size_t>((n + 7) / 8 * 8);
      }
    }
    at += 8 + static_cast<std::size_t>(type == mi_matrix ? (size + 7) / 8 * 8 : size);
  }
}

MatFile open_mat(const std::string& path) {
  check_mat_elements(path);
  MatFile mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat) fail(path, "file", path, "cannot read as a MATLAB .mat file (damaged or unsupported)");
  return mat;
}

// Names of all variables (info only) and the values of the numeric scalars.
void scan_mat(const std::string& path, std::vector<std::string>* vectors,
              std::map<std::string, double>* scalars) {
  MatFile mat = open_mat(path);
  std::vector<std::string> scalar_names;
  std::error_code size_error;
  const double file_bytes = static_cast<double>(std::filesystem::file_size(path, size_error));
  while (MatVar info{Mat_VarReadNextInfo(mat.get())}) {
    if (info->name == nullptr || !is_real_numeric(*info)) continue;
    // Bounded before reading (fuzz_signal_mat: a flipped bit in a header declared 2 GB, which
    // libmatio allocated): the data must fit in the file, or in 1032 x the file when compressed
    // (deflate's largest ratio).
    double declared = static_cast<double>(Mat_SizeOfClass(info->class_type));
    for (int d = 0; d < info->rank; ++d) declared *= static_cast<double>(info->dims[d]);
    const double room =
        info->compression == MAT_COMPRESSION_NONE ? file_bytes : 1032.0 * file_bytes;
    if (!size_error && declared > room) {
      fail(path, "signal", info->name,
           fmt::format("the variable declares {:.4g} bytes of data, more than the {:.0f}-byte file "
                       "can hold: the file is damaged",
                       declared, file_bytes),
           "an undamaged .mat file");
    }
    if (vectors != nullptr && is_vector(*info)) vectors->emplace_back(info->name);
    if (element_count(*info) == 1) scalar_names.emplace_back(info->name);
  }
  if (scalars == nullptr) return;
  for (const auto& name : scalar_names) {
    MatVar var{Mat_VarRead(mat.get(), name.c_str())};
    if (var && var->data != nullptr) (*scalars)[name] = to_doubles(*var).front();
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? std::string("the file has no numeric vectors") : out;
}

SampledSignal read_mat(const std::string& path, const std::string& name,
                       std::optional<double> sample_rate) {
  SampledSignal signal;
  signal.path = path;
  signal.name = name;
  std::vector<std::string> vectors;
  scan_mat(path, &vectors, &signal.scalars);
  if (std::find(vectors.begin(), vectors.end(), name) == vectors.end()) {
    fail(path, "signal", name, "no such numeric vector in the .mat file", joined(vectors));
  }
  MatFile mat = open_mat(path);
  MatVar var{Mat_VarRead(mat.get(), name.c_str())};
  if (!var || var->data == nullptr) fail(path, "signal", name, "cannot read the variable's data");
  signal.values = to_doubles(*var);
  if (sample_rate) {
    signal.sample_rate = *sample_rate;
  } else {
    for (const char* key : {"fs", "Fs", "sample_rate", "sampling_rate"}) {
      const auto found = signal.scalars.find(key);
      if (found != signal.scalars.end()) signal.sample_rate = found->second;
    }
    if (!(signal.sample_rate > 0.0)) {
      fail(path, "sample rate", "", "the .mat file has no sample-rate variable (fs, sample_rate)",
           "give the sample rate, e.g. --sample-rate \"12 kHz\" (CWRU drive-end data)");
    }
  }
  return signal;
}

// ----- Raceway results and plain CSV

SampledSignal read_results_signal(const std::string& path, const std::string& name,
                                  std::optional<double> sample_rate) {
  const ResultsData data = read_results(path);
  SampledSignal signal;
  signal.path = path;
  signal.name = name;
  signal.values = data.signal(name);  // InputError with the nearest names if absent
  for (const auto& channel : data.channels) {
    if (channel.name == name) signal.unit = channel.unit;
  }
  signal.scalars = data.numeric_attributes;
  signal.sample_rate = sample_rate ? *sample_rate : rate_from_time(path, data.time);
  return signal;
}

struct PlainCsv {
  std::vector<std::string> names;
  std::vector<std::string> units;
  std::vector<std::vector<double>> columns;
};

PlainCsv read_plain_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "file", path, "cannot open the file");
  PlainCsv csv;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    const auto fields = split(text);
    if (csv.names.empty()) {
      double number = 0.0;
      if (parse_number(fields.front(), number)) {
        throw InputError({path, line_number}, "header", std::string(text),
                         "the first line is numbers, not column names",
                         "a header line such as \"time [s],acceleration [g]\"");
      }
      for (const auto field : fields) {
        const std::size_t bracket = field.rfind('[');
        if (!field.empty() && field.back() == ']' && bracket != std::string_view::npos) {
          csv.names.emplace_back(trim(field.substr(0, bracket)));
          csv.units.emplace_back(field.substr(bracket + 1, field.size() - bracket - 2));
        } else {
          csv.names.emplace_back(field);
          csv.units.emplace_back();
        }
      }
      for (std::size_t c = 1; c < csv.names.size(); ++c) {
        const auto first = std::find(csv.names.begin(), csv.names.begin() + c, csv.names[c]);
        if (first != csv.names.begin() + c) {
          throw InputError({path, line_number}, "header", csv.names[c],
                           fmt::format("columns {} and {} have the same name",
                                       first - csv.names.begin() + 1, c + 1),
                           "unique column names (which one is meant cannot be known)");
        }
      }
      csv.columns.resize(fields.size());
      continue;
    }
    if (fields.size() != csv.names.size()) {
      throw InputError(
          {path, line_number}, "row", std::string(text),
          fmt::format("{} values, the header has {} columns", fields.size(), csv.names.size()),
          "one number per column");
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double value = 0.0;
      if (!parse_number(fields[c], value)) {
        throw InputError({path, line_number}, csv.names[c], std::string(fields[c]), "not a number",
                         "a decimal number");
      }
      csv.columns[c].push_back(value);
    }
  }
  if (csv.names.empty()) fail(path, "header", "", "no header line", "a CSV with a header line");
  return csv;
}

std::optional<std::size_t> time_column(const PlainCsv& csv) {
  for (std::size_t c = 0; c < csv.names.size(); ++c) {
    const std::string name = lower(csv.names[c]);
    if ((name == "time" || name == "t") && (csv.units[c].empty() || csv.units[c] == "s")) return c;
  }
  return std::nullopt;
}

SampledSignal read_plain_csv_signal(const std::string& path, const std::string& name,
                                    std::optional<double> sample_rate) {
  PlainCsv csv = read_plain_csv(path);
  const auto time = time_column(csv);
  const auto found = std::find(csv.names.begin(), csv.names.end(), name);
  if (found == csv.names.end() ||
      (time && static_cast<std::size_t>(found - csv.names.begin()) == *time)) {
    std::vector<std::string> valid;
    for (std::size_t c = 0; c < csv.names.size(); ++c) {
      if (!time || c != *time) valid.push_back(csv.names[c]);
    }
    fail(path, "signal", name, "no such column", joined(valid));
  }
  const auto column = static_cast<std::size_t>(found - csv.names.begin());
  SampledSignal signal;
  signal.path = path;
  signal.name = name;
  signal.unit = csv.units[column];
  signal.values = std::move(csv.columns[column]);
  if (signal.values.size() < 2) fail(path, "signal", name, "fewer than 2 samples");
  if (sample_rate) {
    signal.sample_rate = *sample_rate;
  } else if (time) {
    signal.sample_rate = rate_from_time(path, csv.columns[*time]);
  } else {
    fail(path, "sample rate", "", "the CSV has no time column (\"time\" or \"t\", in s)",
         "a time column, or give the sample rate (--sample-rate)");
  }
  return signal;
}

}  // namespace

SampledSignal read_signal(const std::string& path, const std::string& name,
                          std::optional<double> sample_rate) {
  if (sample_rate && !(*sample_rate > 0.0 && std::isfinite(*sample_rate))) {
    fail(path, "sample rate", fmt::format("{}", *sample_rate), "not a positive sample rate",
         "a sample rate > 0 Hz");
  }
  SampledSignal signal;
  switch (detect_format(path)) {
    case Format::mat: signal = read_mat(path, name, sample_rate); break;
    case Format::results: signal = read_results_signal(path, name, sample_rate); break;
    case Format::plain_csv: signal = read_plain_csv_signal(path, name, sample_rate); break;
  }
  if (signal.values.size() < 2) fail(path, "signal", name, "fewer than 2 samples");
  for (std::size_t i = 0; i < signal.values.size(); ++i) {
    if (!std::isfinite(signal.values[i])) {
      fail(path, "signal", name, fmt::format("sample {} is not finite", i),
           "finite samples (a diverged run is analysed only up to its last finite sample)");
    }
    // Finding 15: +-1e300 samples gave rms = inf; beyond 1e100 their squares summed over any
    // record (power, rms, PSD) overflow, and no quantity in SI units is that large.
    if (std::abs(signal.values[i]) > kMaxSampleMagnitude) {
      fail(path, "signal", name,
           fmt::format("sample {} is {:.4g}, beyond +-{:.0e}", i, signal.values[i],
                       kMaxSampleMagnitude),
           "samples of magnitude <= 1e100 (check the file's unit or scaling)");
    }
  }
  return signal;
}

std::vector<std::string> list_signals(const std::string& path) {
  std::vector<std::string> names;
  switch (detect_format(path)) {
    case Format::mat: scan_mat(path, &names, nullptr); break;
    case Format::results:
      for (const auto& channel : read_results(path).channels) names.push_back(channel.name);
      break;
    case Format::plain_csv: {
      const PlainCsv csv = read_plain_csv(path);
      const auto time = time_column(csv);
      for (std::size_t c = 0; c < csv.names.size(); ++c) {
        if (!time || c != *time) names.push_back(csv.names[c]);
      }
      break;
    }
  }
  return names;
}

}  // namespace raceway::io
