// Statics sees the same defects as the dynamics: a pit under the most loaded element of a
// radially loaded bearing takes that element's load to zero and its neighbours carry it, and
// the case file's [[bearing.defect]] list reaches `raceway static`.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../app/cli_runner.hpp"
#include "../support/scratch_directory.hpp"
#include "raceway/config/catalogue.hpp"
#include "raceway/statics/bearing_set.hpp"

namespace raceway::statics {
namespace {

SetEquilibrium radial_equilibrium(const surface::DefectSet& defects) {
  BearingSetSpec spec;
  spec.bearings = {*config::Catalogue::builtin().find("Harris 209 deep groove")};
  spec.bearings[0].diametral_clearance = 0.015e-3;
  spec.defects = {defects};
  const BearingSetModel model = compile_set(spec);
  LoadCase load;
  load.load[0] = 4450.0;  // Harris' 209 example, towards +x: element 0 (ψ = 0) is the most loaded
  load.fixed = {false, false, true, true, true};
  return solve(model, load);
}

TEST(DefectStatics, PitUnderMostLoadedElementUnloadsIt) {
  const SetEquilibrium healthy = radial_equilibrium({});
  const auto& q0 = healthy.bearing_data[0].load;
  const int z = static_cast<int>(q0.size());
  ASSERT_EQ(std::max_element(q0.begin(), q0.end()) - q0.begin(), 0);

  surface::DefectSet defects;
  surface::Pit pit;  // 3 mm wide, 0.1 mm deep step at ψ = 0: the ball drops 0.1 mm ≫ δ
  pit.profile = surface::make_profile(surface::PitShape::step, 3e-3, 0.1e-3);
  defects.pits.push_back(pit);
  const SetEquilibrium pitted = radial_equilibrium(defects);
  const auto& q = pitted.bearing_data[0].load;
  EXPECT_EQ(q[0], 0.0);
  EXPECT_GT(q[1], 1.2 * q0[1]);
  EXPECT_GT(q[z - 1], 1.2 * q0[z - 1]);
  EXPECT_NEAR(q[1], q[z - 1], 1e-9 * q[1]);  // symmetric about the load line
  // Still carries the load, with the shaft sitting lower.
  EXPECT_NEAR(pitted.forces[0], 4450.0, 1e-6);
  EXPECT_GT(pitted.displacement[0], healthy.displacement[0]);
}

TEST(DefectStatics, StaticCaseFileReadsDefects) {
  test::ScratchDirectory dir;
  const std::string file = dir.file("pitted.toml");
  std::ofstream(file) << "[bearing]\ncatalogue = \"Harris 209 deep groove\"\n"
                         "diametral_clearance = \"0.015 mm\"\n"
                         "[[bearing.defect]]\ntype = \"pit\"\nsurface = \"outer_race\"\n"
                         "shape = \"step\"\nwidth = \"3 mm\"\ndepth = \"0.1 mm\"\n"
                         "[load]\nradial_x = \"4.45 kN\"\n";
  const auto r = test::run_cli("static '" + file + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["elements"][0]["load"].get<double>(), 0.0);
  EXPECT_GT(json["elements"][1]["load"].get<double>(), 0.0);

  std::ofstream(file) << "[bearing]\ncatalogue = \"Harris 209 deep groove\"\n"
                         "[[bearing.defect]]\ntype = \"pit\"\nsurface = \"outer_race\"\n"
                         "shape = \"circular\"\nwidth = \"3 mm\"\ndepth = \"2 mm\"\n"
                         "[load]\nradial_x = \"4.45 kN\"\n";
  const auto bad = test::run_cli("static '" + file + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bearing.defect[0].depth"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("half its width"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace raceway::statics
