// Measurement noise and sensor band-limit for dataset mode; see include/raceway/signal/noise.hpp.
#include "raceway/signal/noise.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "raceway/signal/fft.hpp"

namespace raceway::signal {

namespace {

// Uniform double in [0, 1) from the top 53 bits of one 64-bit draw (exact, no rounding).
double uniform53(std::mt19937_64& generator) {
  constexpr double two_to_minus_53 = 1.0 / 9007199254740992.0;  // 2^-53
  return static_cast<double>(generator() >> 11) * two_to_minus_53;
}

}  // namespace

void add_measurement_noise(std::span<double> x, double snr_db, std::uint64_t seed) {
  if (!std::isfinite(snr_db)) {
    throw std::invalid_argument("add_measurement_noise: snr_db must be finite, got " +
                                std::to_string(snr_db));
  }
  const std::size_t n = x.size();
  if (n == 0) return;

  // Mean-removed signal power (two passes: mean, then squared deviations).
  double sum = 0.0;
  for (const double v : x) sum += v;
  const double mean = sum / static_cast<double>(n);
  double power = 0.0;
  for (const double v : x) power += (v - mean) * (v - mean);
  power /= static_cast<double>(n);
  if (!(power > 0.0)) return;  // constant signal: nothing to refer the SNR to

  const double sigma = std::sqrt(power * std::pow(10.0, -snr_db / 10.0));

  // Box–Muller: u1 in (0, 1] (so log(u1) is finite), u2 in [0, 1); two deviates per pair.
  std::mt19937_64 generator(seed);
  constexpr double two_pi = 2.0 * std::numbers::pi;
  for (std::size_t i = 0; i < n; i += 2) {
    const double u1 = 1.0 - uniform53(generator);
    const double u2 = uniform53(generator);
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = two_pi * u2;
    x[i] += sigma * radius * std::cos(angle);
    if (i + 1 < n) x[i + 1] += sigma * radius * std::sin(angle);
  }
}

void band_limit(std::span<double> x, double sample_rate, double cutoff) {
  if (!(std::isfinite(sample_rate) && sample_rate > 0.0)) {
    throw std::invalid_argument("band_limit: sample_rate must be a positive number [Hz], got " +
                                std::to_string(sample_rate));
  }
  if (!(std::isfinite(cutoff) && cutoff > 0.0)) {
    throw std::invalid_argument("band_limit: cutoff must be a positive number [Hz], got " +
                                std::to_string(cutoff));
  }
  const std::size_t n = x.size();
  if (n < 2) return;
  if (cutoff >= 0.5 * sample_rate) return;  // nothing above the cutoff to remove

  // Even (mirror) extension to length 2N and its spectrum: bins k = 0..N at k·fs/(2N).
  const std::size_t m = 2 * n;
  RealFft forward(m);
  const std::span<double> in = forward.input();
  for (std::size_t i = 0; i < n; ++i) {
    in[i] = x[i];
    in[m - 1 - i] = x[i];
  }
  forward.execute();
  const std::span<const std::complex<double>> spectrum = forward.output();  // dim N + 1

  // Raised-cosine edge from taper_start to cutoff, zero above.
  const double bin_width = sample_rate / static_cast<double>(m);
  const double taper_width = std::min(cutoff, std::max(0.05 * cutoff, 4.0 * bin_width));
  const double taper_start = cutoff - taper_width;
  auto gain = [&](double f) {
    if (f <= taper_start) return 1.0;
    if (f >= cutoff) return 0.0;
    return 0.5 * (1.0 + std::cos(std::numbers::pi * (f - taper_start) / taper_width));
  };

  // Hermitian full spectrum, inverse transform, first N samples (FFTW does not scale: 1/(2N)).
  ComplexFft backward(m, ComplexFft::Direction::backward);
  const std::span<std::complex<double>> buffer = backward.buffer();
  for (std::size_t k = 0; k <= n; ++k) {
    buffer[k] = gain(static_cast<double>(k) * bin_width) * spectrum[k];
  }
  for (std::size_t k = n + 1; k < m; ++k) buffer[k] = std::conj(buffer[m - k]);
  backward.execute();
  const double scale = 1.0 / static_cast<double>(m);
  for (std::size_t i = 0; i < n; ++i) x[i] = buffer[i].real() * scale;
}

}  // namespace raceway::signal
