// Tracking-filter sweep response (signal/sweep_response.hpp) on synthetic chirps whose
// amplitude and phase are known exactly.
#include "raceway/signal/sweep_response.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace raceway::signal {
namespace {

constexpr double kSweepFs = 5000.0;

// y = amplitude(f) sin(φ + θ) (+ a 3rd harmonic), x = sin φ, over the whole sweep.
struct SweepPair {
  std::vector<double> response;
  std::vector<double> input;
};

template <class Amplitude>
SweepPair sweep_pair(const SweepLaw& law, Amplitude amplitude, double theta, double harmonic) {
  SweepPair out;
  const auto n = static_cast<std::size_t>(law.duration() * kSweepFs);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / kSweepFs;
    const double phi = law.phase(t);
    out.input.push_back(std::sin(phi));
    out.response.push_back(amplitude(law.frequency(t)) * std::sin(phi + theta) +
                           harmonic * std::sin(3.0 * phi));
  }
  return out;
}

TEST(SweepResponse, SteadyAmplitudeAndPhaseOfTheFundamental) {
  // A constant 2.5 response lagging by 1 rad with a 3rd harmonic of 1.0: the filter returns the
  // fundamental alone (the harmonic falls on the Hann window's zeros).
  const SweepLaw law{.start_hz = 40.0, .stop_hz = 320.0, .octaves_per_minute = 30.0};
  const auto pair = sweep_pair(
      law, [](double) { return 2.5; }, -1.0, 1.0);
  const SweepResponse r = sweep_response(pair.response, pair.input, kSweepFs, law);
  ASSERT_GT(r.points.size(), 100u);
  EXPECT_TRUE(r.up);
  for (const auto& p : r.points) {
    EXPECT_NEAR(p.response, 2.5, 2.5e-3) << p.frequency;
    EXPECT_NEAR(p.input, 1.0, 1e-3) << p.frequency;
    EXPECT_NEAR(p.phase, -1.0, 1e-3) << p.frequency;
    EXPECT_NEAR(p.frequency, law.frequency(p.time), 1e-9 * p.frequency);
  }
  EXPECT_TRUE(r.resonances.empty());
  EXPECT_TRUE(r.jumps.empty());
}

TEST(SweepResponse, LorentzianPeakGivesItsFrequencyAndHalfPowerQ) {
  // |H| = Q_0 / √(1 + (2 Q_0 (f/f_0 − 1))²): half power at f_0 (1 ± 1/(2Q_0)), so Q = Q_0.
  const double f0 = 150.0;
  const double q0 = 12.0;
  const SweepLaw law{.start_hz = 300.0, .stop_hz = 60.0, .octaves_per_minute = 4.0};
  const auto amplitude = [&](double f) {
    const double x = 2.0 * q0 * (f / f0 - 1.0);
    return q0 / std::sqrt(1.0 + x * x);
  };
  const auto pair = sweep_pair(law, amplitude, 0.3, 0.0);
  const SweepResponse r = sweep_response(pair.response, pair.input, kSweepFs, law);
  EXPECT_FALSE(r.up);
  ASSERT_EQ(r.resonances.size(), 1u);
  EXPECT_NEAR(r.resonances[0].frequency, f0, 0.002 * f0);
  EXPECT_NEAR(r.resonances[0].peak, q0, 0.01 * q0);
  EXPECT_NEAR(r.resonances[0].q, q0, 0.02 * q0);
  EXPECT_TRUE(r.jumps.empty());
}

TEST(SweepResponse, AbruptDropIsOneJumpAtItsFrequency) {
  // The amplitude falls from 8 to 1 at 200 Hz (a hardening resonance falling off its branch).
  const SweepLaw law{.start_hz = 50.0, .stop_hz = 400.0, .octaves_per_minute = 30.0};
  const auto pair = sweep_pair(
      law, [](double f) { return f < 200.0 ? 8.0 : 1.0; }, 0.0, 0.0);
  const SweepResponse r = sweep_response(pair.response, pair.input, kSweepFs, law);
  ASSERT_EQ(r.jumps.size(), 1u);
  EXPECT_TRUE(r.jumps[0].drop);
  EXPECT_NEAR(r.jumps[0].frequency, 200.0, 200.0 * 0.03);
  EXPECT_NEAR(r.jumps[0].from, 8.0, 0.1);
  EXPECT_NEAR(r.jumps[0].to, 1.0, 0.1);
}

TEST(SweepResponse, ResonanceEndingInAJumpIsNotExtrapolated) {
  // A hardening resonance on an up sweep: the Lorentzian branch rises to 20 and falls off to 2
  // at 210 Hz. The peak is the largest point, not a parabola over the cliff.
  const SweepLaw law{.start_hz = 100.0, .stop_hz = 400.0, .octaves_per_minute = 6.0};
  const auto amplitude = [](double f) {
    if (f >= 210.0) return 2.0;
    const double x = 2.0 * 10.0 * (f / 210.0 - 1.0);
    return 20.0 / std::sqrt(1.0 + x * x);
  };
  const auto pair = sweep_pair(law, amplitude, 0.0, 0.0);
  const SweepResponse r = sweep_response(pair.response, pair.input, kSweepFs, law);
  ASSERT_EQ(r.resonances.size(), 1u);
  double largest = 0.0;
  for (const auto& p : r.points) largest = std::max(largest, p.transmissibility);
  EXPECT_LE(r.resonances[0].peak, largest * (1.0 + 1e-12));
  EXPECT_GT(r.resonances[0].peak, 0.9 * 20.0);
  ASSERT_EQ(r.jumps.size(), 1u);
  EXPECT_TRUE(r.jumps[0].drop);
  EXPECT_NEAR(r.jumps[0].frequency, 210.0, 210.0 * 0.03);
}

TEST(SweepResponse, BadArgumentsAreRejected) {
  const SweepLaw law{.start_hz = 50.0, .stop_hz = 400.0, .octaves_per_minute = 30.0};
  const std::vector<double> a(1000, 0.0), b(999, 0.0);
  EXPECT_THROW(sweep_response(a, b, kSweepFs, law), std::invalid_argument);
  EXPECT_THROW(sweep_response(a, a, 600.0, law), std::invalid_argument);  // above Nyquist
  EXPECT_THROW(
      sweep_response(a, a, kSweepFs, {.start_hz = 50, .stop_hz = 50, .octaves_per_minute = 1}),
      std::invalid_argument);
  // 0.2 s of a 60 s sweep from 50 Hz hold no 16-cycle window after another.
  EXPECT_THROW(sweep_response(a, a, kSweepFs, law), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::signal
