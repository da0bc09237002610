// Accuracy by default (issue 12): shipped examples at their default tolerances against a run
// 100x tighter, with the error metric of run/accuracy.hpp, and the warning for a vibration the
// tolerance in force cannot resolve.
#include "raceway/run/accuracy.hpp"

#include <gtest/gtest.h>

#include "raceway/config/case_config.hpp"
#include "raceway/run/run_case.hpp"
#include "support/test_paths.hpp"

namespace raceway::run {
namespace {

config::Case example(const std::string& name, double duration) {
  config::CaseOverrides o;
  o.duration = duration;
  return config::read_case(std::string(RACEWAY_SOURCE_DIR) + "/examples/" + name, o);
}

SecondHalf record(const config::Case& c) {
  CaseRun run(c);
  SecondHalf half(displacement_channels(run.channels()), c.simulation.duration);
  const auto outcome = run.integrate([&](double t, std::span<const double> row) {
    half.add(t, row);
    return true;
  });
  EXPECT_TRUE(outcome.complete) << outcome.message;
  return half;
}

// The worst error of the default run over all displacement signals, against 100x tighter.
double worst_error(const config::Case& c, bool pointwise) {
  config::Case tight = c;
  tight.simulation.solver = tightened(c.simulation.solver, 1.0 / c.simulation.sample_rate);
  const SecondHalf a = record(c), b = record(tight);
  const auto channels = CaseRun(c).channels();
  const auto errors = pointwise ? compare(channels, a, b)
                                : compare_statistics(channels, a, b, c.simulation.sample_rate);
  double worst = 0.0;
  for (const auto& e : errors) worst = std::max(worst, e.relative);
  EXPECT_FALSE(errors.empty());
  return worst;
}

TEST(Accuracy, ThesisFiveDofDefaultsWithinHalfAPercentOfATighterRun) {
  const config::Case c = example("thesis_5dof.toml", 0.3);
  ASSERT_TRUE(converges_pointwise(c.system));
  EXPECT_LT(worst_error(c, true), 5e-3);
}

TEST(Accuracy, RailPitDefaultsWithinHalfAPercentOfATighterRun) {
  const config::Case c = example("rail_axle_pit.toml", 0.5);
  ASSERT_FALSE(converges_pointwise(c.system)) << "a pit: the statistics metric";
  EXPECT_LT(worst_error(c, false), 5e-3);
}

// Classic absolute control at 1 nm on a shaft vibrating by ~12 nm: the integrator cannot
// resolve it, and the run says so by signal; the default vibration control does not warn.
TEST(Accuracy, UnresolvedVibrationIsWarnedByName) {
  config::Case c = example("thesis_5dof.toml", 0.1);
  const auto channels = CaseRun(c).channels();
  EXPECT_TRUE(dynamic_range_warnings(channels, record(c), c.simulation.solver).empty());
  c.simulation.solver.error_control = solver::ErrorControl::absolute;
  c.simulation.solver.absolute_tolerance = 1e-9;
  const auto warnings = dynamic_range_warnings(channels, record(c), c.simulation.solver);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("shaft."), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("error_control = \"vibration\""), std::string::npos) << warnings[0];
}

TEST(Accuracy, CompareMeasuresTheLargestDifferenceOverTheSecondHalf) {
  const std::vector<io::Channel> channels = {{"a.x", "m", "absolute displacement"}};
  SecondHalf run({0}, 1.0), reference({0}, 1.0);
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.1 * i, x = i % 2 == 0 ? 1.0 : -1.0;  // peak-to-peak 2
    const double early_error = t < 0.5 ? 5.0 : 0.0;         // ignored: first half
    const double ra[1] = {x + early_error + (i == 8 ? 0.01 : 0.0)}, rb[1] = {x};
    run.add(t, ra);
    reference.add(t, rb);
  }
  const auto errors = compare(channels, run, reference);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_DOUBLE_EQ(errors[0].peak_to_peak, 2.0);
  EXPECT_NEAR(errors[0].max_difference, 0.01, 1e-15);
  EXPECT_NEAR(errors[0].relative, 0.005, 1e-15);
}

}  // namespace
}  // namespace raceway::run
