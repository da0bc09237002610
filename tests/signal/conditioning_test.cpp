// signal/conditioning: cepstrum pre-whitening leaves a unit-magnitude spectrum with the phases of
// the input; synchronous removal takes out a shaft-locked component and keeps one that is not.
#include "raceway/signal/conditioning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "raceway/signal/fft.hpp"
#include "raceway/signal/spectrum.hpp"
#include "support/fault_signals.hpp"

namespace raceway::signal {
namespace {

TEST(Conditioning, PrewhitenedSpectrumHasUnitMagnitudeAndTheInputPhase) {
  const std::size_t n = 4096;
  auto x = test::white_noise(n, 4);
  for (std::size_t i = 0; i < n; ++i) x[i] += 20.0 * std::sin(2.0 * std::numbers::pi * 0.1 * i);
  const auto w = cepstrum_prewhiten(x);
  RealFft in(n), out(n);
  std::copy(x.begin(), x.end(), in.input().begin());
  std::copy(w.begin(), w.end(), out.input().begin());
  in.execute();
  out.execute();
  for (std::size_t k = 1; k < n / 2; ++k) {
    EXPECT_NEAR(std::abs(out.output()[k]), 1.0, 1e-9) << k;
    EXPECT_NEAR(std::arg(out.output()[k] / in.output()[k]), 0.0, 1e-9) << k;
  }
  EXPECT_NEAR(std::abs(out.output()[0]), 0.0, 1e-9);
}

// Synchronous removal at f_shaft = 29.95 Hz, 12 kHz, 4 s: a shaft-locked 3× component of
// amplitude 1 falls below 1 % (−40 dB); a 4.37× sine (not locked) keeps ≥ 97 % of its amplitude
// (TSA over R ≈ 120 revolutions passes a non-synchronous line with gain ~1/R).
TEST(Conditioning, SynchronousRemovalKeepsOnlyTheUnlockedPart) {
  const double fs = 12000.0;
  const double shaft = 29.95;
  const std::size_t n = 48000;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    x[i] = std::sin(2.0 * std::numbers::pi * 3.0 * shaft * t + 0.4) +
           0.5 * std::sin(2.0 * std::numbers::pi * 4.37 * shaft * t);
  }
  const auto y = remove_synchronous(x, fs, shaft);
  const auto amplitude = [&](const std::vector<double>& s, double f) {
    const auto spectrum = amplitude_spectrum(s, fs, Window::flattop);
    const auto k = static_cast<std::size_t>(std::lround(f / spectrum.resolution));
    return spectrum.value[k];
  };
  EXPECT_LT(amplitude(y, 3.0 * shaft), 0.01);
  EXPECT_GT(amplitude(y, 4.37 * shaft), 0.97 * 0.5);
  EXPECT_THROW(remove_synchronous(x, fs, 0.0), std::invalid_argument);
  EXPECT_THROW(remove_synchronous(std::vector<double>(100, 0.0), fs, shaft), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::signal
