// Friction on the sliding ring of a soft preload (issue 14 item 8; ESA paper, Hinque & Seiler
// 2018, Fig. 10: unit #3 enters gapping at ≈ 50 N and leaves it at ≈ 20 N). The shipped #3 pair
// (examples/esa_soft_preload_sine.toml) without its shaker input, loaded by a slow axial force
// on the shaft that rises to 65 N and falls back. The upper bearing gaps when the force on the
// shaft overcomes the spring, the shaft's weight and the friction that holds the shaft in the
// ring, F_pre + m g + F_c, and closes again at F_pre + m g − F_c: entry and exit differ by
// 2 F_c. Quasi-static: the 0.16 s cycle is 60 times the pair's 381 Hz period and 5 times the
// spring-only mode's (64 Hz) at the stroke's end.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include "raceway/config/case_config.hpp"
#include "raceway/model/equilibrium.hpp"
#include "raceway/run/run_case.hpp"
#include "support/test_paths.hpp"

namespace raceway::test::soft_preload_friction {

constexpr double kPeakLoad = 65.0;  // [N], below the snubber (100 µm of spring stroke ≈ 75 N)
constexpr double kCycle = 0.16;     // [s]

std::string soft_pair_text(const std::string& friction) {
  const std::string path = std::string(source_dir()) + "/examples/esa_soft_preload_sine.toml";
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // No shaker input: the housing rests.
  text = text.substr(0, text.find("[excitation]"));
  // The friction keys on the preload spring.
  const std::string preload = "preload = \"20 N\"\n";
  text.insert(text.find(preload) + preload.size(), friction);
  text.replace(text.find("duration = \"0.25 s\""), 19, "duration = \"0.16 s\"");
  return text + "[[load]]\ntype = \"table\"\nname = \"push\"\nbody = \"shaft\"\ntime = [0, \"" +
         std::to_string(kCycle / 2) + " s\", \"" + std::to_string(kCycle) + " s\"]\nz = [0, \"" +
         std::to_string(kPeakLoad) + " N\", 0]\n";
}

struct Gapping {
  double entry = NAN;  ///< axial force on the shaft when the upper bearing unloads [N]
  double exit = NAN;   ///< ... when it carries load again [N]
  double peak_friction = 0.0;
};

double applied_load(double t) {
  return t <= kCycle / 2 ? kPeakLoad * t / (kCycle / 2) : kPeakLoad * (kCycle - t) / (kCycle / 2);
}

Gapping gapping_loads(const std::string& friction) {
  const config::Case c = config::read_case_text(soft_pair_text(friction), "soft_friction.toml");
  const std::vector<std::string> channels = {"upper.loaded_elements", "belleville.force.z"};
  std::vector<std::string> selected = channels;
  const bool has_friction = !friction.empty();
  if (has_friction) selected.push_back("belleville.friction_force.z");
  run::CaseRun run(c, &selected);
  Gapping g;
  bool gapped = false;
  const auto outcome = run.integrate([&](double t, std::span<const double> row) {
    const bool loaded = row[0] > 0.0;
    if (has_friction) g.peak_friction = std::max(g.peak_friction, std::abs(row[2]));
    if (!gapped && !loaded && std::isnan(g.entry)) {
      g.entry = applied_load(t);
      gapped = true;
    } else if (gapped && loaded && std::isnan(g.exit)) {
      g.exit = applied_load(t);
      gapped = false;
    }
    return true;
  });
  EXPECT_TRUE(outcome.complete) << outcome.message;
  return g;
}

TEST(SoftPreloadFriction, GappingEntryAndExitDifferByTwiceTheFrictionForce) {
  const double weight = 1.55 * 9.80665;  // the shaft's, on the upper bearing
  // Without friction the pair gaps and closes at the spring's force plus the weight: F_pre + m g
  // less k × the bearings' deflections from the spring's reference (≈ 0.6 N), and closes 0.8 N
  // lower (the 186 N s/m damper at the shaft's 3.2 mm/s stroke rate). Measured: 34.57, 33.80 N.
  const Gapping free = gapping_loads("");
  EXPECT_NEAR(free.entry, 20.0 + weight, 1.0);
  EXPECT_NEAR(free.exit, free.entry, 1.0);
  // F_c = 15 N (half the paper's 50 − 20 N), Dahl with a 1 µm presliding displacement: the issue's
  // criterion, entry − exit = 2 F_c ± 10 %; each moves by F_c from the frictionless loads.
  // Measured: 48.79 and 18.77 N, 30.02 N apart.
  const double coulomb = 15.0;
  const Gapping rubbing = gapping_loads(
      "friction_force = \"15 N\"\nfriction_law = \"dahl\"\nfriction_stiffness = \"15 N/um\"\n");
  EXPECT_NEAR(rubbing.entry - rubbing.exit, 2.0 * coulomb, 0.1 * 2.0 * coulomb)
      << "entry " << rubbing.entry << " N, exit " << rubbing.exit << " N";
  EXPECT_NEAR(rubbing.entry, free.entry + coulomb, 0.1 * coulomb);
  EXPECT_NEAR(rubbing.exit, free.exit - coulomb, 0.1 * coulomb);
  // After 60 µm of sliding the Dahl force is F_c, never beyond (up to the integration error).
  EXPECT_LE(rubbing.peak_friction, coulomb * (1.0 + 1e-9)) << rubbing.peak_friction - coulomb;
  EXPECT_GT(rubbing.peak_friction, 0.999 * coulomb);
}

TEST(SoftPreloadFriction, FrictionIsRelaxedAtTheStaticEquilibrium) {
  // The equilibrium start has no friction force and the bristle at zero; the run starts there
  // at rest (no load yet): the first row's friction force is 0.
  const config::Case c = config::read_case_text(
      soft_pair_text("friction_force = \"15 N\"\nfriction_stiffness = \"15 N/um\"\n"),
      "soft_friction.toml");
  ASSERT_EQ(c.system.first_order_count, 1);
  model::SystemData data = model::make_data(c.system);
  const model::EquilibriumResult eq = model::static_equilibrium(c.system, data);
  ASSERT_EQ(eq.first_order.size(), 1u);
  EXPECT_EQ(eq.first_order[0], 0.0);
  const std::vector<std::string> selected = {"belleville.friction_force.z", "belleville.bristle.z"};
  run::CaseRun run(c, &selected);
  int rows = 0;
  run.integrate([&](double, std::span<const double> row) {
    EXPECT_EQ(row[0], 0.0);
    EXPECT_EQ(row[1], 0.0);
    return ++rows < 1;
  });
  EXPECT_EQ(rows, 1);
}

}  // namespace raceway::test::soft_preload_friction
