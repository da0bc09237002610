// `raceway analyze FILE --signal NAME [--sample-rate R] [--spectrum | --psd | --envelope
// [--band LO HI] | --spectrogram | --stats] [--bearing B --speed S] [--json] [-o out.csv]`:
// spectra, envelope, labelled peaks and statistics of one recorded or measured signal
// (docs/analysis.md).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "cli_support.hpp"
#include "commands.hpp"
#include "raceway/config/catalogue.hpp"
#include "raceway/core/error.hpp"
#include "raceway/io/results_file.hpp"
#include "raceway/io/signal_input.hpp"
#include "raceway/kinematics/frequencies.hpp"
#include "raceway/signal/envelope.hpp"
#include "raceway/signal/orders.hpp"
#include "raceway/signal/peaks.hpp"
#include "raceway/signal/spectrum.hpp"
#include "raceway/signal/statistics.hpp"
#include "results_labelling.hpp"

namespace raceway::app {
namespace {

const SourceLocation command_line{"<command line>", 0};

struct Options {
  std::string file;
  std::string signal_name;
  std::string sample_rate;
  bool spectrum = false;
  bool psd = false;
  bool envelope = false;
  bool stats = false;
  bool spectrogram = false;
  bool orders = false;
  std::string speed_signal;
  std::string speed_unit;
  std::size_t samples_per_revolution = 0;
  std::vector<std::string> band;
  std::string bearing;
  std::string speed;
  std::string window;
  std::size_t segment_length = 0;
  double overlap = 0.5;
  std::size_t peak_count = 10;
  std::string min_frequency;
  std::string max_frequency;
  double tolerance = 0.01;
  std::size_t histogram_bins = 50;
  bool squared = false;
  bool json = false;
  std::string output;
};

// The file's shaft speed: the one scalar whose name ends in "RPM" (CWRU: X105RPM), in Hz.
std::optional<double> speed_from_file(const io::SampledSignal& signal) {
  std::optional<double> found;
  for (const auto& [key, value] : signal.scalars) {
    if (key.size() >= 3 && key.ends_with("RPM")) {
      if (found) return std::nullopt;  // ambiguous
      found = value / 60.0;
    }
  }
  return found;
}

// The natural frequencies a `raceway run` stored (root attributes natural_frequency_count and
// natural_frequency_<k> [Hz], docs/results.md), as named frequencies f_n1, f_n2, … for the labels;
// empty for other files.
std::vector<signal::NamedFrequency> natural_frequencies_from_file(const io::SampledSignal& signal) {
  std::vector<signal::NamedFrequency> named;
  const auto count = signal.scalars.find("natural_frequency_count");
  if (count == signal.scalars.end() || !(count->second >= 1.0)) return named;
  for (int k = 1; k <= static_cast<int>(count->second); ++k) {
    const auto f = signal.scalars.find(fmt::format("natural_frequency_{}", k));
    if (f != signal.scalars.end()) named.push_back({signal::natural_frequency_name(k), f->second});
  }
  return named;
}

// Wave passage frequencies a `raceway run` stored for the bearings' waviness (attributes
// wave_passage.<bearing>.<surface>.<order> [Hz]) as named frequencies "WPF_o(N=9)",
// "WPF_i(N=7)", "WPF_e(N=4)" (outer race, inner race, element).
std::vector<signal::NamedFrequency> wave_passage_from_file(const io::SampledSignal& signal) {
  std::vector<signal::NamedFrequency> named;
  const std::string prefix = "wave_passage.";
  for (const auto& [key, value] : signal.scalars) {
    if (key.rfind(prefix, 0) != 0) continue;
    const auto last = key.rfind('.');
    const auto before = key.rfind('.', last - 1);
    if (last == std::string::npos || before == std::string::npos || before < prefix.size())
      continue;
    const std::string surface = key.substr(before + 1, last - before - 1);
    const char tag = surface == "outer_race" ? 'o' : surface == "inner_race" ? 'i' : 'e';
    const std::string name = fmt::format("WPF_{}(N={})", tag, key.substr(last + 1));
    bool seen = false;  // two bearings with the same waviness give one label
    for (const auto& n : named) seen = seen || (n.name == name && n.frequency == value);
    if (!seen) named.push_back({name, value});
  }
  return named;
}

std::ofstream open_output(const std::string& path) {
  std::ofstream out(path);
  if (!out) {
    throw InputError(command_line, "-o", "\"" + path + "\"", "cannot create the file",
                     "a writable path, e.g. spectrum.csv");
  }
  return out;
}

void write_spectrum_csv(const std::string& path, const signal::Spectrum& s,
                        const std::string& column) {
  auto out = open_output(path);
  out << "frequency [Hz]," << column << "\n";
  for (std::size_t k = 0; k < s.value.size(); ++k) {
    out << fmt::format("{:.10g},{:.10g}\n", s.frequency[k], s.value[k]);
  }
  if (!out) throw InputError(command_line, "-o", "\"" + path + "\"", "write failed");
}

nlohmann::json statistics_json(const signal::SignalStatistics& s) {
  return {{"count", s.count},
          {"mean", s.mean},
          {"rms", s.rms},
          {"standard_deviation", s.standard_deviation},
          {"peak", s.peak},
          {"minimum", s.minimum},
          {"maximum", s.maximum},
          {"peak_to_peak", s.peak_to_peak},
          {"crest_factor", s.crest_factor},
          {"skewness", s.skewness},
          {"kurtosis", s.kurtosis},
          {"share_beyond_3_sigma", s.share_beyond_3_sigma}};
}

// --window value, or the analysis' default; InputError naming the option otherwise.
signal::Window window_option(const Options& o, const char* default_window) {
  try {
    return signal::parse_window(o.window.empty() ? default_window : o.window);
  } catch (const std::invalid_argument&) {
    throw InputError(command_line, "--window", "\"" + o.window + "\"", "unknown window",
                     "rectangular, hann, flattop");
  }
}

// --segment-length must fit in the record (0 = the analysis' default).
void check_segment_length(const Options& o, std::size_t samples) {
  if (o.segment_length == 1 || o.segment_length > samples) {
    throw InputError(command_line, "--segment-length", std::to_string(o.segment_length),
                     "does not fit the record",
                     fmt::format("2 to {} samples (the record length)", samples));
  }
}

// --orders: computed order tracking with the speed from --speed-signal (every sample) or a
// constant --speed / the file's *RPM scalar; peaks in orders, labelled at f_shaft = 1.
void run_orders(const Options& o, const io::SampledSignal& input) {
  std::vector<double> speed_hz;
  if (!o.speed_signal.empty()) {
    const auto speed = io::read_signal(o.file, o.speed_signal, input.sample_rate);
    const std::string unit = o.speed_unit.empty() ? speed.unit : o.speed_unit;
    if (unit.empty()) {
      throw InputError({o.file, 0}, "--speed-signal", o.speed_signal, "the file gives no unit",
                       "--speed-unit, e.g. rpm, rad/s or Hz (rev/s)");
    }
    const double to_hz =
        parse_option_quantity("1 " + unit, units::Dimension::angular_speed, "--speed-unit") /
        (2.0 * units::pi);
    speed_hz.resize(speed.values.size());
    for (std::size_t i = 0; i < speed_hz.size(); ++i) speed_hz[i] = speed.values[i] * to_hz;
  } else {
    double constant = 0.0;
    if (!o.speed.empty()) {
      constant = parse_option_quantity(o.speed, units::Dimension::angular_speed, "--speed") /
                 (2.0 * units::pi);
    } else if (const auto from_file = speed_from_file(input)) {
      constant = *from_file;
    } else {
      throw InputError(command_line, "--orders", "", "no shaft speed",
                       "--speed-signal NAME, --speed \"1797 rpm\" or a file with one *RPM scalar");
    }
    speed_hz.assign(input.values.size(), constant);
  }
  signal::OrderSpectrum orders;
  try {
    orders = signal::order_spectrum(input.values, input.sample_rate, speed_hz,
                                    {.samples_per_revolution = o.samples_per_revolution,
                                     .window = window_option(o, "flattop")});
  } catch (const std::invalid_argument& error) {
    throw InputError({o.file, 0}, "--signal", o.signal_name, error.what(),
                     "a positive shaft speed and a record of >= 2 revolutions");
  }
  auto peaks = signal::find_peaks(orders.spectrum, {.max_peaks = o.peak_count});
  double mean_shaft_hz = 0.0;
  for (double f : speed_hz) mean_shaft_hz += f / static_cast<double>(speed_hz.size());
  nlohmann::json j = {{"file", o.file},
                      {"signal", o.signal_name},
                      {"unit", input.unit},
                      {"sample_rate", input.sample_rate},
                      {"samples", input.values.size()},
                      {"analysis", "orders"},
                      {"revolutions", orders.revolutions},
                      {"samples_per_revolution", orders.samples_per_revolution},
                      {"resolution", orders.spectrum.resolution}};
  if (!o.bearing.empty()) {
    const auto bearing = config::resolve_bearing(o.bearing);
    signal::label_peaks(
        peaks, signal::fault_family_lines(kinematics::defect_frequencies(bearing, 1.0), 1.0),
        o.tolerance);
    j["bearing"] = bearing.name;
  }
  if (!o.output.empty()) {
    auto out = open_output(o.output);
    out << "order [1/rev]," << (input.unit.empty() ? "amplitude" : "amplitude [" + input.unit + "]")
        << "\n";
    for (std::size_t k = 0; k < orders.spectrum.value.size(); ++k) {
      out << fmt::format("{:.10g},{:.10g}\n", orders.spectrum.frequency[k],
                         orders.spectrum.value[k]);
    }
  }
  if (o.json) {
    j["peaks"] = nlohmann::json::array();
    for (const auto& p : peaks) {
      // `frequency`: the order at the mean shaft speed (exact for a constant speed).
      j["peaks"].push_back({{"order", p.frequency},
                            {"frequency", p.frequency * mean_shaft_hz},
                            {"amplitude", p.amplitude},
                            {"label", p.label}});
    }
    j["mean_shaft_hz"] = mean_shaft_hz;
    print_json(j);
    return;
  }
  fmt::print("{} / {}: {} samples at {:.6g} Hz, orders over {} revolutions (resolution {:.4g})\n",
             o.file, o.signal_name, input.values.size(), input.sample_rate, orders.revolutions,
             orders.spectrum.resolution);
  fmt::print("{:>10} {:>16}  {}\n", "order", "amplitude", "label");
  for (const auto& p : peaks)
    fmt::print("{:>10.4f} {:>16.6g}  {}\n", p.frequency, p.amplitude, p.label);
}

void run(const Options& o) {
  // Input.
  std::optional<double> rate;
  if (!o.sample_rate.empty()) {
    rate = parse_option_quantity(o.sample_rate, units::Dimension::frequency, "--sample-rate");
    if (!(*rate > 0.0)) {
      throw InputError(command_line, "--sample-rate", "\"" + o.sample_rate + "\"", "not positive",
                       "a sample rate > 0, e.g. \"12 kHz\"");
    }
  }
  const io::SampledSignal input = io::read_signal(o.file, o.signal_name, rate);
  const double fs = input.sample_rate;
  // Column headers carry the unit when the file gives one (.mat files do not).
  const std::string unit = input.unit;
  const auto with_unit = [&](const std::string& column, const std::string& u) {
    return u.empty() ? column : fmt::format("{} [{}]", column, u);
  };
  if (o.psd + o.envelope + o.stats + o.spectrum + o.spectrogram + o.orders > 1) {
    throw InputError(command_line, "analysis", "several", "choose one analysis",
                     "one of --spectrum, --psd, --envelope, --spectrogram, --orders, --stats");
  }
  if (o.orders) {
    run_orders(o, input);
    return;
  }
  if (!o.speed_signal.empty()) {
    throw InputError(command_line, "--speed-signal", o.speed_signal,
                     "a speed signal is used by the order analysis only", "--orders");
  }
  std::string analysis = o.psd           ? "psd"
                         : o.envelope    ? "envelope"
                         : o.stats       ? "stats"
                         : o.spectrogram ? "spectrogram"
                                         : "spectrum";
  if (!o.band.empty() && !o.envelope) {
    throw InputError(command_line, "--band", "\"" + o.band[0] + " " + o.band[1] + "\"",
                     "a band applies to the envelope only", "--envelope --band LO HI");
  }

  // Bearing and shaft speed for the labels.
  std::optional<geometry::BearingGeometry> bearing;
  double shaft_hz = 0.0;
  if (!o.bearing.empty()) {
    bearing = config::resolve_bearing(o.bearing);
    if (!o.speed.empty()) {
      shaft_hz = parse_option_quantity(o.speed, units::Dimension::angular_speed, "--speed") /
                 (2.0 * units::pi);
    } else if (const auto from_file = speed_from_file(input)) {
      shaft_hz = *from_file;
    } else {
      throw InputError(command_line, "--speed", "", "no shaft speed given and none in the file",
                       "--speed with a unit, e.g. \"1797 rpm\", or a file with one *RPM variable");
    }
    if (!(shaft_hz > 0.0)) {
      throw InputError(command_line, "--speed", "\"" + o.speed + "\"", "not positive",
                       "a shaft speed > 0, e.g. \"1797 rpm\"");
    }
  } else if (!o.speed.empty()) {
    throw InputError(command_line, "--speed", "\"" + o.speed + "\"",
                     "a speed labels peaks only together with a bearing", "--bearing B --speed S");
  } else if (input.scalars.count("complete") != 0) {
    // A Raceway results file knows its bearing and speed: the run's configuration and its
    // recorded speed channel label the peaks (as `raceway report` does).
    std::string why_not;
    const io::ResultsData data = io::read_results(o.file);
    const std::size_t n = data.time.size();
    if (const auto labelling = find_labelling(data, n, why_not)) {
      bearing = labelling->bearing;
      shaft_hz = labelling->shaft_hz;
    }
  }

  nlohmann::json j = {
      {"file", o.file},    {"signal", o.signal_name},        {"unit", input.unit},
      {"sample_rate", fs}, {"samples", input.values.size()}, {"analysis", analysis}};

  if (analysis == "stats") {
    const auto s = signal::compute_statistics(input.values);
    const auto h = signal::histogram(input.values, o.histogram_bins);
    if (!o.output.empty()) {
      auto out = open_output(o.output);
      out << with_unit("bin_low", unit) << "," << with_unit("bin_high", unit) << ",count\n";
      for (std::size_t b = 0; b < h.counts.size(); ++b) {
        out << fmt::format("{:.10g},{:.10g},{}\n", h.edges[b], h.edges[b + 1], h.counts[b]);
      }
    }
    if (o.json) {
      // The JSON of every analysis has its `peaks` (issue 6): here those of the amplitude
      // spectrum, next to the statistics and the histogram.
      j["statistics"] = statistics_json(s);
      j["histogram"] = {{"edges", h.edges}, {"counts", h.counts}};
      analysis = "spectrum";
    } else {
      fmt::print("{} / {}: {} samples at {:.6g} Hz\n", o.file, o.signal_name, s.count, fs);
      const auto row = [&](const char* label, double value, const std::string& u) {
        fmt::print("{:<22} {:>14.6g} {}\n", label, value, u);
      };
      row("mean", s.mean, unit);
      row("rms", s.rms, unit);
      row("standard deviation", s.standard_deviation, unit);
      row("peak", s.peak, unit);
      row("peak-to-peak", s.peak_to_peak, unit);
      row("crest factor", s.crest_factor, "");
      row("skewness", s.skewness, "");
      row("kurtosis", s.kurtosis, "(3 for Gaussian)");
      row("beyond 3 sigma", 100.0 * s.share_beyond_3_sigma, "% (0.27 % for Gaussian)");
      return;
    }
  }
  const bool stats_json = j.contains("statistics");

  // Spectrum of the chosen kind.
  check_segment_length(o, input.values.size());
  signal::Spectrum spectrum;
  std::string value_column;
  double min_frequency = 0.0;
  double max_frequency = 0.5 * fs;
  std::optional<signal::EnvelopeSpectrum> envelope;
  try {
    if (analysis == "spectrum") {
      const auto window = window_option(o, "flattop");
      spectrum = signal::amplitude_spectrum(input.values, fs, window);
      value_column = with_unit("amplitude", unit);
      j["window"] = signal::window_name(window);
    } else if (analysis == "spectrogram") {
      const auto window = window_option(o, "hann");
      const std::size_t length = o.segment_length == 0
                                     ? std::min<std::size_t>(1024, input.values.size())
                                     : o.segment_length;
      const auto stft = signal::spectrogram(
          input.values, fs, {.segment_length = length, .overlap = o.overlap, .window = window});
      // Peaks are those of the frame-averaged amplitude; the ridge is each frame's strongest bin.
      spectrum.resolution = stft.resolution;
      spectrum.frequency = stft.frequency;
      spectrum.value.assign(stft.bins(), 0.0);
      nlohmann::json ridge = nlohmann::json::array();
      for (std::size_t f = 0; f < stft.frames(); ++f) {
        std::size_t best = 1;
        for (std::size_t k = 0; k < stft.bins(); ++k) {
          const double a = stft.amplitude[f * stft.bins() + k];
          spectrum.value[k] += a / static_cast<double>(stft.frames());
          if (k > 0 && a > stft.amplitude[f * stft.bins() + best]) best = k;
        }
        ridge.push_back({{"time", stft.time[f]},
                         {"frequency", stft.frequency[best]},
                         {"amplitude", stft.amplitude[f * stft.bins() + best]}});
      }
      value_column = with_unit("mean_amplitude", unit);
      j["window"] = signal::window_name(window);
      j["segment_length"] = length;
      j["overlap"] = o.overlap;
      j["frames"] = stft.frames();
      j["ridge"] = std::move(ridge);
      if (!o.output.empty()) {
        auto out = open_output(o.output);
        out << "time [s],frequency [Hz]," << with_unit("amplitude", unit) << "\n";
        for (std::size_t f = 0; f < stft.frames(); ++f) {
          for (std::size_t k = 0; k < stft.bins(); ++k) {
            out << fmt::format("{:.10g},{:.10g},{:.10g}\n", stft.time[f], stft.frequency[k],
                               stft.amplitude[f * stft.bins() + k]);
          }
        }
      }
    } else if (analysis == "psd") {
      const auto window = window_option(o, "hann");
      spectrum = signal::welch_psd(
          input.values, fs,
          {.segment_length = o.segment_length, .overlap = o.overlap, .window = window});
      value_column = with_unit("psd", unit.empty() ? "1/Hz" : fmt::format("({})^2/Hz", unit));
      j["window"] = signal::window_name(window);
      j["segment_length"] = 2 * (spectrum.value.size() - 1);
      j["overlap"] = o.overlap;
    } else {
      signal::EnvelopeOptions options;
      options.window = window_option(o, "hann");
      options.squared = o.squared;
      if (!o.band.empty()) {
        const double lo = parse_option_quantity(o.band[0], units::Dimension::frequency, "--band");
        const double hi = parse_option_quantity(o.band[1], units::Dimension::frequency, "--band");
        if (!(lo >= 0.0 && hi > lo && hi <= 0.5 * fs)) {
          throw InputError(
              command_line, "--band", "\"" + o.band[0] + " " + o.band[1] + "\"",
              "not a band below Nyquist",
              fmt::format("0 <= LO < HI <= {:.6g} Hz (half the sample rate)", 0.5 * fs));
        }
        options.band = signal::FrequencyBand{lo, hi};
      }
      envelope = signal::envelope_spectrum(input.values, fs, options);
      spectrum = envelope->spectrum;
      value_column = with_unit(o.squared ? "squared_envelope_amplitude" : "envelope_amplitude",
                               unit.empty() ? "" : (o.squared ? "(" + unit + ")^2" : unit));
      // The envelope of a band of width B holds modulation frequencies below B; below 5 Hz is
      // the leakage of its mean and slow drift.
      min_frequency = 5.0;
      max_frequency = envelope->band.width();
      j["band"] = {{"low", envelope->band.low},
                   {"high", envelope->band.high},
                   {"automatic", envelope->band_automatic},
                   {"spectral_kurtosis", envelope->band_kurtosis}};
    }
  } catch (const std::invalid_argument& error) {
    throw InputError({o.file, 0}, "--signal", o.signal_name, error.what(),
                     "a longer record or other analysis options");
  }
  if (!o.min_frequency.empty()) {
    min_frequency =
        parse_option_quantity(o.min_frequency, units::Dimension::frequency, "--min-frequency");
  }
  if (!o.max_frequency.empty()) {
    max_frequency =
        parse_option_quantity(o.max_frequency, units::Dimension::frequency, "--max-frequency");
  }
  auto peaks = signal::find_peaks(
      spectrum,
      {.max_peaks = o.peak_count, .min_frequency = min_frequency, .max_frequency = max_frequency});
  // Labels: the bearing's fault families, and the run's natural frequencies behind them
  // (signal/peaks.hpp). Not in the envelope spectrum: it holds modulation frequencies, where a
  // resonance is no line.
  std::vector<signal::FamilyLine> family_lines;
  std::vector<signal::NamedFrequency> named = analysis == "envelope"
                                                  ? std::vector<signal::NamedFrequency>{}
                                                  : natural_frequencies_from_file(input);
  if (!named.empty()) {
    nlohmann::json natural = nlohmann::json::object();
    for (const auto& n : named) natural[n.name] = n.frequency;
    j["natural_frequencies"] = natural;
  }
  // Wave passage lines are lines in the envelope spectrum too (a ball meeting waves modulates
  // its load).
  if (const auto waves = wave_passage_from_file(input); !waves.empty()) {
    nlohmann::json wave = nlohmann::json::object();
    for (const auto& n : waves) wave[n.name] = n.frequency;
    j["wave_passage_frequencies"] = wave;
    named.insert(named.end(), waves.begin(), waves.end());
  }
  if (bearing) {
    const auto f = kinematics::defect_frequencies(*bearing, shaft_hz);
    family_lines = signal::fault_family_lines(f, shaft_hz);
    j["bearing"] = bearing->name;
    j["shaft_hz"] = shaft_hz;
    j["fault_frequencies"] = {{"f_shaft", shaft_hz}, {"ftf", f.ftf},
                              {"bpfo", f.bpfo},      {"bpfi", f.bpfi},
                              {"bsf", f.bsf},        {"element_defect", f.element_defect}};
  }
  if (bearing || !named.empty()) signal::label_peaks(peaks, family_lines, named, o.tolerance);
  if (!o.output.empty() && analysis != "spectrogram" && !stats_json) {
    write_spectrum_csv(o.output, spectrum, value_column);
  }

  if (o.json) {
    j["resolution"] = spectrum.resolution;
    j["peaks"] = nlohmann::json::array();
    for (const auto& p : peaks) {
      j["peaks"].push_back(
          {{"frequency", p.frequency}, {"amplitude", p.amplitude}, {"label", p.label}});
    }
    print_json(j);
    return;
  }
  fmt::print("{} / {}: {} samples at {:.6g} Hz, {} (resolution {:.4g} Hz)\n", o.file, o.signal_name,
             input.values.size(), fs, analysis, spectrum.resolution);
  if (envelope) {
    fmt::print("band {:.1f} - {:.1f} Hz ({}{})\n", envelope->band.low, envelope->band.high,
               envelope->band_automatic ? "fast kurtogram, spectral kurtosis " : "given",
               envelope->band_automatic ? fmt::format("{:.3g}", envelope->band_kurtosis) : "");
  }
  if (bearing) {
    fmt::print("{} at {:.4f} Hz shaft speed, labels within {:.3g} %\n", bearing->name, shaft_hz,
               100.0 * o.tolerance);
  }
  if (!named.empty()) {
    std::string list;
    for (const auto& n : named) list += fmt::format(" {} = {:.6g} Hz", n.name, n.frequency);
    fmt::print("named frequencies from the run:{}\n", list);
  }
  fmt::print("{:>14} {:>16}  {}\n", "frequency [Hz]", value_column, "label");
  for (const auto& p : peaks) {
    fmt::print("{:>14.4f} {:>16.6g}  {}\n", p.frequency, p.amplitude, p.label);
  }
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  static Options o;
  auto* cmd =
      app.add_subcommand("analyze",
                         "Spectrum, PSD, envelope, spectrogram, order spectrum or statistics "
                         "of one signal, peaks labelled by the bearing's fault families");
  cmd->add_option("FILE", o.file, "Raceway results (.h5/.csv), plain CSV or MATLAB .mat file")
      ->required();
  cmd->add_option("--signal", o.signal_name, "Signal (channel, column, variable) name")->required();
  cmd->add_option("--sample-rate", o.sample_rate,
                  "Sample rate, e.g. \"12 kHz\" (default: from the file's time column)");
  auto* spectrum = cmd->add_flag("--spectrum", o.spectrum, "Amplitude spectrum (default)");
  auto* psd = cmd->add_flag("--psd", o.psd, "Welch power spectral density [unit^2/Hz]");
  auto* envelope = cmd->add_flag("--envelope", o.envelope,
                                 "Envelope spectrum; band from the fast kurtogram unless --band");
  auto* stats = cmd->add_flag("--stats", o.stats, "Statistics and histogram");
  auto* orders = cmd->add_flag(
      "--orders", o.orders, "Order spectrum (computed order tracking) of a run-up or steady run");
  cmd->add_option("--speed-signal", o.speed_signal,
                  "Shaft speed signal in the same file, for --orders (every sample)");
  cmd->add_option("--speed-unit", o.speed_unit,
                  "Unit of --speed-signal when the file gives none (rpm, rad/s, Hz)");
  cmd->add_option("--samples-per-rev", o.samples_per_revolution,
                  "Angle-domain samples per revolution for --orders (default f_s / top speed)");
  auto* stft = cmd->add_flag("--spectrogram", o.spectrogram,
                             "Short-time amplitude spectrum (-o: time, frequency, amplitude)");
  cmd->add_option("--band", o.band, "Envelope band LO HI, e.g. --band \"2 kHz\" \"4 kHz\"")
      ->expected(2);
  cmd->add_option("--bearing", o.bearing, "Catalogue name or TOML file, for fault-family labels");
  cmd->add_option(
      "--speed", o.speed,
      "Shaft (inner-ring) speed, e.g. \"1797 rpm\" (default: the file's *RPM variable)");
  cmd->add_option("--window", o.window,
                  "rectangular, hann or flattop (default: flattop for --spectrum, else hann)");
  cmd->add_option("--segment-length", o.segment_length,
                  "Welch segment / spectrogram frame in samples (default 4096 / 1024)");
  cmd->add_option("--overlap", o.overlap, "Welch overlap fraction in [0, 1) (default 0.5)")
      ->check(CLI::Range(0.0, 0.999));
  cmd->add_option("--peaks", o.peak_count, "Number of peaks listed (default 10)");
  cmd->add_option("--min-frequency", o.min_frequency, "Lowest peak frequency (envelope: 5 Hz)");
  cmd->add_option("--max-frequency", o.max_frequency,
                  "Highest peak frequency (default: Nyquist; envelope: the band width)");
  cmd->add_option("--tolerance", o.tolerance, "Relative label tolerance (default 0.01)")
      ->check(CLI::Range(0.0, 0.5));
  cmd->add_option("--bins", o.histogram_bins, "Histogram bins for --stats (default 50)")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--squared", o.squared, "Spectrum of the squared envelope");
  cmd->add_flag("--json", o.json, "Print JSON (frequencies in Hz)");
  cmd->add_option("-o,--output", o.output, "Write the spectrum (or histogram) as CSV");
  spectrum->excludes(psd)->excludes(envelope)->excludes(stats)->excludes(stft);
  psd->excludes(envelope)->excludes(stats)->excludes(stft);
  envelope->excludes(stats)->excludes(stft);
  stats->excludes(stft);
  for (auto* other : {spectrum, psd, envelope, stats, stft}) orders->excludes(other);
  cmd->callback([] { run(o); });
}

}  // namespace raceway::app
