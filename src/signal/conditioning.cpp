// Cepstrum pre-whitening and synchronous removal; methods in
// include/raceway/signal/conditioning.hpp.
#include "raceway/signal/conditioning.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <string>

#include "raceway/signal/fft.hpp"

namespace raceway::signal {
namespace conditioning_detail {

// Catmull–Rom interpolation of the periodic sequence y (dim m) at the fractional index u.
double periodic_catmull_rom(const std::vector<double>& y, double u) {
  const auto m = static_cast<std::ptrdiff_t>(y.size());
  const double fl = std::floor(u);
  const double t = u - fl;
  const auto i = static_cast<std::ptrdiff_t>(fl);
  const auto at = [&](std::ptrdiff_t k) { return y[static_cast<std::size_t>(((k % m) + m) % m)]; };
  const double p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
  return p1 + 0.5 * t *
                  (p2 - p0 +
                   t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)));
}

// Catmull–Rom interpolation of the record x at the fractional sample index u (clamped ends).
double record_catmull_rom(std::span<const double> x, double u) {
  const auto n = static_cast<std::ptrdiff_t>(x.size());
  const double fl = std::floor(u);
  const double t = u - fl;
  const auto i = static_cast<std::ptrdiff_t>(fl);
  const auto at = [&](std::ptrdiff_t k) {
    return x[static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, n - 1))];
  };
  const double p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
  return p1 + 0.5 * t *
                  (p2 - p0 +
                   t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)));
}

}  // namespace conditioning_detail

using conditioning_detail::periodic_catmull_rom;
using conditioning_detail::record_catmull_rom;

std::vector<double> cepstrum_prewhiten(std::span<const double> samples) {
  const std::size_t n = samples.size();
  if (n < 2) throw std::invalid_argument("cepstrum_prewhiten: need at least 2 samples");
  const double mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(n);
  RealFft forward(n);
  auto in = forward.input();
  for (std::size_t i = 0; i < n; ++i) in[i] = samples[i] - mean;
  forward.execute();
  const auto spectrum = forward.output();
  // Inverse real transform through the complex one: the full Hermitian spectrum X_k/|X_k|.
  ComplexFft inverse(n, ComplexFft::Direction::backward);
  auto buffer = inverse.buffer();
  const auto unit = [](std::complex<double> z) {
    const double a = std::abs(z);
    return a > 0.0 ? z / a : std::complex<double>{};
  };
  buffer[0] = {};  // the mean
  for (std::size_t k = 1; k < spectrum.size(); ++k) {
    buffer[k] = unit(spectrum[k]);
    if (n - k != k) buffer[n - k] = std::conj(buffer[k]);
  }
  if (n % 2 == 0) buffer[n / 2] = {unit(spectrum[n / 2]).real(), 0.0};
  inverse.execute();
  std::vector<double> out(n);
  const double scale = 1.0 / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = buffer[i].real() * scale;
  return out;
}

std::vector<double> remove_synchronous(std::span<const double> samples, double sample_rate,
                                       double shaft_hz) {
  if (!(shaft_hz > 0.0) || !std::isfinite(shaft_hz) || !(sample_rate > 0.0)) {
    throw std::invalid_argument("remove_synchronous: shaft speed and sample rate must be > 0");
  }
  const std::size_t n = samples.size();
  const double samples_per_rev = sample_rate / shaft_hz;  // fractional, time domain
  const double revolutions = static_cast<double>(n) / samples_per_rev;
  if (revolutions < 4.0) {
    throw std::invalid_argument("remove_synchronous: need at least 4 revolutions, got " +
                                std::to_string(revolutions));
  }
  // Angle-domain resolution: the next power of two at or above the samples per revolution.
  std::size_t m = 1;
  while (static_cast<double>(m) < samples_per_rev) m *= 2;
  const auto whole = static_cast<std::size_t>(std::floor(revolutions)) - 1;  // interpolation room
  std::vector<double> average(m, 0.0);
  for (std::size_t r = 0; r < whole; ++r) {
    for (std::size_t j = 0; j < m; ++j) {
      const double u = (static_cast<double>(r) + static_cast<double>(j) / static_cast<double>(m)) *
                       samples_per_rev;
      average[j] += record_catmull_rom(samples, u);
    }
  }
  for (double& a : average) a /= static_cast<double>(whole);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double phase = std::fmod(static_cast<double>(i) / samples_per_rev, 1.0);
    out[i] = samples[i] - periodic_catmull_rom(average, phase * static_cast<double>(m));
  }
  return out;
}

}  // namespace raceway::signal
