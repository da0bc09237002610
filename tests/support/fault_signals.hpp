// Synthetic bearing-fault records for the diagnosis tests (Randall & Antoni 2011 §2.1, Fig. 3):
// a train of impacts at a fault rate, each exciting one decaying structural resonance, the
// spacing jittered by random slip, the impact strength optionally modulated (an inner race
// passing through the load zone once per shaft revolution), in white Gaussian noise at a stated
// SNR (RMS of the impulse-response signal against the RMS of the noise).
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

namespace raceway::test {

struct FaultTrain {
  double sample_rate = 12000.0;  ///< [Hz]
  double duration = 10.0;        ///< [s] (a CWRU record's length)
  double rate = 100.0;           ///< impacts per second [Hz]
  double resonance = 3000.0;     ///< [Hz]
  double damping_ratio = 0.05;
  double slip = 0.01;  ///< standard deviation of each spacing, relative to the mean spacing
  /// Impact strength against time (default 1): e.g. 1 + m cos 2π f_shaft t.
  std::function<double(double)> strength = [](double) { return 1.0; };
  double snr_db = -10.0;  ///< 20 log₁₀(RMS impulses / RMS noise); +inf: no noise
};

/// One record of the train, seeded.
inline std::vector<double> fault_train_record(const FaultTrain& p, std::uint32_t seed) {
  const auto n = static_cast<std::size_t>(p.duration * p.sample_rate);
  std::vector<double> x(n, 0.0);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double wn = 2.0 * std::numbers::pi * p.resonance;
  const double wd = wn * std::sqrt(1.0 - p.damping_ratio * p.damping_ratio);
  const double decay = p.damping_ratio * wn;
  // Impulse response long enough to decay to e^-12.
  const auto length = static_cast<std::size_t>(12.0 / decay * p.sample_rate) + 1;
  double t_impact = std::uniform_real_distribution<double>(0.0, 1.0 / p.rate)(rng);
  while (t_impact < p.duration) {
    const double a = p.strength(t_impact);
    const auto first = static_cast<std::size_t>(std::ceil(t_impact * p.sample_rate));
    for (std::size_t i = first; i < std::min(n, first + length); ++i) {
      const double tau = static_cast<double>(i) / p.sample_rate - t_impact;
      x[i] += a * std::exp(-decay * tau) * std::sin(wd * tau);
    }
    t_impact += (1.0 + p.slip * gauss(rng)) / p.rate;
  }
  if (std::isfinite(p.snr_db)) {
    double ms = 0.0;
    for (double v : x) ms += v * v;
    const double noise_rms =
        std::sqrt(ms / static_cast<double>(n)) * std::pow(10.0, -p.snr_db / 20.0);
    for (double& v : x) v += noise_rms * gauss(rng);
  }
  return x;
}

/// White Gaussian noise, unit variance.
inline std::vector<double> white_noise(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> x(n);
  for (double& v : x) v = gauss(rng);
  return x;
}

}  // namespace raceway::test
