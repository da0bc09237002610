// [body.speed] and [excitation] tables; see the header and docs/excitation.md.
#include "raceway/config/motion_config.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "raceway/io/signal_input.hpp"

namespace raceway::config {
namespace {

using units::Dimension;

std::string join_keys(std::initializer_list<std::string_view> keys) {
  std::string text;
  for (std::string_view k : keys) {
    if (!text.empty()) text += ", ";
    text += k;
  }
  return text;
}

// A key valid for some type but not the chosen one is told so, rather than "unknown key".
void reject_inapplicable(const TableReader& table, std::string_view type,
                         std::initializer_list<std::string_view> all_type_keys,
                         std::initializer_list<std::string_view> keys_of_type) {
  for (std::string_view key : all_type_keys) {
    if (!table.has(key)) continue;
    if (std::find(keys_of_type.begin(), keys_of_type.end(), key) != keys_of_type.end()) continue;
    table.fail(key, fmt::format("does not apply to type = \"{}\"", type),
               fmt::format("keys for type = \"{}\": {}", type, join_keys(keys_of_type)));
  }
}

// Report unknown keys (with a "did you mean") before any required key is found missing, so
// that a typo is named as such: accept this type's keys, then check the table.
void check_keys(TableReader& table, std::initializer_list<std::string_view> keys_of_type) {
  for (std::string_view key : keys_of_type) table.accept(key);
  table.finish();
}

// A required array of quantities with at least `min_size` values.
std::vector<double> required_list(TableReader& table, std::string_view key, Dimension dimension,
                                  size_t min_size, const std::string& example) {
  auto values = table.optional_quantity_list(key, dimension);
  if (!values) table.fail(key, "required key is missing", "an array, e.g. " + example);
  if (values->size() < min_size) {
    table.fail(key,
               fmt::format("has {} value{}, needs at least {}", values->size(),
                           values->size() == 1 ? "" : "s", min_size),
               "an array, e.g. " + example);
  }
  return *values;
}

void require_equal_length(const TableReader& table, std::string_view key_a, size_t size_a,
                          std::string_view key_b, size_t size_b) {
  if (size_a != size_b) {
    table.fail(key_b, fmt::format("has {} values but {} has {}", size_b, key_a, size_a),
               fmt::format("as many values as {}", key_a));
  }
}

// Strictly increasing values (and > lower_bound, or >= when `inclusive`), reported by element.
void require_increasing(const TableReader& table, std::string_view key,
                        const std::vector<double>& values, double lower_bound, bool inclusive,
                        std::string_view unit) {
  const std::string valid = fmt::format("values {} {} {}, strictly increasing",
                                        inclusive ? ">=" : ">", lower_bound, unit);
  for (size_t i = 0; i < values.size(); ++i) {
    const bool below = inclusive ? values[i] < lower_bound : values[i] <= lower_bound;
    if (below) {
      table.fail(key, fmt::format("element {} = {} {} is out of range", i + 1, values[i], unit),
                 valid);
    }
    if (i > 0 && !(values[i] > values[i - 1])) {
      table.fail(key,
                 fmt::format("element {} = {} {} is not greater than element {} = {} {}", i + 1,
                             values[i], unit, i, values[i - 1], unit),
                 valid);
    }
  }
}

double positive(TableReader& table, std::string_view key, Dimension dimension,
                const std::string& valid) {
  const double value = table.quantity(key, dimension);
  if (!(value > 0.0)) table.fail(key, "must be > 0", valid);
  return value;
}

// ----- CSV ---------------------------------------------------------------------------------

std::string trim(std::string_view text) {
  size_t begin = 0;
  size_t end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  std::string out(text.substr(begin, end - begin));
  if (out.size() >= 2 && out.front() == '"' && out.back() == '"')
    out = out.substr(1, out.size() - 2);
  return out;
}

std::vector<std::string> split_csv(std::string_view line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

struct CsvColumn {
  std::string name;  // text before "[unit]"
  std::string unit;  // text inside the brackets, "" = SI
};

CsvColumn parse_header_cell(const std::string& cell) {
  const size_t open = cell.find('[');
  const size_t close = cell.rfind(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return {cell, ""};
  return {trim(cell.substr(0, open)), trim(cell.substr(open + 1, close - open - 1))};
}

// Factor to SI of a header unit of `dimension`; "" is SI.
double header_unit_factor(const TableReader& table, const std::string& where,
                          const CsvColumn& column, Dimension dimension) {
  if (column.unit.empty()) return 1.0;
  try {
    return units::parse_quantity("1 " + column.unit, dimension);
  } catch (const std::invalid_argument& error) {
    table.fail("path",
               fmt::format("{}: unit [{}] of column '{}': {}", where, column.unit, column.name,
                           error.what()),
               fmt::format("a header such as \"time [s],acceleration [g]\" ({} units: {})",
                           units::dimension_name(dimension), units::accepted_units(dimension)));
  }
}

struct Record {
  std::vector<double> time;
  std::vector<double> acceleration;
  std::string path;  // the file read, absolute
};

// Any other signal file (.mat, WAV/FLAC, UFF 58, headerless text) through the one io entry
// point: `column` chooses the signal (a name or path; digits: a 1-based column or channel), the
// rate from the file or `sample_rate`, the unit from the file or `unit`.
Record read_acceleration_signal(TableReader& table, const std::string& resolved,
                                const std::optional<std::string>& column_name,
                                const std::optional<double>& sample_rate,
                                const std::optional<std::string>& unit) {
  io::SignalRequest request;
  if (column_name) {
    const bool digits =
        !column_name->empty() && std::all_of(column_name->begin(), column_name->end(),
                                             [](unsigned char c) { return std::isdigit(c) != 0; });
    if (digits && column_name->size() < 10) {
      request.column = static_cast<std::size_t>(std::stoul(*column_name));
    } else {
      request.signal = *column_name;
    }
  } else {
    request.column = 1;  // a mono recording, a one-record UFF file, a one-column text file
  }
  if (sample_rate) {
    if (!(*sample_rate > 0.0)) table.fail("sample_rate", "must be > 0", "a rate, e.g. \"20 kHz\"");
    request.sample_rate = *sample_rate;
  }
  io::SampledSignal signal;
  try {
    signal = io::read_signal_file(resolved, request);
  } catch (const InputError& error) {
    table.fail(error.key() == "sample rate" ? "sample_rate" : "column", error.what(),
               error.valid().empty() ? std::string("a signal of the file") : error.valid());
  }
  const std::string u = unit.value_or(signal.unit);
  if (u.empty()) {
    table.fail("unit", fmt::format("'{}' gives no unit for its samples", resolved),
               fmt::format("unit = \"g\" or \"m/s^2\" ({} units: {})",
                           units::dimension_name(Dimension::acceleration),
                           units::accepted_units(Dimension::acceleration)));
  }
  double factor = 1.0;
  try {
    factor = units::parse_quantity("1 " + u, Dimension::acceleration);
  } catch (const std::invalid_argument& error) {
    table.fail(
        "unit", fmt::format("unit '{}': {}", u, error.what()),
        std::string("an acceleration unit: ") + units::accepted_units(Dimension::acceleration));
  }
  Record record;
  record.path = std::filesystem::absolute(resolved).lexically_normal().string();
  record.time.resize(signal.values.size());
  record.acceleration.resize(signal.values.size());
  for (std::size_t i = 0; i < signal.values.size(); ++i) {
    record.time[i] = static_cast<double>(i) / signal.sample_rate;
    record.acceleration[i] = signal.values[i] * factor;
  }
  return record;
}

Record read_acceleration_csv(TableReader& table, const std::string& path,
                             const std::optional<std::string>& column_name,
                             const std::optional<double>& sample_rate,
                             const std::optional<std::string>& unit) {
  const std::filesystem::path case_dir = std::filesystem::path(table.file()).parent_path();
  const std::filesystem::path resolved =
      std::filesystem::path(path).is_absolute() ? std::filesystem::path(path) : case_dir / path;
  const std::string shown = resolved.string();
  const std::string valid_file =
      "a readable CSV file with a header such as \"time [s],acceleration [g]\"; a relative path "
      "is relative to the directory of " +
      table.file();
  std::error_code ec;
  if (!std::filesystem::exists(resolved, ec)) {
    table.fail("path", fmt::format("file '{}' does not exist", shown), valid_file);
  }
  if (std::filesystem::is_directory(resolved, ec)) {
    table.fail("path", fmt::format("'{}' is a directory", shown), valid_file);
  }
  std::ifstream in(resolved, std::ios::binary);
  if (!in) table.fail("path", fmt::format("cannot read file '{}'", shown), valid_file);
  // A headed CSV: read here (units from the header). Other files: the io layer; a headerless
  // text file only with its sample_rate (without, the header message below says what to add).
  std::optional<bool> header = true;  // an empty or unreadable file: the messages below
  try {
    header = io::text_has_header(shown);
  } catch (const InputError&) {
  }
  if (!header || (!*header && sample_rate)) {
    return read_acceleration_signal(table, shown, column_name, sample_rate, unit);
  }
  if (!*header) {
    table.fail("path", fmt::format("{}: the first line has numbers, not column names", shown),
               "a header line such as \"time [s],acceleration [g]\" before the data, or "
               "sample_rate and unit for a headerless record");
  }

  if ((sample_rate || unit) && *header) {
    table.fail(sample_rate ? "sample_rate" : "unit",
               "a CSV with a header takes its time and units from the header",
               "leave it out (header such as \"time [s],acceleration [g]\")");
  }

  // Header: the first line that is neither blank nor a '#' comment.
  std::string line;
  int line_number = 0;
  std::vector<CsvColumn> columns;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    for (const auto& cell : split_csv(text)) columns.push_back(parse_header_cell(cell));
    break;
  }
  if (columns.empty()) table.fail("path", fmt::format("file '{}' is empty", shown), valid_file);
  const std::string header_where = fmt::format("{} line {}", shown, line_number);
  for (const auto& c : columns) {
    char* end = nullptr;
    const std::string& n = c.name;
    std::strtod(n.c_str(), &end);
    if (!n.empty() && end == n.c_str() + n.size()) {
      table.fail("path",
                 fmt::format("{}: the first line has numbers, not column names", header_where),
                 "a header line such as \"time [s],acceleration [g]\" before the data, or "
                 "sample_rate and unit for a headerless record");
    }
  }
  std::string names;
  for (const auto& c : columns) names += (names.empty() ? "'" : ", '") + c.name + "'";

  // Time: the column named "time" (or "t"), else the first.
  size_t time_column = 0;
  for (size_t i = 0; i < columns.size(); ++i) {
    if (lower(columns[i].name) == "time" || lower(columns[i].name) == "t") {
      time_column = i;
      break;
    }
  }
  // Acceleration: the named column, else the only other one.
  size_t acceleration_column = 0;
  if (column_name) {
    bool found = false;
    for (size_t i = 0; i < columns.size() && !found; ++i) {
      if (lower(columns[i].name) == lower(*column_name)) {
        acceleration_column = i;
        found = true;
      }
    }
    if (!found) {
      table.fail("column", fmt::format("no column of that name in '{}'", shown),
                 "one of the header names: " + names);
    }
    if (acceleration_column == time_column) {
      table.fail("column", "names the time column", "the acceleration column, one of " + names);
    }
  } else {
    if (columns.size() != 2) {
      table.fail("column",
                 fmt::format("'{}' has {} columns; say which one is the acceleration", shown,
                             columns.size()),
                 "column = one of the header names: " + names);
    }
    acceleration_column = time_column == 0 ? 1 : 0;
  }
  const double time_factor =
      header_unit_factor(table, header_where, columns[time_column], Dimension::time);
  const double acceleration_factor = header_unit_factor(
      table, header_where, columns[acceleration_column], Dimension::acceleration);

  Record record;
  record.path = std::filesystem::absolute(resolved).lexically_normal().string();
  const size_t needed = std::max(time_column, acceleration_column) + 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    const auto cells = split_csv(text);
    const std::string where = fmt::format("{} line {}", shown, line_number);
    if (cells.size() < needed) {
      table.fail("path",
                 fmt::format("{}: {} values, the header has {} columns", where, cells.size(),
                             columns.size()),
                 "one value per header column on every line");
    }
    double values[2] = {0.0, 0.0};
    const size_t wanted[2] = {time_column, acceleration_column};
    for (int k = 0; k < 2; ++k) {
      const std::string& cell = cells[wanted[k]];
      const char* first = cell.data();
      const char* last = cell.data() + cell.size();
      const auto result = std::from_chars(first, last, values[k]);
      if (result.ec != std::errc() || result.ptr != last || !std::isfinite(values[k])) {
        table.fail("path",
                   fmt::format("{}: '{}' in column '{}' is not a number", where, cell,
                               columns[wanted[k]].name),
                   "decimal numbers such as 0.0125 or 1.5e-3");
      }
    }
    const double t = values[0] * time_factor;
    if (!record.time.empty() && !(t > record.time.back())) {
      table.fail("path",
                 fmt::format("{}: time {} s is not after the previous sample ({} s)", where, t,
                             record.time.back()),
                 "a strictly increasing time column");
    }
    record.time.push_back(t);
    record.acceleration.push_back(values[1] * acceleration_factor);
  }
  if (in.bad()) table.fail("path", fmt::format("error while reading '{}'", shown), valid_file);
  if (record.time.size() < 2) {
    table.fail("path",
               fmt::format("'{}' has {} data line{}", shown, record.time.size(),
                           record.time.size() == 1 ? "" : "s"),
               "at least 2 samples after the header");
  }
  return record;
}

}  // namespace

// ----- [body.speed] ------------------------------------------------------------------------

model::SpeedProfile read_speed_profile(TableReader& table, SpeedInput* input) {
  const std::initializer_list<std::string_view> all_keys = {"speed",     "start_speed", "end_speed",
                                                            "ramp_time", "start_time",  "time"};
  table.accept("type");
  if (!table.has("type")) table.finish(all_keys);  // a misspelt `type` is named as such
  const std::string type = table.choice("type", {"constant", "ramp", "table"});
  if (type == "constant") {
    reject_inapplicable(table, type, all_keys, {"speed"});
    check_keys(table, {"speed"});
    const double speed = table.quantity("speed", Dimension::angular_speed);
    table.finish();
    if (input != nullptr) {
      input->type = type;
      input->speed = speed;
    }
    return model::SpeedProfile::constant(speed);
  }
  if (type == "ramp") {
    reject_inapplicable(table, type, all_keys,
                        {"start_speed", "end_speed", "ramp_time", "start_time"});
    check_keys(table, {"start_speed", "end_speed", "ramp_time", "start_time"});
    const double start_speed = table.quantity_or("start_speed", Dimension::angular_speed, 0.0);
    const double end_speed = table.quantity("end_speed", Dimension::angular_speed);
    const double ramp_time =
        positive(table, "ramp_time", Dimension::time, "a duration > 0, e.g. \"20 ms\"");
    const double start_time = table.quantity_or("start_time", Dimension::time, 0.0);
    if (start_time < 0.0) table.fail("start_time", "must be >= 0", "a time >= 0 s");
    table.finish();
    if (input != nullptr) {
      input->type = type;
      input->start_speed = start_speed;
      input->end_speed = end_speed;
      input->ramp_time = ramp_time;
      input->start_time = start_time;
    }
    return model::SpeedProfile::ramp(start_speed, end_speed, ramp_time, start_time);
  }
  reject_inapplicable(table, type, all_keys, {"time", "speed"});
  check_keys(table, {"time", "speed"});
  std::vector<double> time =
      required_list(table, "time", Dimension::time, 2, "time = [0, \"20 ms\", 1.0]");
  std::vector<double> speed = required_list(table, "speed", Dimension::angular_speed, 2,
                                            "speed = [0, \"900 rpm\", \"900 rpm\"]");
  require_equal_length(table, "time", time.size(), "speed", speed.size());
  require_increasing(table, "time", time, 0.0, true, "s");
  table.finish();
  if (input != nullptr) {
    input->type = type;
    input->time = time;
    input->table_speed = speed;
  }
  return model::SpeedProfile::table(std::move(time), std::move(speed));
}

// ----- [excitation] ------------------------------------------------------------------------

// Base accelerations above 1e7 m/s^2 (1e6 g) are beyond any shaker or shock test (near-field
// pyroshock reaches ~1e5 g, NASA-STD-7003A) and only overflow the motion's integrals.
constexpr double kMaxBaseAcceleration = 1e7;
constexpr const char* kAccelerationLimitValid =
    "accelerations up to 1e7 m/s^2 (1e6 g); check the unit of the record or the value";

double bounded_acceleration(TableReader& table, const char* key, double value) {
  if (std::abs(value) > kMaxBaseAcceleration) {
    table.fail(key, fmt::format("{:.4g} m/s^2 is beyond any base motion", value),
               kAccelerationLimitValid);
  }
  return value;
}

ExcitationSpec read_excitation(TableReader& table, double duration, double sample_rate) {
  if (!(duration > 0.0) || !(sample_rate > 0.0)) {
    throw std::invalid_argument("read_excitation: duration and sample_rate must be > 0");
  }
  const std::initializer_list<std::string_view> all_keys = {"frequency",
                                                            "amplitude",
                                                            "phase",
                                                            "start_frequency",
                                                            "stop_frequency",
                                                            "octaves_per_minute",
                                                            "sweep",
                                                            "psd_frequency",
                                                            "psd",
                                                            "seed",
                                                            "rms",
                                                            "path",
                                                            "column",
                                                            "sample_rate",
                                                            "unit"};
  // A misspelt `type` or `direction` is named as such rather than as a missing key.
  table.accept("type");
  table.accept("direction");
  table.accept("fade_in");
  if (!table.has("type") || !table.has("direction")) table.finish(all_keys);
  // Start window on the base displacement (base_excitation.hpp), any type: read here, applied
  // by `start_at_rest` below once the motion (and so its lowest frequency) is known.
  const std::optional<double> fade_in = table.optional_quantity("fade_in", Dimension::time);
  if (fade_in && !(*fade_in >= 0.0)) {
    table.fail("fade_in", "must not be negative",
               "a time >= 0, e.g. \"0.15 s\" (0 starts in the steady motion)");
  }
  if (fade_in && *fade_in > duration) {
    table.fail("fade_in",
               fmt::format("the fade-in lasts {} s, longer than the run (simulation.duration = {} "
                           "s)",
                           *fade_in, duration),
               fmt::format("a fade-in <= {} s, or a longer simulation.duration", duration));
  }
  // Default: 3/f_min (issue 14: at least 3 periods of the lowest input frequency).
  const auto start_at_rest = [&](model::BaseExcitation motion, ExcitationInput& input) {
    const double length = fade_in.value_or(motion.default_fade_in());
    input.fade_in = length;
    return motion.with_fade_in(length);
  };
  const std::string type = table.choice("type", {"sine", "sweep", "random", "file"});
  const std::string direction = table.choice("direction", {"x", "y", "z"});
  const int axis = direction == "x" ? 0 : direction == "y" ? 1 : 2;
  const std::string amplitude_valid = "an acceleration > 0, e.g. \"2 g\" or 19.6 (m/s^2)";
  ExcitationInput as_read;  // the table as read, for resolved_config
  as_read.type = type;
  as_read.direction = direction;

  if (type == "sine") {
    reject_inapplicable(table, type, all_keys, {"frequency", "amplitude", "phase"});
    check_keys(table, {"frequency", "amplitude", "phase"});
    const double frequency =
        positive(table, "frequency", Dimension::frequency, "a frequency > 0, e.g. \"120 Hz\"");
    const double amplitude = bounded_acceleration(
        table, "amplitude", positive(table, "amplitude", Dimension::acceleration, amplitude_valid));
    const double phase = table.quantity_or("phase", Dimension::angle, 0.0);
    table.finish();
    as_read.frequency = frequency;
    as_read.amplitude = amplitude;
    as_read.phase = phase;
    auto motion = start_at_rest(model::BaseExcitation::sine(frequency, amplitude, phase), as_read);
    return {std::move(motion), axis, std::move(as_read)};
  }

  if (type == "sweep") {
    reject_inapplicable(
        table, type, all_keys,
        {"start_frequency", "stop_frequency", "octaves_per_minute", "sweep", "amplitude"});
    check_keys(table,
               {"start_frequency", "stop_frequency", "octaves_per_minute", "sweep", "amplitude"});
    const std::string f_valid = "a frequency > 0, e.g. \"20 Hz\"";
    const double start = positive(table, "start_frequency", Dimension::frequency, f_valid);
    const double stop = positive(table, "stop_frequency", Dimension::frequency, f_valid);
    if (start == stop) {
      table.fail("stop_frequency", "equals start_frequency",
                 "a stop frequency different from the start (above it for an upward sweep)");
    }
    const double rate = positive(table, "octaves_per_minute", Dimension::dimensionless,
                                 "a sweep rate > 0 in octave/min, e.g. 2");
    const auto sweep = table.optional_choice("sweep", {"up", "down"});
    const bool up = sweep ? *sweep == "up" : stop > start;
    if (up != (stop > start)) {
      table.fail("sweep",
                 fmt::format("an {} sweep needs start_frequency {} stop_frequency (given {} and "
                             "{} Hz)",
                             up ? "upward" : "downward", up ? "<" : ">", start, stop),
                 fmt::format("swap the frequencies (start_frequency = {} Hz, stop_frequency = {} "
                             "Hz), or sweep = \"{}\"",
                             stop, start, up ? "down" : "up"));
    }
    // The recorded response must resolve the sweep's highest frequency (issue 14, bad input).
    const double f_max = std::max(start, stop);
    if (!(f_max < 0.5 * sample_rate)) {
      table.fail(up ? "stop_frequency" : "start_frequency",
                 fmt::format("the sweep reaches {} Hz, not below the Nyquist frequency {} Hz of "
                             "the run's sample_rate = {} Hz",
                             f_max, 0.5 * sample_rate, sample_rate),
                 fmt::format("simulation.sample_rate > {} Hz (twice the sweep's highest "
                             "frequency), or a sweep ending below {} Hz",
                             2.0 * f_max, 0.5 * sample_rate));
    }
    // Asymptotic v, d need ε = R ln2/(60·2π f_min) ≤ 0.01 (base_excitation.hpp).
    const double f_min = std::min(start, stop);
    const double max_rate = 0.01 * 60.0 * 2.0 * std::numbers::pi * f_min / std::numbers::ln2;
    if (rate > max_rate) {
      table.fail("octaves_per_minute",
                 fmt::format("too fast for a sweep reaching down to {} Hz", f_min),
                 fmt::format("at most {:.4g} octave/min for this lowest frequency", max_rate));
    }
    const double amplitude = bounded_acceleration(
        table, "amplitude", positive(table, "amplitude", Dimension::acceleration, amplitude_valid));
    table.finish();
    as_read.amplitude = amplitude;
    as_read.start_frequency = start;
    as_read.stop_frequency = stop;
    as_read.octaves_per_minute = rate;
    as_read.sweep = up ? "up" : "down";
    auto motion =
        start_at_rest(model::BaseExcitation::sweep(
                          start, stop, rate,
                          up ? model::SweepDirection::up : model::SweepDirection::down, amplitude),
                      as_read);
    return {std::move(motion), axis, std::move(as_read)};
  }

  if (type == "random") {
    reject_inapplicable(table, type, all_keys, {"psd_frequency", "psd", "seed", "rms"});
    check_keys(table, {"psd_frequency", "psd", "seed", "rms"});
    std::vector<double> frequency = required_list(table, "psd_frequency", Dimension::frequency, 2,
                                                  "psd_frequency = [20, 100, 1000, 2000]");
    std::vector<double> psd =
        required_list(table, "psd", Dimension::acceleration_psd, 2,
                      "psd = [\"0.01 g^2/Hz\", \"0.1 g^2/Hz\", \"0.1 g^2/Hz\", \"0.02 g^2/Hz\"]");
    require_equal_length(table, "psd_frequency", frequency.size(), "psd", psd.size());
    require_increasing(table, "psd_frequency", frequency, 0.0, false, "Hz");
    bool any_positive = false;
    for (size_t i = 0; i < psd.size(); ++i) {
      if (psd[i] < 0.0) {
        table.fail("psd", fmt::format("element {} = {} (m/s^2)^2/Hz is negative", i + 1, psd[i]),
                   "PSD values >= 0, at least one > 0");
      }
      any_positive = any_positive || psd[i] > 0.0;
    }
    if (!any_positive)
      table.fail("psd", "all values are zero", "PSD values >= 0, at least one > 0");
    const double nyquist = 0.5 * sample_rate;
    if (!(frequency.back() < nyquist)) {
      table.fail("psd_frequency",
                 fmt::format("the PSD extends to {} Hz, not below the Nyquist frequency {} Hz of "
                             "the run's sample_rate = {} Hz",
                             frequency.back(), nyquist, sample_rate),
                 fmt::format("simulation.sample_rate > {} Hz (twice the highest PSD frequency), "
                             "or a PSD table ending below {} Hz",
                             2.0 * frequency.back(), nyquist));
    }
    const std::size_t samples = model::BaseExcitation::random_sample_count(
        frequency.front(), frequency.back(), duration, sample_rate);
    if (samples > model::BaseExcitation::max_random_samples) {
      table.fail("psd_frequency",
                 fmt::format("synthesising {} s up to {} Hz needs {} samples, above the limit {}",
                             duration, frequency.back(), samples,
                             model::BaseExcitation::max_random_samples),
                 "a shorter simulation.duration or a lower simulation.sample_rate");
    }
    const long long seed = table.optional_integer("seed").value_or(1);
    if (seed < 0) table.fail("seed", "must be >= 0", "an integer >= 0");
    if (const auto rms = table.optional_quantity("rms", Dimension::acceleration)) {
      if (!(*rms > 0.0))
        table.fail("rms", "must be > 0", "an RMS acceleration > 0, e.g. \"7.9 g\"");
      bounded_acceleration(table, "rms", *rms);
      // Scale the table shape: S → S·(rms/rms_table)².
      const double table_rms = model::AccelerationPsd(frequency, psd).rms();
      const double scale = (*rms / table_rms) * (*rms / table_rms);
      for (double& s : psd) s *= scale;
    } else {
      bounded_acceleration(table, "psd", model::AccelerationPsd(frequency, psd).rms());
    }
    table.finish();
    as_read.psd_frequency = frequency;
    as_read.psd = psd;
    as_read.seed = seed;
    try {
      auto motion = start_at_rest(
          model::BaseExcitation::random(std::move(frequency), std::move(psd), duration, sample_rate,
                                        static_cast<std::uint64_t>(seed)),
          as_read);
      return {std::move(motion), axis, std::move(as_read)};
    } catch (const std::invalid_argument& error) {
      table.fail("type", error.what());
    }
  }

  // type == "file"
  reject_inapplicable(table, type, all_keys, {"path", "column", "sample_rate", "unit"});
  check_keys(table, {"path", "column", "sample_rate", "unit"});
  const std::string path = table.string("path");
  const auto column = table.optional_string("column");
  const auto record_rate = table.optional_quantity("sample_rate", Dimension::frequency);
  const auto record_unit = table.optional_string("unit");
  table.finish();
  Record record = read_acceleration_csv(table, path, column, record_rate, record_unit);
  // A sample beyond any test (finding 19: a record of 1e300 g made the integrator fail, reported
  // as "cannot compute") is an input error naming the row.
  for (size_t i = 0; i < record.acceleration.size(); ++i) {
    if (std::abs(record.acceleration[i]) > kMaxBaseAcceleration) {
      table.fail("path",
                 fmt::format("{}: sample {} is {:.4g} m/s^2 ({:.4g} g), beyond {:.0e} m/s^2",
                             record.path, i + 1, record.acceleration[i],
                             record.acceleration[i] / 9.80665, kMaxBaseAcceleration),
                 kAccelerationLimitValid);
    }
  }
  as_read.path = record.path;
  as_read.column = column.value_or("");
  // Play the record from t = 0 of the run.
  const double first = record.time.front();
  for (double& t : record.time) t -= first;
  const double length = record.time.back();
  if (length < duration * (1.0 - 1e-9)) {
    table.fail(
        "path",
        fmt::format("the record lasts {} s, shorter than the run (simulation.duration = {} s)",
                    length, duration),
        "a record at least as long as the run, or a shorter simulation.duration");
  }
  auto motion = start_at_rest(
      model::BaseExcitation::samples(std::move(record.time), std::move(record.acceleration),
                                     std::filesystem::path(path).filename().string()),
      as_read);
  return {std::move(motion), axis, std::move(as_read)};
}

}  // namespace raceway::config
