#include "raceway/signal/noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "raceway/signal/statistics.hpp"
#include "support/constants.hpp"

namespace raceway::signal {
namespace {

using ::raceway::test::constants::kTwoPi;

// An offset sine (phase 0.3 rad) that is not periodic in the record (the mean must not count as
// signal power).
std::vector<double> offset_sine(std::size_t n, double sample_rate, double frequency,
                                double amplitude, double offset) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = offset +
           amplitude * std::sin(kTwoPi * frequency * static_cast<double>(i) / sample_rate + 0.3);
  }
  return x;
}

double mean_removed_power(const std::vector<double>& x) {
  double mean = 0.0;
  for (const double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double power = 0.0;
  for (const double v : x) power += (v - mean) * (v - mean);
  return power / static_cast<double>(x.size());
}

double rms(const std::vector<double>& x) {
  double sum = 0.0;
  for (const double v : x) sum += v * v;
  return std::sqrt(sum / static_cast<double>(x.size()));
}

// SNR measured from the added noise n = y − x, P_noise = (1/N) Σ n², for N = 10⁵: the estimate's
// relative standard error is √(2/N) = 0.45 % = 0.02 dB, so 0.2 dB is a 10-sigma bound.
TEST(MeasurementNoise, MeasuredSnrWithinTwoTenthsOfADecibel) {
  const std::size_t n = 100000;
  const std::vector<double> clean = offset_sine(n, 10000.0, 123.4567, 2.5, 7.0);
  const double signal_power = mean_removed_power(clean);
  EXPECT_NEAR(signal_power, 2.5 * 2.5 / 2.0, 1e-3);
  for (const double snr_db : {-10.0, 0.0, 6.0, 20.0, 40.0}) {
    std::vector<double> noisy = clean;
    add_measurement_noise(noisy, snr_db, 42);
    std::vector<double> noise(n);
    for (std::size_t i = 0; i < n; ++i) noise[i] = noisy[i] - clean[i];
    const double noise_power = rms(noise) * rms(noise);
    const double measured_db = 10.0 * std::log10(signal_power / noise_power);
    EXPECT_NEAR(measured_db, snr_db, 0.2) << "snr_db " << snr_db;
    // White Gaussian: zero mean, kurtosis 3 (±5 standard errors √(24/N)).
    const auto s = compute_statistics(noise);
    EXPECT_NEAR(s.mean, 0.0, 5.0 * s.standard_deviation / std::sqrt(static_cast<double>(n)));
    EXPECT_NEAR(s.kurtosis, 3.0, 5.0 * std::sqrt(24.0 / static_cast<double>(n)));
    EXPECT_NEAR(s.skewness, 0.0, 5.0 * std::sqrt(6.0 / static_cast<double>(n)));
  }
}

// Lag-1 autocorrelation of the noise is zero within sampling error (white, and the two
// Box–Muller deviates of a pair are independent).
TEST(MeasurementNoise, NoiseIsWhite) {
  const std::size_t n = 100000;
  std::vector<double> x = offset_sine(n, 1000.0, 10.0, 1.0, 0.0);
  const std::vector<double> clean = x;
  add_measurement_noise(x, 0.0, 7);
  double c0 = 0.0;
  double c1 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = x[i] - clean[i];
    c0 += e * e;
    if (i + 1 < n) c1 += e * (x[i + 1] - clean[i + 1]);
  }
  EXPECT_NEAR(c1 / c0, 0.0, 5.0 / std::sqrt(static_cast<double>(n)));
}

TEST(MeasurementNoise, ReproducibleBySeed) {
  const std::vector<double> clean = offset_sine(1001, 1000.0, 17.0, 1.0, 0.5);
  std::vector<double> a = clean;
  std::vector<double> b = clean;
  std::vector<double> c = clean;
  add_measurement_noise(a, 10.0, 2026);
  add_measurement_noise(b, 10.0, 2026);
  add_measurement_noise(c, 10.0, 2027);
  EXPECT_EQ(a, b);  // bit-identical
  EXPECT_NE(a, c);
  // Golden values pin the generator (std::mt19937_64, 53-bit uniforms, Box–Muller): a change of
  // algorithm would silently change every dataset made with a given seed.
  std::vector<double> zero_mean_unit(4, 0.0);
  zero_mean_unit[0] = 1.0;
  zero_mean_unit[1] = -1.0;
  zero_mean_unit[2] = 1.0;
  zero_mean_unit[3] = -1.0;  // power 1: σ = 1 at 0 dB
  const std::vector<double> reference = zero_mean_unit;
  add_measurement_noise(zero_mean_unit, 0.0, 1);
  std::mt19937_64 generator(1);
  const double u1 = 1.0 - static_cast<double>(generator() >> 11) / 9007199254740992.0;
  const double u2 = static_cast<double>(generator() >> 11) / 9007199254740992.0;
  EXPECT_DOUBLE_EQ(zero_mean_unit[0] - reference[0],
                   std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2));
  EXPECT_DOUBLE_EQ(zero_mean_unit[1] - reference[1],
                   std::sqrt(-2.0 * std::log(u1)) * std::sin(kTwoPi * u2));
}

