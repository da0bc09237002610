#include "raceway/signal/envelope.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "raceway/signal/peaks.hpp"
#include "support/constants.hpp"

namespace raceway::signal {
namespace {

using ::raceway::test::constants::kTwoPi;

// AM carrier (1 + m cos 2πf_m t) cos 2πf_c t in a user band: the envelope spectrum's strongest
// line is at f_m (bin-centred here, so exactly) with height m within 0.5 % (issue #6).
TEST(EnvelopeSpectrum, AmplitudeModulatedCarrierGivesModulationLine) {
  const double fs = 10000.0, carrier = 2000.0, modulation = 37.0, depth = 0.5;
  const std::size_t n = 20000;  // Δf = 0.5 Hz
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    x[i] = (1.0 + depth * std::cos(kTwoPi * modulation * t)) * std::cos(kTwoPi * carrier * t);
  }
  const auto result = envelope_spectrum(x, fs, {.band = FrequencyBand{1800.0, 2200.0}});
  EXPECT_FALSE(result.band_automatic);
  const auto peaks = find_peaks(result.spectrum, {.max_peaks = 3, .min_frequency = 2.0});
  ASSERT_FALSE(peaks.empty());
  EXPECT_NEAR(peaks[0].frequency, modulation, result.spectrum.resolution);
  EXPECT_NEAR(peaks[0].amplitude, depth, 0.005 * depth);
  // Squared envelope: 2m at f_m.
  const auto squared =
      envelope_spectrum(x, fs, {.band = FrequencyBand{1800.0, 2200.0}, .squared = true});
  EXPECT_NEAR(squared.spectrum.value[74], 2.0 * depth, 0.005 * 2.0 * depth);
}

// Bearing-like signal: decaying 3 kHz bursts at 1/f_fault in Gaussian noise plus a strong
// low-frequency sine that hides them in the raw spectrum. The kurtogram's band contains the
// resonance, and the envelope's strongest line lies within one bin of f_fault.
TEST(EnvelopeSpectrum, KurtogramFindsResonanceOfImpulses) {
  const double fs = 20000.0, resonance = 3000.0, fault = 87.0;
  const std::size_t n = 1 << 16;  // 3.3 s
  std::mt19937_64 generator(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    const double since_impact = std::fmod(t, 1.0 / fault);
    x[i] = std::exp(-600.0 * since_impact) * std::sin(kTwoPi * resonance * since_impact) +
           3.0 * std::sin(kTwoPi * 25.0 * t) + noise(generator);
  }
  const Kurtogram kurtogram = fast_kurtogram(x, fs);
  EXPECT_LE(kurtogram.best_band.low, resonance);
  EXPECT_GE(kurtogram.best_band.high, resonance);
  EXPECT_GT(kurtogram.best_kurtosis, 1.0);
  const auto result = envelope_spectrum(x, fs);
  EXPECT_TRUE(result.band_automatic);
  const auto peaks = find_peaks(result.spectrum, {.max_peaks = 3, .min_frequency = 2.0});
  ASSERT_FALSE(peaks.empty());
  EXPECT_NEAR(peaks[0].frequency, fault, result.spectrum.resolution);
}

// Gaussian noise alone: the spectral kurtosis of every band is near 0. Its standard error is
// about √(4/M) for M complex-envelope samples (M ≥ 170 here: 0.15); the largest of ~250 bands
// stays below 0.8 (> 5 standard errors), the full band (M = 16384, 0.016) within 0.1.
TEST(FastKurtogram, GaussianNoiseHasSmallSpectralKurtosis) {
  std::mt19937_64 generator(8);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> x(1 << 15);
  for (double& v : x) v = normal(generator);
  const Kurtogram kurtogram = fast_kurtogram(x, 1000.0);
  ASSERT_FALSE(kurtogram.levels.empty());
  EXPECT_EQ(kurtogram.levels.front().band_count, 1u);
  EXPECT_LT(kurtogram.best_kurtosis, 0.8);
  EXPECT_NEAR(kurtogram.levels.front().kurtosis[0], 0.0, 0.1);
}

TEST(Envelope, RejectsBandOutsideNyquist) {
  const std::vector<double> x(1000, 0.0);
  EXPECT_THROW(envelope(x, 1000.0, {100.0, 600.0}), std::invalid_argument);
  EXPECT_THROW(envelope(x, 1000.0, {200.0, 100.0}), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::signal
