// The signal-input options that `raceway analyze` and `raceway diagnose` share (issue 19):
// --signal, --column, --sample-rate (a quantity or a .mat field path), --delimiter, --scale and
// --list, and reading the file through io::read_signal_file with them. Kept in one place so that
// both commands read every format the same way (docs/measured_data.md).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "raceway/io/signal_input.hpp"

namespace raceway::app {

struct SignalOptions {
  std::string file;
  std::string signal;       ///< --signal: name, .mat field path, UFF NODE:DIR
  std::size_t column = 0;   ///< --column N (1-based; 0 = not given)
  std::string sample_rate;  ///< --sample-rate: "12 kHz", or a .mat scalar path
  std::string delimiter;    ///< --delimiter: one character, "tab", "space", "comma", "semicolon"
  std::string scale;        ///< --scale "9.81 m/s^2"
  bool list = false;        ///< --list: print the file's signals and stop
};

/// Register FILE, --signal, --column, --sample-rate, --delimiter, --scale and --list on `cmd`.
void add_signal_options(CLI::App& cmd, SignalOptions& o);

/// True when `text` reads as a .mat path rather than a quantity ("bearing.sr", "X097RPM").
bool looks_like_field_path(const std::string& text);

/// Read the signal the options choose; `speed` is the --speed option: when it is a field path
/// its value is read too (SampledSignal::scalars[speed]). Prints a warning for an incomplete
/// Raceway results file (complete = 0, or a .partial name). InputError naming the option.
io::SampledSignal read_signal_options(const SignalOptions& o, const std::string& speed = {});

/// --list: print every signal path with its length, class and note (JSON with `json`).
void print_signal_list(const SignalOptions& o, bool json);

}  // namespace raceway::app
