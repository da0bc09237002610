#include "raceway/signal/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "raceway/signal/peaks.hpp"
#include "support/constants.hpp"

namespace raceway::signal {
namespace {

using ::raceway::test::constants::kTwoPi;

// Sum of three sines off the bin grid: the flat-top window recovers each amplitude within 0.5 %
// (its scalloping loss is < 0.02 %) and each frequency within one bin (issue #6).
TEST(AmplitudeSpectrum, FlatTopRecoversSumOfSines) {
  const double fs = 1000.0;
  const std::size_t n = 10000;  // Δf = 0.1 Hz
  const double frequency[] = {50.37, 123.0, 211.73};
  const double amplitude[] = {1.0, 0.3, 0.05};
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    for (int j = 0; j < 3; ++j) x[i] += amplitude[j] * std::cos(kTwoPi * frequency[j] * t + j);
  }
  const Spectrum s = amplitude_spectrum(x, fs, Window::flattop);
  ASSERT_EQ(s.value.size(), n / 2 + 1);
  EXPECT_DOUBLE_EQ(s.resolution, 0.1);
  const auto peaks = find_peaks(s, {.max_peaks = 3});
  ASSERT_EQ(peaks.size(), 3u);
  for (int j = 0; j < 3; ++j) {  // strongest first = the order of the amplitudes above
    EXPECT_NEAR(peaks[j].frequency, frequency[j], s.resolution) << j;
    EXPECT_NEAR(peaks[j].amplitude, amplitude[j], 0.005 * amplitude[j]) << j;
  }
}

// A bin-centred cosine has exactly its amplitude with every window (DC and Nyquist unmirrored).
TEST(AmplitudeSpectrum, BinCentredLineIsExactForEveryWindow) {
  const double fs = 256.0;
  const std::size_t n = 256;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = 0.7 + 2.0 * std::cos(kTwoPi * 10.0 * static_cast<double>(i) / fs);
  }
  for (Window w : {Window::rectangular, Window::hann, Window::flattop}) {
    const Spectrum s = amplitude_spectrum(x, fs, w, false);
    EXPECT_NEAR(s.value[10], 2.0, 1e-12) << window_name(w);
    EXPECT_NEAR(s.value[0], 0.7, 1e-12) << window_name(w);
  }
  EXPECT_NEAR(amplitude_spectrum(x, fs, Window::hann, true).value[0], 0.0, 1e-12);
}

// Welch PSD of white Gaussian noise integrates to its variance within 2 % (issue #6) and is
// flat at σ²/(f_s/2): the band mean within 2 % (the estimate has ~130 averages × 2049 bins).
TEST(WelchPsd, WhiteNoiseIntegratesToVariance) {
  const double fs = 2000.0;
  const double sigma = 2.0;
  std::mt19937_64 generator(6);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> x(1 << 18);
  for (double& v : x) v = normal(generator);
  double mean = 0.0, variance = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (double v : x) variance += (v - mean) * (v - mean);
  variance /= static_cast<double>(x.size());

  const Spectrum psd = welch_psd(x, fs, {.segment_length = 4096, .overlap = 0.5});
  ASSERT_EQ(psd.value.size(), 2049u);
  double integral = 0.0;
  for (double v : psd.value) integral += v * psd.resolution;
  EXPECT_NEAR(integral, variance, 0.02 * variance);
  double band_mean = 0.0;
  for (std::size_t k = 1; k + 1 < psd.value.size(); ++k) band_mean += psd.value[k];
  band_mean /= static_cast<double>(psd.value.size() - 2);
  EXPECT_NEAR(band_mean, sigma * sigma / (fs / 2.0), 0.02 * sigma * sigma / (fs / 2.0));
}

// A sine's PSD integrates to its mean square A²/2 (Parseval with the window's S₂), any window.
TEST(WelchPsd, SineIntegratesToMeanSquare) {
  const double fs = 1000.0;
  std::vector<double> x(50000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = 3.0 * std::sin(kTwoPi * 87.3 * static_cast<double>(i) / fs);
  }
  for (Window w : {Window::hann, Window::flattop}) {
    const Spectrum psd = welch_psd(x, fs, {.segment_length = 2000, .overlap = 0.5, .window = w});
    double integral = 0.0;
    for (double v : psd.value) integral += v * psd.resolution;
    EXPECT_NEAR(integral, 4.5, 0.005 * 4.5) << window_name(w);
  }
}

TEST(WelchPsd, RejectsBadOptions) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(welch_psd(x, 10.0, {.segment_length = 200}), std::invalid_argument);
  EXPECT_THROW(welch_psd(x, 10.0, {.segment_length = 50, .overlap = 1.0}), std::invalid_argument);
  EXPECT_THROW(amplitude_spectrum(x, 0.0), std::invalid_argument);
  EXPECT_THROW(parse_window("hamming"), std::invalid_argument);
  EXPECT_EQ(parse_window("flattop"), Window::flattop);
}

}  // namespace
}  // namespace raceway::signal

namespace raceway::signal {
namespace {

// Linear chirp f(t) = f₀ + βt: each frame's strongest bin is within one bin of f at the frame
// centre, and a bin-centred steady sine has its amplitude (Hann) in every frame.
TEST(Spectrogram, TracksChirpFrequencyAndKeepsAmplitude) {
  const double fs = 4000.0, f0 = 100.0, beta = 200.0;  // 100 → 500 Hz in 2 s
  std::vector<double> x(8000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) / fs;
    x[i] = std::sin(2.0 * std::numbers::pi * (f0 * t + 0.5 * beta * t * t));
  }
  const Spectrogram s = spectrogram(x, fs, {.segment_length = 400, .overlap = 0.5});
  ASSERT_EQ(s.bins(), 201u);
  ASSERT_EQ(s.frames(), 39u);  // (8000 − 400)/200 + 1
  for (std::size_t f = 0; f < s.frames(); ++f) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < s.bins(); ++k) {
      if (s.amplitude[f * s.bins() + k] > s.amplitude[f * s.bins() + best]) best = k;
    }
    EXPECT_NEAR(s.frequency[best], f0 + beta * s.time[f], s.resolution) << f;
  }
  std::vector<double> steady(4000);
  for (std::size_t i = 0; i < steady.size(); ++i) {
    steady[i] = 0.8 * std::cos(2.0 * std::numbers::pi * 250.0 * static_cast<double>(i) / fs);
  }
  const Spectrogram t = spectrogram(steady, fs, {.segment_length = 400, .overlap = 0.75});
  for (std::size_t f = 0; f < t.frames(); ++f)
    EXPECT_NEAR(t.amplitude[f * t.bins() + 25], 0.8, 1e-9);
}

}  // namespace
}  // namespace raceway::signal
