#include "raceway/config/case_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "raceway/core/error.hpp"
#include "raceway/statics/bearing_set.hpp"
#include "support/test_paths.hpp"

namespace raceway::config {
namespace {

std::string example(const std::string& name) {
  std::ifstream in(std::string(RACEWAY_SOURCE_DIR) + "/examples/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CaseConfig, ThesisFiveDofExample) {
  const Case c = read_case(std::string(RACEWAY_SOURCE_DIR) + "/examples/thesis_5dof.toml");
  const auto& s = c.system;
  EXPECT_EQ(s.dof_count, 5);
  ASSERT_EQ(s.bearings.size(), 2u);
  EXPECT_EQ(s.bearings[0].orientation, 1);
  EXPECT_EQ(s.bearings[1].orientation, -1);
  // Hard preload by force: the offset is the statics solution for 10 N (thesis eq. 3.18).
  const auto preload = statics::axial_preload(s.bearings[0].model, 10.0);
  EXPECT_DOUBLE_EQ(s.bearings[0].axial_offset, preload.axial_displacement);
  EXPECT_GT(s.bearings[0].axial_offset, 0.0);
  EXPECT_NEAR(s.gravity[0], 9.80665, 1e-12);
  EXPECT_NEAR(s.bodies[1].mass, 5.5, 1e-12);
  EXPECT_NEAR(s.speed_profiles[0].at(1.0).speed, 5000 * 2 * M_PI / 60, 1e-9);
  EXPECT_NEAR(c.simulation.sample_rate, 20000.0, 1e-9);
  EXPECT_EQ(c.simulation.solver.method, solver::Method::arkode_explicit);
}

TEST(CaseConfig, EveryShippedExampleReads) {
  for (const char* name :
       {"thesis_2dof.toml", "thesis_3dof.toml", "thesis_5dof.toml", "esa_hard_preload_sine.toml",
        "esa_soft_preload_sine.toml", "rail_axle.toml"}) {
    EXPECT_NO_THROW(read_case(std::string(RACEWAY_SOURCE_DIR) + "/examples/" + name)) << name;
  }
}

TEST(CaseConfig, OverridesReplaceSimulationValues) {
  CaseOverrides o;
  o.duration = 0.01;
  o.sample_rate = 5000.0;
  const Case c = read_case(std::string(RACEWAY_SOURCE_DIR) + "/examples/thesis_2dof.toml", o);
  EXPECT_DOUBLE_EQ(c.simulation.duration, 0.01);
  EXPECT_DOUBLE_EQ(c.simulation.sample_rate, 5000.0);
}

// Replace `from` by `to` in the thesis example and return the error it raises.
InputError error_of(const std::string& from, const std::string& to,
                    const std::string& file = "thesis_5dof.toml") {
  std::string text = example(file);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    read_case_text(text, "case.toml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error after replacing " << from << " by " << to;
  return InputError({}, "", "", "");
}

TEST(CaseConfig, UnbalanceIsMassTimesEccentricityOrGivenAsTheProduct) {
  std::string text = example("thesis_5dof_defects.toml");
  const Case with_mass = read_case_text(text, "case.toml");
  const std::string from = "mass = \"2 g\"\neccentricity = \"10 mm\"";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "unbalance = 2e-5");
  const Case with_product = read_case_text(text, "case.toml");
  ASSERT_EQ(with_mass.system.loads.size(), with_product.system.loads.size());
  EXPECT_DOUBLE_EQ(with_mass.system.loads.back().unbalance, 2e-5);
  EXPECT_DOUBLE_EQ(with_product.system.loads.back().unbalance, 2e-5);
  const auto e = error_of("eccentricity = \"10 mm\"", "eccentricity = \"10 mm\"\nunbalance = 2e-5",
                          "thesis_5dof_defects.toml");
  EXPECT_NE(e.problem().find("not both"), std::string::npos) << e.what();
}

TEST(CaseConfig, UnknownBodyInConnector) {
  const auto e = error_of("between = [\"shaft\", \"ground\"]\npositions = [\"-100 mm\"",
                          "between = [\"shaf\", \"ground\"]\npositions = [\"-100 mm\"");
  EXPECT_EQ(e.key(), "connector[0].between");
  EXPECT_NE(e.problem().find("did you mean \"shaft\"?"), std::string::npos) << e.what();
  EXPECT_GT(e.where().line, 0);
}

TEST(CaseConfig, UnknownDof) {
  const auto e = error_of("\"theta_x\", \"theta_y\"]", "\"theta_x\", \"tetha_y\"]");
  EXPECT_EQ(e.key(), "body[0].dofs");
  EXPECT_NE(e.problem().find("did you mean \"theta_y\"?"), std::string::npos) << e.what();
}

TEST(CaseConfig, MassWithWrongUnit) {
  const auto e = error_of("mass = \"5.5 kg\"", "mass = \"5.5 N\"");
  EXPECT_EQ(e.key(), "body[0].mass");
  EXPECT_NE(e.problem().find("'N' is a force, not a mass"), std::string::npos) << e.what();
}

TEST(CaseConfig, MissingMassOfAFreeBody) {
  const auto e = error_of("mass = \"5.5 kg\"\n", "\n");
  EXPECT_EQ(e.key(), "body[0].mass");
  EXPECT_NE(e.problem().find("required key is missing"), std::string::npos) << e.what();
}

TEST(CaseConfig, TypoInBodyKey) {
  const auto e = error_of("polar_inertia", "polar_inertai");
  EXPECT_EQ(e.key(), "body[0].polar_inertai");
  EXPECT_NE(e.problem().find("did you mean 'polar_inertia'?"), std::string::npos) << e.what();
}

TEST(CaseConfig, RollerBearingCannotBeAxiallyPreloaded) {
  const auto e = error_of(
      "[connector.bearing]\nname = \"thesis-like angular contact, 8 balls\"\n"
      "type = \"angular_contact_ball\"",
      "[connector.bearing]\ncatalogue = \"F-803419.ZL\"\n[connector.unused]\n"
      "type = \"x\"");
  EXPECT_EQ(e.key(), "connector[0].preload");
  EXPECT_NE(e.problem().find("carries no axial load"), std::string::npos) << e.what();
}

TEST(CaseConfig, ExcitationNeedsABaseBody) {
  std::string text = example("thesis_2dof.toml") +
                     "\n[excitation]\ntype = \"sine\"\ndirection = \"x\"\nfrequency = \"50 Hz\"\n"
                     "amplitude = \"1 g\"\n";
  try {
    read_case_text(text, "case.toml");
    FAIL() << "an excitation without a base body was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("needs a body of type = \"base\""), std::string::npos) << e.what();
  }
}

TEST(CaseConfig, NamesMustMakeValidSignalNames) {
  const auto e = error_of("name = \"shaft\"", "name = \"shaft/1\"");
  EXPECT_EQ(e.key(), "body[0].name");
  EXPECT_NE(e.problem().find("letters, digits"), std::string::npos) << e.what();
}

TEST(CaseConfig, FixedStepOnlyForRk4) {
  const auto e = error_of("relative_tolerance = 1e-6", "step = \"1 us\"");
  EXPECT_EQ(e.key(), "simulation.step");
  EXPECT_NE(e.problem().find("integrator = \"rk4\" only"), std::string::npos) << e.what();
}

// Error control (docs/case_file.md "Accuracy"): vibration-scaled by default, with the
// Dormand–Prince pair for arkode and the per-method default ε; the classic control on request.
TEST(CaseConfig, AccuracyDefaultsAndKeys) {
  const Case c = read_case(std::string(RACEWAY_SOURCE_DIR) + "/examples/thesis_5dof.toml");
  EXPECT_EQ(c.simulation.solver.error_control, solver::ErrorControl::vibration);
  EXPECT_EQ(c.simulation.solver.explicit_table, solver::ExplicitTable::dormand_prince_5);
  EXPECT_DOUBLE_EQ(c.simulation.solver.vibration_tolerance, 1e-6);
  EXPECT_DOUBLE_EQ(c.simulation.solver.absolute_tolerance, 1e-18);
  const Case rail = read_case(std::string(RACEWAY_SOURCE_DIR) + "/examples/rail_axle.toml");
  EXPECT_DOUBLE_EQ(rail.simulation.solver.vibration_tolerance, 1e-5) << "cvode";
  std::string text = example("thesis_5dof.toml");
  text.replace(text.find("relative_tolerance = 1e-6"), 25, "error_control = \"absolute\"");
  const Case classic = read_case_text(text, "case.toml");
  EXPECT_EQ(classic.simulation.solver.error_control, solver::ErrorControl::absolute);
  EXPECT_DOUBLE_EQ(classic.simulation.solver.absolute_tolerance, 1e-10);
}

TEST(CaseConfig, VibrationToleranceOnlyWithVibrationControl) {
  const auto e = error_of("relative_tolerance = 1e-6",
                          "error_control = \"absolute\"\nvibration_tolerance = 1e-5");
  EXPECT_EQ(e.key(), "simulation.vibration_tolerance");
  EXPECT_NE(e.problem().find("error_control = \"vibration\" only"), std::string::npos) << e.what();
}

TEST(CaseConfig, ExplicitTableOnlyForArkode) {
  const auto e = error_of("integrator = \"arkode\"",
                          "integrator = \"cvode\"\nexplicit_table = \"verner_8_5_6\"");
  EXPECT_EQ(e.key(), "simulation.explicit_table");
  const auto unknown = error_of("relative_tolerance = 1e-6", "explicit_table = \"verner\"");
  EXPECT_EQ(unknown.key(), "simulation.explicit_table");
}

}  // namespace
}  // namespace raceway::config