TEST(MeasurementNoise, ConstantSignalUnchangedAndBadSnrRejected) {
  std::vector<double> x(100, 3.0);
  add_measurement_noise(x, 10.0, 1);
  EXPECT_EQ(x, std::vector<double>(100, 3.0));
  std::vector<double> empty;
  add_measurement_noise(empty, 10.0, 1);
  EXPECT_THROW(add_measurement_noise(x, std::numeric_limits<double>::infinity(), 1),
               std::invalid_argument);
  EXPECT_THROW(add_measurement_noise(x, std::numeric_limits<double>::quiet_NaN(), 1),
               std::invalid_argument);
}

// rms of a over the samples [edge, N − edge).
double interior_rms(const std::vector<double>& a, std::size_t edge) {
  double sum = 0.0;
  for (std::size_t i = edge; i + edge < a.size(); ++i) sum += a[i] * a[i];
  return std::sqrt(sum / static_cast<double>(a.size() - 2 * edge));
}

// fs = 10 kHz, 2 s, cutoff 2 kHz (raised-cosine edge 1.9–2 kHz): the frequency response, measured
// away from the record ends where every filter of a finite record has its edge effect (the
// documented 2/(taper width) = 20 ms = 200 samples at each end). Sines at non-bin frequencies
// with a phase offset below the taper are kept within 0.1 % (rms of the error over rms of the
// sine), sines above the cutoff are attenuated by more than 60 dB, and the mean is kept.
// Measured: errors 1e-7 .. 1e-4, attenuation -87 .. -107 dB.
TEST(BandLimit, KeepsBelowCutoffRemovesAbove) {
  const double fs = 10000.0;
  const std::size_t n = 20000;
  const double cutoff = 2000.0;
  const std::size_t edge = 200;
  for (const double f_low : {37.3, 1234.567, 1850.25}) {
    std::vector<double> x = offset_sine(n, fs, f_low, 1.0, 0.0);
    const std::vector<double> clean = x;
    band_limit(x, fs, cutoff);
    std::vector<double> error(n);
    for (std::size_t i = 0; i < n; ++i) error[i] = x[i] - clean[i];
    EXPECT_LT(interior_rms(error, edge) / interior_rms(clean, edge), 1e-3) << "f " << f_low;
  }
  for (const double f_high : {2150.5, 3456.789, 4987.6}) {
    std::vector<double> x = offset_sine(n, fs, f_high, 1.0, 0.0);
    const double before = interior_rms(x, edge);
    band_limit(x, fs, cutoff);
    const double attenuation_db = 20.0 * std::log10(interior_rms(x, edge) / before);
    EXPECT_LT(attenuation_db, -60.0) << "f " << f_high;
  }
  // A mixture: the low sine and the offset come out, the high one goes.
  std::vector<double> mix = offset_sine(n, fs, 1234.567, 1.0, 0.75);
  const std::vector<double> expected = mix;
  const std::vector<double> high = offset_sine(n, fs, 3456.789, 2.0, 0.0);
  for (std::size_t i = 0; i < n; ++i) mix[i] += high[i];
  band_limit(mix, fs, cutoff);
  std::vector<double> error(n);
  for (std::size_t i = 0; i < n; ++i) error[i] = mix[i] - expected[i];
  EXPECT_LT(interior_rms(error, edge) / interior_rms(expected, edge), 1e-3);
}

// The edge effect is bounded: even over the whole record (ends included) a sine above the cutoff
// loses more than 30 dB and one below is kept within 2 % (measured -43.5 dB and 0.38 %).
TEST(BandLimit, EdgeEffectBounded) {
  const double fs = 10000.0;
  const std::size_t n = 20000;
  std::vector<double> low = offset_sine(n, fs, 1234.567, 1.0, 0.0);
  const std::vector<double> clean = low;
  band_limit(low, fs, 2000.0);
  std::vector<double> error(n);
  for (std::size_t i = 0; i < n; ++i) error[i] = low[i] - clean[i];
  EXPECT_LT(rms(error) / rms(clean), 0.02);
  std::vector<double> high = offset_sine(n, fs, 3456.789, 1.0, 0.0);
  const double before = rms(high);
  band_limit(high, fs, 2000.0);
  EXPECT_LT(20.0 * std::log10(rms(high) / before), -30.0);
}

TEST(BandLimit, CutoffAtNyquistIsIdentityAndBadArgumentsRejected) {
  std::vector<double> x = offset_sine(1000, 1000.0, 123.0, 1.0, 0.1);
  const std::vector<double> clean = x;
  band_limit(x, 1000.0, 500.0);
  EXPECT_EQ(x, clean);
  EXPECT_THROW(band_limit(x, 0.0, 100.0), std::invalid_argument);
  EXPECT_THROW(band_limit(x, 1000.0, -1.0), std::invalid_argument);
  EXPECT_THROW(band_limit(x, std::numeric_limits<double>::quiet_NaN(), 100.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace raceway::signal
