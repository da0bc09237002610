#include "raceway/signal/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "support/constants.hpp"

namespace raceway::signal {
namespace {

using ::raceway::test::constants::kTwoPi;

// A sine over whole periods, sampled at its crests: crest factor √2, kurtosis 3/2, skewness 0,
// rms A/√2, peak-to-peak 2A — closed forms, to rounding.
TEST(Statistics, SineClosedForms) {
  std::vector<double> x(1000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 2.0 * std::cos(kTwoPi * i / 100.0);
  const auto s = compute_statistics(x);
  EXPECT_EQ(s.count, 1000u);
  EXPECT_NEAR(s.mean, 0.0, 1e-12);
  EXPECT_NEAR(s.rms, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.crest_factor, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.kurtosis, 1.5, 1e-12);
  EXPECT_NEAR(s.skewness, 0.0, 1e-12);
  EXPECT_NEAR(s.peak_to_peak, 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.peak, 2.0);
  EXPECT_EQ(s.share_beyond_3_sigma, 0.0);  // |x| ≤ A = √2 σ
}

// Gaussian samples, N = 2·10⁵: kurtosis 3 ± 5·√(24/N), skewness 0 ± 5·√(6/N), share beyond 3σ
// 0.27 % ± 5·√(p(1−p)/N) (5 standard errors: a correct estimator fails ~1 in 10⁶ seeds).
TEST(Statistics, GaussianMomentsWithinSamplingError) {
  const std::size_t n = 200000;
  std::mt19937_64 generator(11);
  std::normal_distribution<double> normal(1.5, 0.4);
  std::vector<double> x(n);
  for (double& v : x) v = normal(generator);
  const auto s = compute_statistics(x);
  const double count = static_cast<double>(n);
  EXPECT_NEAR(s.kurtosis, 3.0, 5.0 * std::sqrt(24.0 / count));
  EXPECT_NEAR(s.skewness, 0.0, 5.0 * std::sqrt(6.0 / count));
  const double p = std::erfc(3.0 / std::sqrt(2.0));  // 0.0027
  EXPECT_NEAR(s.share_beyond_3_sigma, p, 5.0 * std::sqrt(p * (1.0 - p) / count));
  EXPECT_NEAR(s.mean, 1.5, 5.0 * 0.4 / std::sqrt(count));
  EXPECT_NEAR(s.standard_deviation, 0.4, 5.0 * 0.4 / std::sqrt(2.0 * count));
  EXPECT_NEAR(s.rms, std::sqrt(s.mean * s.mean + s.standard_deviation * s.standard_deviation),
              1e-9);
}

TEST(Histogram, CountsEverySampleInEqualBins) {
  const std::vector<double> x = {0.0, 0.1, 0.2, 0.5, 0.9, 1.0};
  const auto h = histogram(x, 2);
  ASSERT_EQ(h.edges.size(), 3u);
  EXPECT_DOUBLE_EQ(h.edges[1], 0.5);
  EXPECT_EQ(h.counts[0], 3u);
  EXPECT_EQ(h.counts[1], 3u);  // 0.5 opens the upper bin; the maximum 1.0 is in the last bin
  EXPECT_THROW(histogram(x, 0), std::invalid_argument);
}

// Miles: x_rms = √(π/2 · f_n · Q · PSD) — f_n = 100 Hz, Q = 10, 0.04 g²/Hz → √(20π) g.
TEST(Miles, ClosedForm) {
  EXPECT_NEAR(miles_rms_response(100.0, 10.0, 0.04), std::sqrt(20.0 * std::numbers::pi), 1e-12);
  EXPECT_THROW(miles_rms_response(0.0, 10.0, 0.04), std::invalid_argument);
}

// x = e^{−ζω_n t} cos(ω_d t) with f_n = 47 Hz, ζ = 0.02, sampled at 5 kHz: f_n within 0.1 %,
// ζ within 1 % (peaks refined by parabolas; the slope of ln(peak) is exact for this signal up to
// the peak-time error).
TEST(FreeDecay, RecoversNaturalFrequencyAndDamping) {
  const double fn = 47.0, zeta = 0.02, fs = 5000.0;
  const double wn = kTwoPi * fn;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  std::vector<double> x(10000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) / fs;
    x[i] = std::exp(-zeta * wn * t) * std::cos(wd * t - 1.0);
  }
  const auto decay = analyse_free_decay(x, fs);
  EXPECT_NEAR(decay.natural_frequency, fn, 0.001 * fn);
  EXPECT_NEAR(decay.damping_ratio, zeta, 0.01 * zeta);
  EXPECT_GT(decay.cycles, 20u);
  const std::vector<double> flat(100, 0.0);
  EXPECT_THROW(analyse_free_decay(flat, fs), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::signal
