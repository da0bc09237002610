// A run whose state has a connector-owned block (examples/viscoelastic_mount.toml: a Maxwell
// arm in the mount): the recorder names the state after its block, the run starts with the arm
// relaxed at the static equilibrium (at rest: no force in the arm, no acceleration), and gravity
// is carried by the parallel spring alone.
#include <gtest/gtest.h>

#include <cmath>

#include "raceway/config/case_config.hpp"
#include "raceway/run/run_case.hpp"
#include "support/test_paths.hpp"

namespace raceway::run {
namespace {

TEST(ConnectorStateRun, MaxwellMountStartsRelaxedAtEquilibrium) {
  config::CaseOverrides shorter;
  shorter.duration = 0.01;
  const config::Case c = config::read_case(
      std::string(RACEWAY_SOURCE_DIR) + "/examples/viscoelastic_mount.toml", shorter);
  CaseRun run(c);
  const auto& channels = run.channels();
  const auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < channels.size(); ++i) {
      if (channels[i].name == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no channel " << name;
    return 0;
  };
  const int stroke = column("mount_arm.stroke.z"), force = column("mount_arm.force.z");
  const int z = column("instrument.z"), spring = column("mount_spring.force.z");
  EXPECT_EQ(channels[static_cast<std::size_t>(stroke)].unit, "m");
  std::vector<double> first;
  const auto outcome = run.integrate([&](double t, std::span<const double> row) {
    if (t == 0.0) first.assign(row.begin(), row.end());
    return true;
  });
  ASSERT_TRUE(outcome.complete) << outcome.message;
  ASSERT_FALSE(first.empty());
  // k0 carries the weight: z₀ = −m g / k0; the arm is relaxed there (stroke = deflection).
  const double weight = 2.0 * 9.80665;
  EXPECT_NEAR(first[static_cast<std::size_t>(z)], -weight / 2e5, 1e-9 * weight / 2e5);
  EXPECT_DOUBLE_EQ(first[static_cast<std::size_t>(stroke)], first[static_cast<std::size_t>(z)]);
  EXPECT_EQ(first[static_cast<std::size_t>(force)], 0.0);
  EXPECT_NEAR(first[static_cast<std::size_t>(spring)], -weight, 1e-9 * weight);
}

}  // namespace
}  // namespace raceway::run
