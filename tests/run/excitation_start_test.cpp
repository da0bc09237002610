// Issue 14 items 1, 3 and 4 on the shipped ESA cases (examples/esa_hard_preload_sine.toml,
// examples/esa_soft_preload_sine.toml, unit #22 and #3 of Hinque & Seiler 2018) with their
// [excitation] table swapped for the campaign's random and sweep inputs:
// - a run starts from rest (C² fade-in of the base displacement, equilibrium relative to the
//   base): the peak shaft acceleration in the first 20 ms is within 3× the steady-state RMS;
// - `modes` gives the same damped modes whatever the excitation (it linearises with the base
//   held), and ζ is the relative damper's c/(2 m ω_n);
// - body damping `damping_to = "housing"` acts on the velocity relative to the base.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "raceway/config/case_config.hpp"
#include "raceway/core/error.hpp"
#include "raceway/model/equilibrium.hpp"
#include "raceway/model/modes.hpp"
#include "raceway/run/run_case.hpp"
#include "support/test_paths.hpp"

namespace raceway::run {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string example_text(const std::string& name) {
  std::ifstream in(std::string(RACEWAY_SOURCE_DIR) + "/examples/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The example with its [excitation] table (the last table of the file) replaced.
std::string with_excitation(const std::string& example, const std::string& excitation) {
  const std::string text = example_text(example);
  const auto at = text.find("\n[excitation]");
  EXPECT_NE(at, std::string::npos) << example;
  return text.substr(0, at + 1) + excitation;
}

const std::string kRandom =  // the campaign's highest level, 8.9 grms (ESA paper, Fig. 7)
    "[excitation]\ntype = \"random\"\ndirection = \"z\"\npsd_frequency = [\"20 Hz\", \"2000 Hz\"]\n"
    "psd = [\"0.04 g^2/Hz\", \"0.04 g^2/Hz\"]\nseed = 1\n";
std::string sweep(const char* amplitude) {  // 20 Hz → 2 kHz at 2 octave/min
  return std::string(
             "[excitation]\ntype = \"sweep\"\ndirection = \"z\"\nstart_frequency = \"20 Hz\"\n"
             "stop_frequency = \"2 kHz\"\noctaves_per_minute = 2\namplitude = \"") +
         amplitude + "\"\n";
}

struct StartFigures {
  double early_peak = 0.0;    // max |a| of the shaft over [0, 20 ms) [m/s^2]
  double steady_rms = 0.0;    // RMS of the shaft acceleration over [0.2 s, duration] [m/s^2]
  double first_base_d = 0.0;  // base displacement at t = 0 [m]
};

StartFigures run_start(const std::string& text, double duration) {
  config::CaseOverrides overrides;
  overrides.duration = duration;
  overrides.sample_rate = 10000.0;  // output only; the integrator keeps its own steps
  const config::Case c = config::read_case_text(text, "esa_case.toml", overrides);
  CaseRun run(c);
  int shaft = -1, base = -1;
  for (std::size_t i = 0; i < run.channels().size(); ++i) {
    if (run.channels()[i].name == "shaft.acceleration.z") shaft = static_cast<int>(i);
    if (run.channels()[i].name == "housing.displacement.z") base = static_cast<int>(i);
  }
  EXPECT_GE(shaft, 0);
  EXPECT_GE(base, 0);
  StartFigures f;
  double sum_squares = 0.0;
  int count = 0;
  const auto outcome = run.integrate([&](double t, std::span<const double> row) {
    const double a = row[static_cast<std::size_t>(shaft)];
    if (t == 0.0) f.first_base_d = row[static_cast<std::size_t>(base)];
    if (t < 0.02) f.early_peak = std::max(f.early_peak, std::abs(a));
    if (t >= 0.2) {
      sum_squares += a * a;
      ++count;
    }
    return true;
  });
  EXPECT_TRUE(outcome.complete) << outcome.message;
  f.steady_rms = std::sqrt(sum_squares / std::max(count, 1));
  return f;
}

// The fade-in (3/20 Hz = 0.15 s) is over by 0.2 s; the steady RMS is taken over [0.2, 0.4] s
// (random: ~600 periods of the 777 Hz mode) or [0.2, 0.3] s (sweep at ~20 Hz: 2 periods, a
// quasi-static response). Before the fix the hard pair saw 67 740 g in the first 20 ms of the
// random run and 737 g at the 9 g sweep start (issue 14).
void expect_quiet_start(const std::string& example, const std::string& excitation,
                        double duration) {
  const StartFigures f = run_start(with_excitation(example, excitation), duration);
  EXPECT_EQ(f.first_base_d, 0.0) << example;
  ASSERT_GT(f.steady_rms, 0.0);
  EXPECT_LE(f.early_peak, 3.0 * f.steady_rms) << example << ": first-20 ms peak " << f.early_peak
                                              << " m/s^2, steady RMS " << f.steady_rms << " m/s^2";
  ::testing::Test::RecordProperty("early_peak_over_steady_rms",
                                  std::to_string(f.early_peak / f.steady_rms));
}

TEST(ExcitationStart, HardPairRandomStartsQuietly) {
  expect_quiet_start("esa_hard_preload_sine.toml", kRandom, 0.4);
}
TEST(ExcitationStart, SoftPairRandomStartsQuietly) {
  expect_quiet_start("esa_soft_preload_sine.toml", kRandom, 0.4);
}
TEST(ExcitationStart, HardPairSweepStartsQuietly) {
  expect_quiet_start("esa_hard_preload_sine.toml", sweep("9 g"), 0.3);
}
TEST(ExcitationStart, SoftPairSweepStartsQuietly) {
  expect_quiet_start("esa_soft_preload_sine.toml", sweep("1 g"), 0.3);
}

// Without the fade-in ("0 s") the base starts in its steady motion, and the run starts in the
// equilibrium relative to the base at t = 0 (shifted by d(0), moving with v(0)): the shaft's
// relative position starts at the static one, so no connector is loaded by the start.
TEST(ExcitationStart, WithoutFadeInTheStateStartsRelativeToTheBase) {
  const std::string text =
      with_excitation("esa_hard_preload_sine.toml",
                      "[excitation]\ntype = \"sine\"\ndirection = \"z\"\nfrequency = \"600 Hz\"\n"
                      "amplitude = \"5 g\"\nphase = \"30 deg\"\nfade_in = \"0 s\"\n");
  config::CaseOverrides overrides;
  overrides.duration = 1e-3;
  const config::Case c = config::read_case_text(text, "esa_case.toml", overrides);
  model::SystemData data = model::make_data(c.system);
  const auto eq = model::static_equilibrium(c.system, data);
  CaseRun run(c);
  int z = -1, v = -1;
  for (std::size_t i = 0; i < run.channels().size(); ++i) {
    if (run.channels()[i].name == "shaft.z") z = static_cast<int>(i);
    if (run.channels()[i].name == "shaft.velocity.z") v = static_cast<int>(i);
  }
  std::vector<double> first;
  run.integrate([&](double t, std::span<const double> row) {
    if (t == 0.0) first.assign(row.begin(), row.end());
    return false;
  });
  ASSERT_FALSE(first.empty());
  const model::BaseMotion base = c.system.excitation.at(0.0);
  ASSERT_NE(base.displacement, 0.0);
  EXPECT_DOUBLE_EQ(first[static_cast<std::size_t>(z)], eq.displacement[0] + base.displacement);
  EXPECT_DOUBLE_EQ(first[static_cast<std::size_t>(v)], base.velocity);
}

// Issue 14 item 3: the damped modes do not depend on the excitation (they were 2024.64 Hz under
// random input against 777.06 Hz under sine for the hard pair), and ζ equals the relative
// damper's c/(2√(k m)) with k from the undamped mode: Q = 1/(2ζ) ≈ 20 as the example states.
TEST(ExcitationStart, ModesAreTheSameForEveryExcitation) {
  for (const char* example : {"esa_hard_preload_sine.toml", "esa_soft_preload_sine.toml"}) {
    const std::string none = with_excitation(example, "");
    const std::string inputs[] = {
        none, example_text(example), with_excitation(example, sweep("9 g")),
        with_excitation(example, kRandom),
        with_excitation(example, kRandom + "fade_in = \"0 s\"\n")};  // base at d(0) ≠ 0
    std::vector<model::ModalAnalysis> analyses;
    for (const std::string& text : inputs) {
      config::CaseOverrides overrides;
      overrides.duration = 0.5;
      const config::Case c = config::read_case_text(text, example, overrides);
      model::SystemData data = model::make_data(c.system);
      const auto eq = model::static_equilibrium(c.system, data);
      analyses.push_back(model::modal_analysis(c.system, data, eq.displacement));
    }
    const auto& reference = analyses.front();
    ASSERT_FALSE(reference.damped.empty());
    for (const auto& a : analyses) {
      ASSERT_EQ(a.damped.size(), reference.damped.size()) << example;
      for (std::size_t m = 0; m < a.damped.size(); ++m) {
        EXPECT_NEAR(a.damped[m].frequency, reference.damped[m].frequency,
                    1e-9 * reference.damped[m].frequency)
            << example;
        EXPECT_NEAR(a.damped[m].damping_ratio, reference.damped[m].damping_ratio, 1e-9) << example;
      }
    }
    // Shaft mode: ζ = c/(2 m ω_n) for the 1.55 kg shaft (the 10 g sliding ring of the soft pair
    // barely takes part in it: its share is checked by the dominant DOF).
    const auto& shaft_mode = reference.damped.front();
    const double c = std::string(example) == "esa_hard_preload_sine.toml" ? 380.0 : 186.0;
    const double omega = 2.0 * kPi * reference.modes.front().frequency;
    EXPECT_NEAR(shaft_mode.damping_ratio / (c / (2.0 * 1.55 * omega)), 1.0, 0.01) << example;
    EXPECT_NEAR(1.0 / (2.0 * shaft_mode.damping_ratio), 20.0, 0.5) << example;
  }
}

// Issue 14 item 4: `damping_to = "housing"` damps the motion relative to the base. A shaft moving
// with the base (relative velocity 0) feels no damping force; with damping to ground it feels
// −c v_base. Checked on the generalised forces of the shipped example at a moment where the
// base moves.
TEST(ExcitationStart, RelativeDampingActsOnTheVelocityRelativeToTheBase) {
  const std::string example = example_text("esa_hard_preload_sine.toml");
  const auto at = example.find("damping_to = \"housing\"");
  ASSERT_NE(at, std::string::npos);
  const std::string to_ground =
      example.substr(0, at) + "damping_to = \"ground\"" + example.substr(at + 22);
  config::CaseOverrides overrides;
  overrides.duration = 0.25;
  const config::Case relative = config::read_case_text(example, "relative.toml", overrides);
  const config::Case absolute = config::read_case_text(to_ground, "absolute.toml", overrides);
  const double t = 0.2 + 0.1 / 600.0;  // after the fade-in, a = 0 and |v| largest
  const model::BaseMotion base = relative.system.excitation.at(t);
  ASSERT_GT(std::abs(base.velocity), 1e-3);
  model::SystemData a = model::make_data(relative.system);
  model::SystemData b = model::make_data(absolute.system);
  const auto eq = model::static_equilibrium(relative.system, a);
  const std::vector<double> q = {eq.displacement[0] + base.displacement};
  const std::vector<double> v = {base.velocity};
  model::generalised_forces(relative.system, a, t, q.data(), v.data(), true);
  model::generalised_forces(absolute.system, b, t, q.data(), v.data(), true);
  // Same springs and contacts; the dampers differ by −c v_base exactly.
  EXPECT_NEAR(b.force[0] - a.force[0], -380.0 * base.velocity,
              1e-9 * 380.0 * std::abs(base.velocity));
  // And the resolved configuration keeps the reference body.
  EXPECT_NE(config::resolved_config(relative).find("damping_to = 'housing'"), std::string::npos);
  EXPECT_EQ(config::resolved_config(absolute).find("damping_to"), std::string::npos);
}

TEST(ExcitationStart, DampingToNamesAKnownOtherBody) {
  const std::string example = example_text("esa_hard_preload_sine.toml");
  const auto at = example.find("damping_to = \"housing\"");
  ASSERT_NE(at, std::string::npos);
  const auto variant = [&](const std::string& value) {
    return example.substr(0, at) + "damping_to = " + value + example.substr(at + 22);
  };
  try {
    config::read_case_text(variant("\"housng\""), "case.toml");
    ADD_FAILURE() << "an unknown body was accepted";
  } catch (const InputError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("damping_to"), std::string::npos) << text;
    EXPECT_NE(text.find("did you mean \"housing\""), std::string::npos) << text;
  }
  try {
    config::read_case_text(variant("\"shaft\""), "case.toml");
    ADD_FAILURE() << "damping to itself was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("relative to itself"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace raceway::run
