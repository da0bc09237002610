// One sweep case: overrides reach the simulation, outputs are computed over the window after
// `skip`, a diverging case is a failed case with its message, and the journal encoding of a
// result is lossless.
#include "raceway/sweep/case_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "raceway/config/case_config.hpp"
#include "raceway/core/error.hpp"
#include "raceway/core/units.hpp"
#include "raceway/kinematics/frequencies.hpp"
#include "raceway/signal/statistics.hpp"
#include "raceway/sweep/sweep_plan.hpp"
#include "support/same_bits.hpp"
#include "support/scratch_directory.hpp"
#include "support/test_paths.hpp"

namespace raceway::test {
namespace {

const std::string kSource = RACEWAY_SOURCE_DIR;

config::SweepPlan read_plan(const std::string& text) {
  return sweep::read_sweep_text(text, "case_runner_test.toml");
}

TEST(SweepCase, SpeedAxisChangesTheRecordedSpeedExactly) {
  const auto plan = read_plan("[sweep]\nbase = \"" + kSource + R"(/examples/thesis_2dof.toml"
[[sweep.axis]]
key = "simulation.duration"
values = ["0.05 s"]
[[sweep.axis]]
key = "body[0].speed.speed"
values = ["1000 rpm", "2500 rpm"]
[[sweep.output]]
name = "speed"
type = "max"
signal = "shaft.speed"
[[sweep.output]]
type = "rms"
signal = "shaft.x"
skip = "0.01 s"
[[sweep.output]]
type = "max_pressure"
bearing = "front"
[sweep.record]
signals = ["shaft.x"]
)");
  ASSERT_EQ(plan.case_count, 2u);
  ASSERT_EQ(plan.record_samples, 1001u);  // 0.05 s at 20 kHz, both ends
  const double rpm[2] = {1000, 2500};
  for (std::size_t i = 0; i < 2; ++i) {
    const sweep::CaseResult r = sweep::run_case(plan, i);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.index, i);
    EXPECT_EQ(r.outputs[0], rpm[i] * 2.0 * M_PI / 60.0) << "constant speed profile, exactly";
    // Recorded x is the shaft's displacement: a steady run vibrates at the micrometre level
    // about a gravity sag; a nonzero, finite RMS well below the sag.
    EXPECT_GT(r.outputs[1], 0.0);
    EXPECT_LT(r.outputs[1], 1e-5);
    // Hertz pressure of a preloaded small ball bearing: hundreds of MPa, not Pa or TPa.
    EXPECT_GT(r.outputs[2], 1e8);
    EXPECT_LT(r.outputs[2], 3e9);
    ASSERT_EQ(r.signals.size(), 1u);
    ASSERT_EQ(r.signals[0].size(), 1001u);
    for (double v : r.signals[0]) ASSERT_TRUE(std::isfinite(v));
    // The same case again: a pure function of (plan, index), bit for bit.
    const sweep::CaseResult again = sweep::run_case(plan, i);
    for (std::size_t k = 0; k < r.outputs.size(); ++k) {
      EXPECT_TRUE(same_bits(r.outputs[k], again.outputs[k]));
    }
  }
}

TEST(SweepCase, AmplitudeAtTheBallPassFrequencyMatchesADirectLineFit) {
  // The 2-DOF thesis shaft at 5000 rpm vibrates at the ball passage frequency Z·f_c (the free
  // contact angle kinematics: ≈ 280 Hz). The flat-top amplitude at "1*bpf" must equal the
  // amplitude of that line, found here by a direct DFT at the strongest frequency near it.
  const auto plan = read_plan("[sweep]\nbase = \"" + kSource + R"(/examples/thesis_2dof.toml"
[[sweep.axis]]
key = "simulation.duration"
values = ["0.2 s"]
[[sweep.output]]
type = "amplitude"
signal = "shaft.x"
frequency = "1*bpf"
bearing = "front"
skip = "0.1 s"
[sweep.record]
signals = ["shaft.x"]
)");
  const sweep::CaseResult r = sweep::run_case(plan, 0);
  ASSERT_TRUE(r.ok) << r.message;
  const std::vector<double>& x = r.signals[0];
  const std::size_t first = 2000;  // t = 0.1 s at 20 kHz
  auto dft = [&](double f) {
    double mean = 0.0;
    for (std::size_t i = first; i < x.size(); ++i) mean += x[i];
    mean /= double(x.size() - first);
    double re = 0.0, im = 0.0;
    for (std::size_t i = first; i < x.size(); ++i) {
      const double phase = 2 * M_PI * f * double(i - first) / 20000.0;
      re += (x[i] - mean) * std::cos(phase);
      im -= (x[i] - mean) * std::sin(phase);
    }
    return 2.0 * std::hypot(re, im) / double(x.size() - first);
  };
  double best = 0.0;
  for (double f = 260.0; f <= 300.0; f += 0.1) best = std::max(best, dft(f));
  ASSERT_GT(best, 0.0);
  // Flat-top scalloping < 0.02 %, plus leakage of the other lines over a 0.1 s window: 2 %.
  EXPECT_NEAR(r.outputs[0], best, 0.02 * best);
}

// Dataset mode: [sweep.noise] adds white noise at the given SNR to the recorded signals (the
// outputs stay those of the clean signal), different for every case and the same on every
// rerun.
TEST(SweepCase, NoiseOnRecordedSignalsAtTheGivenSnr) {
  const std::string head = "[sweep]\nbase = \"" + kSource + R"(/examples/thesis_2dof.toml"
[[sweep.axis]]
key = "simulation.duration"
values = ["0.05 s", "0.05 s"]
[[sweep.output]]
type = "rms"
signal = "shaft.acceleration.x"
[sweep.record]
signals = ["shaft.acceleration.x"]
)";
  const auto clean = read_plan(head);
  const auto noisy = read_plan(head + "[sweep.noise]\nsnr_db = 10\nseed = 3\n");
  const auto a = sweep::run_case(clean, 0), b = sweep::run_case(noisy, 0);
  const auto b1 = sweep::run_case(noisy, 1), again = sweep::run_case(noisy, 0);
  ASSERT_TRUE(a.ok && b.ok && b1.ok) << a.message << b.message;
  EXPECT_TRUE(same_bits(a.outputs[0], b.outputs[0]));  // outputs from the clean signal
  const auto& x = a.signals[0];
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  double signal_power = 0.0, noise_power = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    signal_power += (x[i] - mean) * (x[i] - mean);
    noise_power += (b.signals[0][i] - x[i]) * (b.signals[0][i] - x[i]);
  }
  // 1001 samples: the measured SNR scatters by ~0.2 dB (σ of a χ² power estimate).
  EXPECT_NEAR(10.0 * std::log10(signal_power / noise_power), 10.0, 0.6);
  EXPECT_NE(b.signals[0], b1.signals[0]);  // own noise per case (same clean signal)
  EXPECT_EQ(b.signals[0], again.signals[0]);
  EXPECT_THROW(read_plan(head + "[sweep.noise]\nsnr_db = 10\nband_limit = \"20 kHz\"\n"),
               InputError);
}

