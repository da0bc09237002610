#include "raceway/run/accuracy.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "raceway/run/run_case.hpp"
#include "raceway/signal/peaks.hpp"
#include "raceway/signal/spectrum.hpp"
#include "raceway/signal/statistics.hpp"

namespace raceway::run {

std::vector<std::size_t> displacement_channels(const std::vector<io::Channel>& channels) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const std::string& d = channels[i].description;
    if (d == kAbsoluteDisplacement || d == kRelativeDisplacement) out.push_back(i);
  }
  return out;
}

SecondHalf::SecondHalf(std::vector<std::size_t> columns, double duration)
    : columns_(std::move(columns)), start_(0.5 * duration), values_(columns_.size()) {}

void SecondHalf::add(double t, std::span<const double> row) {
  if (t < start_) return;
  for (std::size_t k = 0; k < columns_.size(); ++k) values_[k].push_back(row[columns_[k]]);
}

namespace {

void check_comparable(const SecondHalf& run, const SecondHalf& reference) {
  if (run.columns() != reference.columns()) {
    throw std::invalid_argument("accuracy comparison: the runs record different channels");
  }
  for (std::size_t k = 0; k < run.columns().size(); ++k) {
    if (run.values()[k].size() != reference.values()[k].size()) {
      throw std::invalid_argument("accuracy comparison: the runs have different sample counts");
    }
  }
}

SignalError named(const std::vector<io::Channel>& channels, std::size_t column) {
  SignalError e;
  e.signal = channels[column].name;
  e.unit = channels[column].unit;
  return e;
}

double peak_to_peak(const std::vector<double>& v) {
  return v.empty() ? 0.0 : signal::compute_statistics(v).peak_to_peak;
}

}  // namespace

std::vector<SignalError> compare(const std::vector<io::Channel>& channels, const SecondHalf& run,
                                 const SecondHalf& reference) {
  check_comparable(run, reference);
  std::vector<SignalError> out;
  for (std::size_t k = 0; k < run.columns().size(); ++k) {
    const auto& a = run.values()[k];
    const auto& b = reference.values()[k];
    SignalError e = named(channels, run.columns()[k]);
    e.peak_to_peak = peak_to_peak(b);
    for (std::size_t i = 0; i < a.size(); ++i) {
      e.max_difference = std::max(e.max_difference, std::abs(a[i] - b[i]));
    }
    e.relative = e.peak_to_peak > 0.0     ? e.max_difference / e.peak_to_peak
                 : e.max_difference > 0.0 ? INFINITY
                                          : 0.0;
    out.push_back(e);
  }
  return out;
}

std::vector<SignalError> compare_statistics(const std::vector<io::Channel>& channels,
                                            const SecondHalf& run, const SecondHalf& reference,
                                            double sample_rate) {
  check_comparable(run, reference);
  std::vector<SignalError> out;
  for (std::size_t k = 0; k < run.columns().size(); ++k) {
    const auto& a = run.values()[k];
    const auto& b = reference.values()[k];
    SignalError& e = out.emplace_back(named(channels, run.columns()[k]));
    if (b.empty()) continue;
    const signal::SignalStatistics sa = signal::compute_statistics(a);
    const signal::SignalStatistics sb = signal::compute_statistics(b);
    e.peak_to_peak = sb.peak_to_peak;
    // RMS about the mean: the population standard deviation.
    e.max_difference = std::abs(sa.standard_deviation - sb.standard_deviation);
    e.relative = sb.standard_deviation > 0.0 ? e.max_difference / sb.standard_deviation : 0.0;
    if (b.size() < 8 || sb.standard_deviation == 0.0) continue;
    const signal::Spectrum spectrum_a = signal::amplitude_spectrum(a, sample_rate);
    const signal::Spectrum spectrum_b = signal::amplitude_spectrum(b, sample_rate);
    signal::PeakOptions options;
    options.max_peaks = 3;
    options.min_frequency = 2.0 * spectrum_b.resolution;  // past the DC leakage
    const std::vector<signal::Peak> peaks = signal::find_peaks(spectrum_b, options);
    for (const signal::Peak& p : peaks) {
      // Lines at the noise floor of a one-tone signal say nothing: only lines of at least 1 % of
      // the strongest count.
      if (!(p.amplitude > 0.0) || p.amplitude < 0.01 * peaks.front().amplitude) continue;
      double best = 0.0;
      const std::size_t last = std::min(p.bin + 1, spectrum_a.value.size() - 1);
      for (std::size_t j = p.bin > 0 ? p.bin - 1 : 0; j <= last; ++j) {
        best = std::max(best, spectrum_a.value[j]);
      }
      e.relative = std::max(e.relative, std::abs(best - p.amplitude) / p.amplitude);
    }
  }
  return out;
}

bool converges_pointwise(const model::System& system) {
  if (!system.gaps.empty()) return false;
  const auto kind = system.excitation.kind();
  if (system.excited &&
      (kind == model::ExcitationKind::random || kind == model::ExcitationKind::samples))
    return false;
  for (const auto& b : system.bearings) {
    if (!b.surface.pits.empty()) return false;
  }
  return true;
}

solver::Options tightened(const solver::Options& options, double output_interval, double factor) {
  solver::Options o = options;
  o.relative_tolerance /= factor;
  o.absolute_tolerance /= factor;
  o.vibration_tolerance /= factor;
  if (o.method == solver::Method::rk4) {  // no error control: a finer step (4th order)
    o.fixed_step =
        (o.fixed_step > 0.0 ? o.fixed_step : output_interval / 20.0) / std::pow(factor, 0.25);
  }
  return o;
}

std::vector<std::string> dynamic_range_warnings(const std::vector<io::Channel>& channels,
                                                const SecondHalf& record,
                                                const solver::Options& options) {
  std::vector<std::string> out;
  if (options.method == solver::Method::rk4) return out;  // fixed step: no tolerance
  const double tolerance = options.absolute_tolerance;
  for (std::size_t k = 0; k < record.columns().size(); ++k) {
    const double range = peak_to_peak(record.values()[k]);
    if (range > 0.0 && range < 100.0 * tolerance) {
      const io::Channel& c = channels[record.columns()[k]];
      out.push_back(fmt::format(
          "{}: its vibration ({:.3g} {} peak-to-peak over the second half) is below 100 x the "
          "absolute tolerance {:.3g} {}: it is not resolved; lower [simulation] "
          "absolute_tolerance{}",
          c.name, range, c.unit, tolerance, c.unit,
          options.error_control == solver::ErrorControl::absolute
              ? " or use error_control = \"vibration\""
              : ""));
    }
  }
  return out;
}

}  // namespace raceway::run
