// Sweep response by a tracking filter; method and limits in
// include/raceway/signal/sweep_response.hpp.
#include "raceway/signal/sweep_response.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace raceway::signal {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// ln f of a point, the axis the half-power points are interpolated on.
double log_frequency(const SweepPoint& p) {
  return std::log(p.frequency);
}

// f where |H| crosses `level` between points a and b (|H| linear in ln f).
double crossing(const SweepPoint& a, const SweepPoint& b, double level) {
  const double s = (level - a.transmissibility) / (b.transmissibility - a.transmissibility);
  return std::exp(log_frequency(a) + s * (log_frequency(b) - log_frequency(a)));
}

}  // namespace

double SweepLaw::beta() const {
  const double magnitude = octaves_per_minute * std::numbers::ln2 / 60.0;
  return stop_hz > start_hz ? magnitude : -magnitude;
}

double SweepLaw::frequency(double t) const {
  return start_hz * std::exp(beta() * t);
}

double SweepLaw::phase(double t) const {
  const double b = beta();
  return kTwoPi * start_hz * std::expm1(b * t) / b;
}

double SweepLaw::time_at(double frequency_hz) const {
  return std::log(frequency_hz / start_hz) / beta();
}

double SweepLaw::duration() const {
  return 60.0 * std::abs(std::log2(stop_hz / start_hz)) / octaves_per_minute;
}

std::vector<Resonance> find_resonances(const std::vector<SweepPoint>& unordered) {
  std::vector<SweepPoint> p = unordered;
  std::sort(p.begin(), p.end(),
            [](const SweepPoint& a, const SweepPoint& b) { return a.frequency < b.frequency; });
  std::vector<Resonance> out;
  const std::size_t n = p.size();
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double top = p[k].transmissibility;
    if (!(top > p[k - 1].transmissibility && top >= p[k + 1].transmissibility)) continue;
    const double half = top / std::numbers::sqrt2;
    // Walk out on both sides to the half-power level; a higher value first means this is a
    // shoulder of a larger peak, not a resonance of its own.
    std::size_t lo = k;
    bool lower_found = false;
    while (lo > 0) {
      if (p[lo - 1].transmissibility > top) break;
      if (p[lo - 1].transmissibility <= half) {
        lower_found = true;
        break;
      }
      --lo;
    }
    std::size_t hi = k;
    bool upper_found = false;
    while (hi + 1 < n) {
      if (p[hi + 1].transmissibility > top) break;
      if (p[hi + 1].transmissibility <= half) {
        upper_found = true;
        break;
      }
      ++hi;
    }
    if (!lower_found || !upper_found) continue;
    Resonance r;
    // Peak frequency and height by a parabola through the three points in (ln f, ln|H|).
    const double x0 = log_frequency(p[k - 1]), x1 = log_frequency(p[k]),
                 x2 = log_frequency(p[k + 1]);
    const double y0 = std::log(p[k - 1].transmissibility), y1 = std::log(top),
                 y2 = std::log(p[k + 1].transmissibility);
    const double denominator = (x0 - x1) * (x0 - x2) * (x1 - x2);
    const double a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / denominator;
    const double b =
        (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / denominator;
    // Only on a smooth top (both neighbours above half power): next to a jump the parabola
    // would extrapolate over the cliff.
    const bool smooth = p[k - 1].transmissibility > half && p[k + 1].transmissibility > half;
    if (a < 0.0 && smooth) {
      const double xv = std::clamp(-b / (2.0 * a), x0, x2);
      r.frequency = std::exp(xv);
      r.peak = std::exp(y1 + a * (xv - x1) * (xv - x1) + (2.0 * a * x1 + b) * (xv - x1));
    } else {
      r.frequency = p[k].frequency;
      r.peak = top;
    }
    r.response = p[k].response;
    r.lower_half_power = crossing(p[lo - 1], p[lo], r.peak / std::numbers::sqrt2);
    r.upper_half_power = crossing(p[hi], p[hi + 1], r.peak / std::numbers::sqrt2);
    // The refined peak can lie above the grid maximum: its half-power level can then fall
    // outside [lo-1, lo] / [hi, hi+1]; the crossing is clamped to the segment in that case.
    r.lower_half_power = std::clamp(r.lower_half_power, p[lo - 1].frequency, p[lo].frequency);
    r.upper_half_power = std::clamp(r.upper_half_power, p[hi].frequency, p[hi + 1].frequency);
    r.q = r.frequency / (r.upper_half_power - r.lower_half_power);
    out.push_back(r);
  }
  return out;
}

