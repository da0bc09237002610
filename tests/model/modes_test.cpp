// Linearised modes at the static equilibrium (model/modes.hpp) against closed forms and the
// bearing layer's analytic stiffness.
#include "raceway/model/modes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "model/test_systems.hpp"
#include "raceway/config/case_config.hpp"
#include "raceway/model/equilibrium.hpp"
#include "raceway/statics/bearing_set.hpp"
#include "support/constants.hpp"
#include "support/test_paths.hpp"

namespace raceway::model {
namespace {

using ::raceway::test::constants::kTwoPi;

// ground —k1— m1 —k2— m2 along x.
System spring_chain(double m1, double m2, double k1, double k2, double damping = 0.0) {
  System system;
  Body ground;
  ground.name = "ground";
  ground.kind = BodyKind::ground;
  Body a;
  a.name = "first";
  a.mass = m1;
  a.state_index[0] = 0;
  a.translational_damping = damping;
  Body b = a;
  b.name = "second";
  b.mass = m2;
  b.translational_damping = 0.0;
  system.bodies = {ground, a, b};
  SpringDamper s1;
  s1.name = "k1";
  s1.body_a = 1;
  s1.body_b = 0;
  s1.stiffness[0] = k1;
  SpringDamper s2;
  s2.name = "k2";
  s2.body_a = 2;
  s2.body_b = 1;
  s2.stiffness[0] = k2;
  system.springs = {s1, s2};
  finalise(system);
  return system;
}

// Two masses in a chain: ω² are the roots of m1 m2 ω⁴ − (m1 k2 + m2 (k1 + k2)) ω² + k1 k2 = 0,
// and the shape ratio φ2/φ1 = k2/(k2 − m2 ω²). Linear forces: the differences are exact up to
// round-off, so both agree to 1e-9 relative.
TEST(Modes, TwoDofSpringChainClosedForm) {
  const double m1 = 2.0, m2 = 0.5, k1 = 1e5, k2 = 3e4;
  System system = spring_chain(m1, m2, k1, k2);
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  const ModalAnalysis modal = modal_analysis(system, data, eq.displacement);
  ASSERT_EQ(modal.modes.size(), 2u);
  const double b = m1 * k2 + m2 * (k1 + k2);
  const double root = std::sqrt(b * b - 4.0 * m1 * m2 * k1 * k2);
  const double w2[2] = {(b - root) / (2.0 * m1 * m2), (b + root) / (2.0 * m1 * m2)};
  for (int i = 0; i < 2; ++i) {
    const Mode& mode = modal.modes[static_cast<size_t>(i)];
    const double expected = std::sqrt(w2[i]) / kTwoPi;
    EXPECT_NEAR(mode.frequency / expected, 1.0, 1e-9) << i << ": " << mode.frequency;
    EXPECT_NEAR(mode.shape[1] / mode.shape[0] / (k2 / (k2 - m2 * w2[i])), 1.0, 1e-9) << i;
    // M-normalised.
    EXPECT_NEAR(m1 * mode.shape[0] * mode.shape[0] + m2 * mode.shape[1] * mode.shape[1], 1.0,
                1e-12);
  }
  EXPECT_EQ(modal.stiffness_asymmetry, 0.0);
  EXPECT_EQ(dof_label(system, modal.modes[1].dominant_dof), "first.x");
  // Undamped system: the damped modes are the same frequencies with ζ = 0.
  ASSERT_EQ(modal.damped.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(modal.damped[static_cast<size_t>(i)].frequency / modal.modes[i].frequency, 1.0,
                1e-9);
    EXPECT_NEAR(modal.damped[static_cast<size_t>(i)].damping_ratio, 0.0, 1e-9);
  }
}

// One mass, spring k and damper c to ground: λ = −ζω ± iω√(1 − ζ²), ζ = c/(2√(km)).
TEST(Modes, DampedSingleDofClosedForm) {
  const double m = 3.0, k = 2e5, c = 150.0;
  System system = spring_chain(m, 1.0, k, 1.0, c);
  system.bodies.pop_back();  // drop the second mass and its spring
  system.springs.pop_back();
  finalise(system);
  SystemData data = make_data(system);
  const ModalAnalysis modal = modal_analysis(system, data, std::vector<double>(1, 0.0));
  ASSERT_EQ(modal.modes.size(), 1u);
  const double omega = std::sqrt(k / m);
  const double zeta = c / (2.0 * std::sqrt(k * m));
  EXPECT_NEAR(modal.modes[0].frequency / (omega / kTwoPi), 1.0, 1e-9);
  ASSERT_EQ(modal.damped.size(), 1u);
  EXPECT_NEAR(modal.damped[0].frequency / (omega * std::sqrt(1.0 - zeta * zeta) / kTwoPi), 1.0,
              1e-8);
  EXPECT_NEAR(modal.damped[0].damping_ratio / zeta, 1.0, 1e-8);
  EXPECT_EQ(dof_label(system, modal.damped[0].dominant_dof), "first.x");
}

// Free–free pair (k1 = 0): a rigid-body root ω² = 0 (reported as exactly 0) and
// ω² = k2 (m1 + m2)/(m1 m2).
TEST(Modes, FreeFreePairHasZeroRoot) {
  const double m1 = 2.0, m2 = 0.5, k2 = 3e4;
  System system = spring_chain(m1, m2, 0.0, k2);
  SystemData data = make_data(system);
  const ModalAnalysis modal =
      modal_analysis(system, data, std::vector<double>(2, 0.0), {.damped = false});
  ASSERT_EQ(modal.modes.size(), 2u);
  EXPECT_EQ(modal.modes[0].eigenvalue, 0.0);
  EXPECT_EQ(modal.modes[0].frequency, 0.0);
  EXPECT_NEAR(modal.modes[1].frequency / (std::sqrt(k2 * (m1 + m2) / (m1 * m2)) / kTwoPi), 1.0,
              1e-9);
  EXPECT_TRUE(modal.damped.empty());
}

// A shaft on two bearings at ±a to ground.
System shaft_on_two_bearings(const geometry::BearingGeometry& geometry,
                             std::initializer_list<int> dofs, bearing::StiffnessAngle angle,
                             double a) {
  System system = test::shaft_on_bearing(geometry, 4.0, dofs, angle);
  system.bodies[1].diametral_inertia = 0.02;
  system.bearings[0].inner_position = -a;
  system.bearings[0].name = "front";
  BearingConnector rear = system.bearings[0];
  rear.name = "rear";
  rear.inner_position = a;
  system.bearings.push_back(rear);
  system.gravity = {9.81, 0.0, 0.0};
  finalise(system);
  return system;
}

// Shaft free in x on two deep-groove bearings under gravity: f = √(k/m)/2π with k the sum of the
// bearings' analytic ∂Fx/∂x (bearing::evaluate, output_jacobian) at the equilibrium, to 0.1 %.
TEST(Modes, ShaftOnTwoBearingsMatchesAnalyticStiffness) {
  const auto geometry = test::catalogue_bearing("SKF 6205-2RS JEM");
  System system = shaft_on_two_bearings(geometry, {0}, bearing::StiffnessAngle::free, 0.1);
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  const ModalAnalysis modal = modal_analysis(system, data, eq.displacement);
  generalised_forces(system, data, 0.0, eq.displacement.data(), std::vector<double>(1, 0.0).data(),
                     false);
  double k = 0.0;
  for (size_t b = 0; b < 2; ++b) {
    bearing::BearingData d = bearing::make_data(system.bearings[b].model);
    bearing::evaluate(system.bearings[b].model, data.bearing_u[b], {}, d, bearing::output_all);
    k += d.stiffness(0, 0);
  }
  const double expected = std::sqrt(k / 4.0) / kTwoPi;
  ASSERT_EQ(modal.modes.size(), 1u);
  EXPECT_NEAR(modal.modes[0].frequency / expected, 1.0, 1e-3)
      << modal.modes[0].frequency << " Hz, analytic " << expected << " Hz";
  EXPECT_GT(expected, 100.0);
}

// The 5-DOF shaft (x, y, z, θx, θy) on two deep-groove bearings with gravity and a thrust load:
// every frequency equals that of the analytic assembly K = Σ_b T_bᵀ K_b T_b, u_b = T_b q
// (u = (x + a θy, y − a θx, z, θx, θy) at the bearing's axial position a), to 0.1 %. With K held
// at the free contact angle the differenced K is symmetric to round-off; with K following the
// angle it is not quite (reported, small).
TEST(Modes, FiveDofShaftMatchesAnalyticAssembly) {
  const auto geometry = test::catalogue_bearing("SKF 6205-2RS JEM");
  for (const auto angle : {bearing::StiffnessAngle::free, bearing::StiffnessAngle::actual}) {
    System system = shaft_on_two_bearings(geometry, {0, 1, 2, 3, 4}, angle, 0.08);
    Load thrust;
    thrust.name = "thrust";
    thrust.body = 1;
    thrust.value = {0.0, 0.0, 300.0, 0.0, 0.0};
    system.loads.push_back(thrust);
    SystemData data = make_data(system);
    const auto eq = static_equilibrium(system, data);
    const ModalAnalysis modal = modal_analysis(system, data, eq.displacement);
    generalised_forces(system, data, 0.0, eq.displacement.data(),
                       std::vector<double>(5, 0.0).data(), false);
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(5, 5);
    for (size_t b = 0; b < 2; ++b) {
      const double a = system.bearings[b].inner_position;
      Eigen::Matrix<double, 5, 5> t = Eigen::Matrix<double, 5, 5>::Identity();
      t(0, 4) = a;
      t(1, 3) = -a;
      bearing::BearingData d = bearing::make_data(system.bearings[b].model);
      bearing::evaluate(system.bearings[b].model, data.bearing_u[b], {}, d, bearing::output_all);
      k += t.transpose() * d.stiffness * t;
    }
    const Eigen::MatrixXd m = modal.mass.asDiagonal();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(0.5 * (k + k.transpose()), m);
    ASSERT_EQ(modal.modes.size(), 5u);
    for (int i = 0; i < 5; ++i) {
      const double expected = std::sqrt(solver.eigenvalues()[i]) / kTwoPi;
      EXPECT_NEAR(modal.modes[static_cast<size_t>(i)].frequency / expected, 1.0, 1e-3)
          << "mode " << i + 1 << ": " << modal.modes[static_cast<size_t>(i)].frequency
          << " Hz, analytic " << expected << " Hz";
      EXPECT_GT(expected, 10.0);
    }
    const double analytic_asymmetry =
        (k - k.transpose()).cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff();
    if (angle == bearing::StiffnessAngle::free) {
      EXPECT_LT(modal.stiffness_asymmetry, 1e-6);
    } else {
      EXPECT_NEAR(modal.stiffness_asymmetry, analytic_asymmetry, 1e-3);
      EXPECT_LT(modal.stiffness_asymmetry, 0.05);
    }
  }
}

// ESA hard-preloaded pair (1 axial DOF): √(K_pair/m)/2π with K_pair = 2 dF_a/dδ_a of
// statics::axial_preload (closed form, thesis eq. 3.18) at the 160 N preload, to 0.1 %.
TEST(Modes, EsaHardPairAxialModeFromStatics) {
  config::Case c =
      config::read_case(std::string(RACEWAY_SOURCE_DIR) + "/examples/esa_hard_preload_sine.toml");
  System& system = c.system;
  system.excited = false;
  system.excitation = BaseExcitation::none();
  system.gravity = {0, 0, 0};
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  const ModalAnalysis modal = modal_analysis(system, data, eq.displacement);
  const double k_single = statics::axial_preload(system.bearings[0].model, 160.0).axial_stiffness;
  const double expected = std::sqrt(2.0 * k_single / 1.55) / kTwoPi;
  ASSERT_EQ(modal.modes.size(), 1u);
  EXPECT_NEAR(modal.modes[0].frequency / expected, 1.0, 1e-3)
      << modal.modes[0].frequency << " Hz, statics " << expected << " Hz";
}

TEST(Modes, WrongDisplacementSizeIsRejected) {
  System system = spring_chain(1.0, 1.0, 1.0, 1.0);
  SystemData data = make_data(system);
  EXPECT_THROW(modal_analysis(system, data, std::vector<double>(3, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::model
