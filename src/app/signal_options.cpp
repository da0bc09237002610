#include "signal_options.hpp"

#include <fmt/core.h>

#include <cctype>
#include <cmath>
#include <cstdio>

#include "cli_support.hpp"
#include "raceway/core/error.hpp"
#include "raceway/core/units.hpp"

namespace raceway::app {

void add_signal_options(CLI::App& cmd, SignalOptions& o) {
  cmd.add_option("FILE", o.file,
                 "Measured or simulated data: .mat (v5/v7.3), WAV/FLAC, UFF 58, text/CSV, or "
                 "a Raceway results file (.h5/.csv)")
      ->required();
  cmd.add_option("--signal", o.signal,
                 "Signal: a variable or field path (bearing.gs, Y[Name=vibration_1].Data, "
                 "data{2}), a column or channel name, a UFF NODE:DIR");
  cmd.add_option("--column", o.column,
                 "1-based column of a text file, audio channel or UFF record (instead of "
                 "--signal)");
  cmd.add_option("--sample-rate", o.sample_rate,
                 "Sample rate, e.g. \"12 kHz\", or a .mat scalar field such as bearing.sr "
                 "(default: from the file)");
  cmd.add_option("--delimiter", o.delimiter,
                 "Text field separator: a character, tab, space, comma or semicolon (default: "
                 "detected)");
  cmd.add_option("--scale", o.scale,
                 "Calibration: multiply the samples and give them a unit, e.g. \"9.81 m/s^2\" "
                 "(audio: per unit of full scale)");
  cmd.add_flag("--list", o.list, "List the file's signals (path, length, class) and stop");
}

bool looks_like_field_path(const std::string& text) {
  return !text.empty() &&
         (std::isalpha(static_cast<unsigned char>(text.front())) || text.front() == '_') &&
         text.find(' ') == std::string::npos;
}

namespace {

std::optional<char> delimiter_option(const std::string& text) {
  if (text.empty()) return std::nullopt;
  if (text == "tab" || text == "\\t") return '\t';
  if (text == "space" || text == "blank" || text == "whitespace" || text == " ") return ' ';
  if (text == "comma") return ',';
  if (text == "semicolon") return ';';
  if (text.size() == 1 && !std::isalnum(static_cast<unsigned char>(text[0])) && text[0] != '.' &&
      text[0] != '-' && text[0] != '+') {
    return text[0];
  }
  throw InputError(command_line, "--delimiter", "\"" + text + "\"", "not a field separator",
                   "one character other than a digit, letter, '.', '+' or '-', or tab, space, "
                   "comma, semicolon");
}

}  // namespace

io::SampledSignal read_signal_options(const SignalOptions& o, const std::string& speed) {
  io::SignalRequest request;
  request.signal = o.signal;
  if (o.column > 0) request.column = o.column;
  if (o.column > 0 && !o.signal.empty()) {
    throw InputError(command_line, "--column", std::to_string(o.column),
                     "--signal and --column both choose the signal", "one of them");
  }
  request.delimiter = delimiter_option(o.delimiter);
  request.scale = o.scale;
  if (!o.sample_rate.empty()) {
    try {
      request.sample_rate = units::parse_quantity(o.sample_rate, units::Dimension::frequency);
    } catch (const std::invalid_argument& error) {
      if (!looks_like_field_path(o.sample_rate)) {
        throw InputError(command_line, "--sample-rate", "\"" + o.sample_rate + "\"", error.what(),
                         "a rate with a unit, e.g. \"12 kHz\", or a .mat field "
                         "path such as bearing.sr");
      }
      request.sample_rate_field = o.sample_rate;
    }
    if (request.sample_rate &&
        !(*request.sample_rate > 0.0 && std::isfinite(*request.sample_rate))) {
      throw InputError(command_line, "--sample-rate", "\"" + o.sample_rate + "\"", "not positive",
                       "a sample rate > 0, e.g. \"12 kHz\"");
    }
  }
  if (!speed.empty() && looks_like_field_path(speed)) request.scalar_fields.push_back(speed);
  io::SampledSignal signal = io::read_signal_file(o.file, request);
  // An incomplete Raceway results file is analysed as far as it goes, with a warning (issue 17
  // finding 23).
  const auto complete = signal.scalars.find("complete");
  if (complete != signal.scalars.end() && complete->second == 0.0) {
    fmt::print(stderr,
               "warning: {} is incomplete (complete = 0: the run stopped early or diverged); "
               "the record ends where the run stopped\n",
               o.file);
  } else if (o.file.size() >= 8 && o.file.ends_with(".partial")) {
    fmt::print(stderr,
               "warning: {} is a .partial file: a run still writing or interrupted; the record "
               "may end early\n",
               o.file);
  }
  return signal;
}

void print_signal_list(const SignalOptions& o, bool json) {
  const auto entries = io::list_signal_paths(o.file, delimiter_option(o.delimiter));
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& e : entries) {
      j.push_back({{"path", e.path}, {"length", e.length}, {"class", e.type}, {"note", e.note}});
    }
    print_json({{"file", o.file}, {"signals", j}});
    return;
  }
  if (entries.empty()) {
    fmt::print("{}: no numeric signals of >= 2 samples\n", o.file);
    return;
  }
  std::size_t width = 4;
  for (const auto& e : entries) width = std::max(width, e.path.size());
  fmt::print("{:<{}}  {:>10}  {:<14} {}\n", "path", width, "length", "class", "note");
  for (const auto& e : entries) {
    fmt::print("{:<{}}  {:>10}  {:<14} {}\n", e.path, width, e.length, e.type, e.note);
  }
}

}  // namespace raceway::app