SweepResponse sweep_response(std::span<const double> response, std::span<const double> input,
                             double sample_rate, const SweepLaw& law,
                             const SweepResponseOptions& options) {
  if (response.size() != input.size()) {
    throw std::invalid_argument("sweep response: response and input differ in length");
  }
  if (!(sample_rate > 0.0)) throw std::invalid_argument("sweep response: sample rate not > 0");
  if (!(law.start_hz > 0.0) || !(law.stop_hz > 0.0) || law.start_hz == law.stop_hz ||
      !(law.octaves_per_minute > 0.0)) {
    throw std::invalid_argument(
        "sweep response: not a sweep (frequencies > 0, different; rate > 0)");
  }
  if (!(options.cycles >= 2.0) || !(options.points_per_octave > 0.0) ||
      !(options.jump_ratio > 1.0)) {
    throw std::invalid_argument(
        "sweep response: cycles >= 2, points per octave > 0 and jump ratio > 1 required");
  }
  if (std::max(law.start_hz, law.stop_hz) >= 0.5 * sample_rate) {
    throw std::invalid_argument("sweep response: the sweep reaches half the sample rate");
  }
  SweepResponse out;
  out.up = law.stop_hz > law.start_hz;
  const double t0 = options.first_sample_time;
  const double record_end = t0 + static_cast<double>(response.size() - 1) / sample_rate;
  const double t_begin = std::max({0.0, t0, options.start_time});
  double t_end = std::min(record_end, law.duration());
  if (options.end_time >= 0.0) t_end = std::min(t_end, options.end_time);

  // Points at start·2^{±k/ppo}, in time order.
  const double sign = out.up ? 1.0 : -1.0;
  const double octaves = std::abs(std::log2(law.stop_hz / law.start_hz));
  const auto count = static_cast<std::size_t>(std::floor(octaves * options.points_per_octave)) + 1;
  for (std::size_t k = 0; k < count; ++k) {
    const double f =
        law.start_hz * std::exp2(sign * static_cast<double>(k) / options.points_per_octave);
    const double tc = law.time_at(f);
    const double half = 0.5 * options.cycles / f;
    if (tc - half < t_begin || tc + half > t_end) continue;
    const auto first = static_cast<std::size_t>(std::ceil((tc - half - t0) * sample_rate));
    const auto last = std::min(
        response.size() - 1, static_cast<std::size_t>(std::floor((tc + half - t0) * sample_rate)));
    std::complex<double> y{0.0, 0.0};
    std::complex<double> x{0.0, 0.0};
    double weight = 0.0;
    double peak = 0.0;
    for (std::size_t i = first; i <= last; ++i) {
      const double t = t0 + static_cast<double>(i) / sample_rate;
      const double w = 0.5 * (1.0 + std::cos(std::numbers::pi * (t - tc) / half));
      const std::complex<double> rotor = std::polar(w, -law.phase(t));
      y += response[i] * rotor;
      x += input[i] * rotor;
      weight += w;
      peak = std::max(peak, std::abs(response[i]));
    }
    if (!(weight > 0.0)) continue;
    // 2/Σw: a sin φ = (e^{iφ} − e^{−iφ})/(2i) leaves a/(2i) after demodulation and averaging.
    y *= 2.0 / weight;
    x *= 2.0 / weight;
    SweepPoint p;
    p.time = tc;
    p.frequency = f;
    p.response = std::abs(y);
    p.input = std::abs(x);
    const std::complex<double> h = p.input > 0.0 ? y / x : std::complex<double>{0.0, 0.0};
    p.transmissibility = std::abs(h);
    p.phase = std::arg(h);
    p.peak = peak;
    out.points.push_back(p);
  }
  if (out.points.size() < 2) {
    throw std::invalid_argument(
        "sweep response: the record holds fewer than 2 analysis windows of the sweep");
  }
  out.resonances = find_resonances(out.points);
  // Jumps: compare each point with the first one a whole window later.
  for (std::size_t k = 0; k < out.points.size(); ++k) {
    const SweepPoint& a = out.points[k];
    const double span = options.cycles / a.frequency;
    std::size_t m = k + 1;
    while (m < out.points.size() && out.points[m].time - a.time < span) ++m;
    if (m >= out.points.size()) break;
    const SweepPoint& b = out.points[m];
    if (!(a.response > 0.0) || !(b.response > 0.0)) continue;
    const double ratio = b.response / a.response;
    if (ratio >= options.jump_ratio || ratio <= 1.0 / options.jump_ratio) {
      // One jump per abrupt change: skip the points that see the same step.
      if (!out.jumps.empty() && out.jumps.back().drop == (ratio < 1.0) &&
          std::abs(std::log(out.jumps.back().frequency / a.frequency)) <
              2.0 * std::abs(std::log(b.frequency / a.frequency)) + 1e-12) {
        const Jump& previous = out.jumps.back();
        if (std::abs(std::log(b.response / a.response)) <=
            std::abs(std::log(previous.to / previous.from)))
          continue;
        out.jumps.pop_back();
      }
      out.jumps.push_back(
          {std::sqrt(a.frequency * b.frequency), a.response, b.response, ratio < 1.0});
    }
  }
  return out;
}

}  // namespace raceway::signal