TEST(SweepCase, DivergingCaseFailsWithItsMessage) {
  // tests/app/data/runaway.toml: a roller bearing carries no axial load, so a 50 N axial force
  // makes the shaft leave; without it the shaft stays put.
  const auto plan = read_plan("[sweep]\nbase = \"" + kSource + R"(/tests/app/data/runaway.toml"
combination = "zip"
[[sweep.axis]]
key = "load[0].z"
values = ["0 N", "50 N"]
[[sweep.axis]]
key = "simulation.duration"
values = ["0.2 s", "0.2 s"]
[[sweep.output]]
type = "peak_to_peak"
signal = "shaft.z"
)");
  const sweep::CaseResult held = sweep::run_case(plan, 0);
  ASSERT_TRUE(held.ok) << held.message;
  EXPECT_EQ(held.outputs[0], 0.0);
  const sweep::CaseResult runaway = sweep::run_case(plan, 1);
  EXPECT_FALSE(runaway.ok);
  EXPECT_TRUE(std::isnan(runaway.outputs[0]));
  EXPECT_NE(runaway.message.find("runaway"), std::string::npos) << runaway.message;
}

// Shape statistics (issue 14 item 6): a base body on a shaker and one light rigid body on a
// spring to it (the simulation is trivial; the outputs read the prescribed base acceleration,
// whose law is exact). `excitation` is the [excitation] table.
std::string statistics_shaker_case(const std::string& excitation) {
  return R"([simulation]
duration = "0.5 s"
sample_rate = "20 kHz"
[[body]]
name = "table"
type = "base"
[[body]]
name = "mass"
dofs = ["z"]
mass = "1 kg"
[[connector]]
type = "spring_damper"
between = ["mass", "table"]
dofs = ["z"]
stiffness = "1e6 N/m"
damping = "100 N*s/m"
[excitation]
direction = "z"
)" + excitation;
}

std::string statistics_sweep(const std::string& base, const std::string& duration) {
  return "[sweep]\nbase = \"" + base + "\"\n" + R"([[sweep.axis]]
key = "simulation.duration"
values = [")" +
         duration +
         R"("]
[[sweep.output]]
type = "min"
signal = "table.acceleration.z"
[[sweep.output]]
type = "skewness"
signal = "table.acceleration.z"
[[sweep.output]]
type = "kurtosis"
signal = "table.acceleration.z"
[[sweep.output]]
type = "share_beyond_3_sigma"
signal = "table.acceleration.z"
[sweep.record]
signals = ["table.acceleration.z"]
)";
}

TEST(SweepCase, SineStatisticsAreTheClosedFormValues) {
  // a = A sin(2π f t), f = 100 Hz, A = 1 g, steady from t = 0 (fade_in = 0); 0.5 s = 50 whole
  // periods of 200 samples (the last sample, t = 0.5 s, repeats the phase of t = 0: a 1/10001
  // weight error). Closed forms over whole periods: min −A (sampled exactly at 3/4 period),
  // skewness 0, kurtosis ⟨sin⁴⟩/⟨sin²⟩² = (3/8)/(1/4) = 1.5, 3σ share 0 (|a| ≤ √2 σ).
  const ScratchDirectory dir;
  const std::string base = dir.file("sine.toml");
  {
    std::ofstream(base) << statistics_shaker_case(
        "type = \"sine\"\nfrequency = \"100 Hz\"\namplitude = \"1 g\"\nfade_in = 0\n");
  }
  const auto plan = read_plan(statistics_sweep(base, "0.5 s"));
  ASSERT_EQ(plan.outputs[0].name, "table.acceleration.z.min");
  EXPECT_EQ(plan.outputs[0].unit, "m/s^2");
  EXPECT_EQ(plan.outputs[2].unit, "");
  const sweep::CaseResult r = sweep::run_case(plan, 0);
  ASSERT_TRUE(r.ok) << r.message;
  const double a = 9.80665;
  EXPECT_NEAR(r.outputs[0], -a, 1e-12 * a);
  EXPECT_NEAR(r.outputs[1], 0.0, 1e-3);  // the one repeated sample (sin 0 = 0 there) and rounding
  EXPECT_NEAR(r.outputs[2], 1.5, 1e-3);  // 1/10001 of a weight: ≤ 2e-4 off
  EXPECT_EQ(r.outputs[3], 0.0);
  // The same numbers as `raceway analyze --stats` on that record, bit for bit (one code).
  const signal::SignalStatistics s = signal::compute_statistics(r.signals[0]);
  EXPECT_TRUE(same_bits(r.outputs[0], s.minimum));
  EXPECT_TRUE(same_bits(r.outputs[1], s.skewness));
  EXPECT_TRUE(same_bits(r.outputs[2], s.kurtosis));
  EXPECT_TRUE(same_bits(r.outputs[3], s.share_beyond_3_sigma));
}

TEST(SweepCase, GaussianRandomStatisticsAreTheNormalValues) {
  // Random base acceleration, flat 200–2000 Hz, 2 s at 20 kHz: a Gaussian process (random-phase
  // multisine frames, docs/excitation.md). Normal values: skewness 0, kurtosis 3, 3σ share
  // 2·(1 − Φ(3)) = 0.00270. The tolerances are 3 standard errors of the estimators for
  // N_eff ≈ 2·B·T = 7200 independent samples (B = 1800 Hz): √(6/N) = 0.029 → ±0.09,
  // √(24/N) = 0.058 → ±0.18, √(p(1 − p)/N) = 6.1e-4 → ±0.0018. Fixed seed: deterministic.
  const ScratchDirectory dir;
  const std::string base = dir.file("random.toml");
  {
    std::ofstream(base) << statistics_shaker_case(
        "type = \"random\"\npsd_frequency = [200, 2000]\npsd = [\"0.01 g^2/Hz\", \"0.01 "
        "g^2/Hz\"]\nseed = 5\nfade_in = 0\n");
  }
  const auto plan = read_plan(statistics_sweep(base, "2 s"));
  const sweep::CaseResult r = sweep::run_case(plan, 0);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.outputs[1], 0.0, 0.09);
  EXPECT_NEAR(r.outputs[2], 3.0, 0.18);
  EXPECT_NEAR(r.outputs[3], 0.0027, 0.0018);
  // A Gaussian's minimum is a few σ below the mean (σ = √(0.01·1800) g = 4.24 g): between
  // −6σ and −3σ for 7200 independent samples.
  const double sigma = std::sqrt(0.01 * 1800.0) * 9.80665;
  EXPECT_LT(r.outputs[0], -3.0 * sigma);
  EXPECT_GT(r.outputs[0], -6.0 * sigma);
}

TEST(SweepCase, EncodingIsLosslessAndDetectsTornLines) {
  sweep::CaseResult r;
  r.index = 12345;
  r.ok = false;
  r.message = "solver: step size 1e-18 s at t = 0.1 s\nline two 100%\tend ";
  r.outputs = {0.1,
               -0.0,
               std::numeric_limits<double>::denorm_min(),
               std::numeric_limits<double>::max(),
               std::numeric_limits<double>::infinity(),
               std::numeric_limits<double>::quiet_NaN(),
               1.0 / 3.0};
  r.signals = {{1e-300, 2.5, -7.0}, {3.0, 4.0, std::nextafter(1.0, 2.0)}};
  r.wall_seconds = 0.123456789012345678;
  const std::string line = sweep::encode(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const sweep::CaseResult back = sweep::decode(line);
  EXPECT_EQ(back.index, r.index);
  EXPECT_EQ(back.ok, r.ok);
  EXPECT_EQ(back.message, r.message);
  EXPECT_TRUE(same_bits(back.wall_seconds, r.wall_seconds));
  ASSERT_EQ(back.outputs.size(), r.outputs.size());
  for (std::size_t k = 0; k < r.outputs.size(); ++k) {
    if (std::isnan(r.outputs[k])) {
      EXPECT_TRUE(std::isnan(back.outputs[k]));
    } else {
      EXPECT_TRUE(same_bits(back.outputs[k], r.outputs[k])) << k;
    }
  }
  ASSERT_EQ(back.signals, r.signals);
  EXPECT_THROW(sweep::decode(line.substr(0, line.size() - 1)), std::invalid_argument);
  EXPECT_THROW(sweep::decode(line.substr(0, line.size() / 2)), std::invalid_argument);
  std::string flipped = line;
  flipped[5] = flipped[5] == '1' ? '2' : '1';
  EXPECT_THROW(sweep::decode(flipped), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::test
