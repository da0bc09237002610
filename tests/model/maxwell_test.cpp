// A connector that owns a first-order state (DESIGN.md §6 state blocks): the Maxwell element, a
// spring k in series with a dashpot c, c ẇ = k (Δ − w), f = k (Δ − w). Checked against its
// closed forms: stress relaxation, the harmonic response to a prescribed base motion, the roots
// of a mass on a Maxwell support, and the state layout, labels and statics it implies.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "raceway/model/equilibrium.hpp"
#include "raceway/model/modes.hpp"
#include "raceway/model/system.hpp"
#include "raceway/solver/integrator.hpp"
#include "support/constants.hpp"

namespace raceway::model {
namespace {

using ::raceway::test::constants::kTwoPi;

solver::Options tight() {
  solver::Options o;
  o.relative_tolerance = 1e-12;
  o.absolute_tolerance = 1e-20;
  o.velocity_scale = 1.0;
  return o;
}

Body ground_body(const char* name, BodyKind kind = BodyKind::ground) {
  Body b;
  b.name = name;
  b.kind = kind;
  return b;
}

ViscoelasticElement maxwell(int a, int b, int dof, double k, double c) {
  return maxwell_element("arm", a, b, dof, k, c);
}

// Ends held, spring stretched by s0 at t = 0 (w(0) = −s0 with Δ = 0): the force relaxes as
// f(t) = k s0 e^{−t k/c} (Findley, Creep and relaxation of viscoelastic materials, §5.2).
TEST(Maxwell, StressRelaxationFollowsTheExponential) {
  const double k = 2e5, c = 400.0, s0 = 1e-4;  // τ = 2 ms
  System system;
  system.bodies = {ground_body("ground"), ground_body("frame")};
  system.viscoelastic = {maxwell(1, 0, 0, k, c)};
  finalise(system);
  ASSERT_EQ(system.dof_count, 0);
  ASSERT_EQ(system.first_order_count, 1);
  ASSERT_EQ(system.state_size(), 1);
  SystemData data = make_data(system);
  const double tau = c / k;
  double worst = 0.0;
  int outputs = 0;
  const auto outcome = solver::integrate(
      system, data, {-s0}, 0.0, 5.0 * tau, tau / 20.0, tight(),
      [&](double t, const std::vector<double>& y) {
        std::vector<double> ydot(1);
        rhs(system, data, t, y.data(), ydot.data());
        const double expected = k * s0 * std::exp(-t / tau);
        worst = std::max(worst, std::abs(data.viscoelastic_force[0][0] - expected) / (k * s0));
        ++outputs;
        return true;
      });
  ASSERT_TRUE(outcome.complete) << outcome.message;
  EXPECT_EQ(outputs, 101);
  EXPECT_LT(worst, 1e-8);
}

// The frame (a base body) moves as d(t) = D sin ωt (the sine excitation's displacement,
// D = −A/ω²); from w(0) = 0 the stroke is
//   w(t) = D a/(a² + ω²) (a sin ωt − ω cos ωt) + D a ω/(a² + ω²) e^{−a t},  a = k/c,
// and the force f = k (d − w) settles to |K*| D with |K*| = k ω c/√(k² + ω²c²).
TEST(Maxwell, HarmonicResponseToBaseMotionMatchesTheClosedForm) {
  const double k = 1e5, c = 100.0, frequency = 50.0, acceleration = 10.0;
  const double omega = kTwoPi * frequency, a = k / c;
  const double amplitude = -acceleration / (omega * omega);
  System system;
  system.bodies = {ground_body("ground"), ground_body("table", BodyKind::base)};
  system.viscoelastic = {maxwell(1, 0, 0, k, c)};
  system.excitation = BaseExcitation::sine(frequency, acceleration);
  system.excited = true;
  system.excitation_axis = 0;
  finalise(system);
  SystemData data = make_data(system);
  double worst = 0.0, steady_peak = 0.0;
  const double scale = k * std::abs(amplitude);
  const auto outcome = solver::integrate(
      system, data, {0.0}, 0.0, 0.2, 1.0 / 20000.0, tight(),
      [&](double t, const std::vector<double>& y) {
        const double d = amplitude * std::sin(omega * t);
        const double g = amplitude * a / (a * a + omega * omega);
        const double w = g * (a * std::sin(omega * t) - omega * std::cos(omega * t)) +
                         g * omega * std::exp(-a * t);
        worst = std::max(worst, std::abs(y[0] - w) / std::abs(amplitude));
        std::vector<double> ydot(1);
        rhs(system, data, t, y.data(), ydot.data());
        worst = std::max(worst, std::abs(data.viscoelastic_force[0][0] - k * (d - w)) / scale);
        if (t > 0.1) steady_peak = std::max(steady_peak, std::abs(data.viscoelastic_force[0][0]));
        return true;
      });
  ASSERT_TRUE(outcome.complete) << outcome.message;
  EXPECT_LT(worst, 1e-8);
  const double dynamic_stiffness = k * omega * c / std::hypot(k, omega * c);
  EXPECT_NEAR(steady_peak, dynamic_stiffness * std::abs(amplitude),
              1e-3 * dynamic_stiffness * std::abs(amplitude));  // sampled peak: 20 kHz / 50 Hz
}

// Mass m on a Maxwell support to ground: m s² (k + c s) + k c s = 0, i.e. s = 0 (the mass has
// no static support) and s² + (k/c) s + k/m = 0.
System mass_on_maxwell(double mass, double k, double c) {
  System system;
  Body body;
  body.name = "mass";
  body.mass = mass;
  body.state_index[0] = 0;
  system.bodies = {ground_body("ground"), body};
  system.viscoelastic = {maxwell(1, 0, 0, k, c)};
  finalise(system);
  return system;
}

TEST(Maxwell, ModesOfAMassOnAMaxwellSupportAreTheClosedFormRoots) {
  const double mass = 1.5, k = 1e4, c = 1e3;
  System system = mass_on_maxwell(mass, k, c);
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  ASSERT_EQ(eq.first_order.size(), 1u);
  const ModalAnalysis modal = modal_analysis(system, data, eq.displacement);
  const double sigma = k / (2.0 * c);
  const double omega_d = std::sqrt(k / mass - sigma * sigma);
  ASSERT_EQ(modal.damped.size(), 1u);
  EXPECT_NEAR(modal.damped[0].eigenvalue.real(), -sigma, 1e-8 * std::sqrt(k / mass));
  EXPECT_NEAR(modal.damped[0].eigenvalue.imag(), omega_d, 1e-8 * omega_d);
  EXPECT_NEAR(modal.damped[0].undamped_frequency, std::sqrt(k / mass) / kTwoPi,
              1e-8 * std::sqrt(k / mass));
  EXPECT_NEAR(modal.damped[0].damping_ratio, sigma / std::sqrt(k / mass), 1e-8);
  ASSERT_EQ(modal.real_roots.size(), 1u);
  EXPECT_EQ(modal.real_roots[0], 0.0) << "no static support: a zero root";
  // Statics sees the element relaxed: no stiffness, a zero undamped root.
  ASSERT_EQ(modal.modes.size(), 1u);
  EXPECT_EQ(modal.modes[0].eigenvalue, 0.0);
}

// With a parallel spring k0 (a standard linear solid mount) the roots solve the cubic
// m c s³ + m k s² + (k0 + k) c s + k0 k = 0; one is real (the relaxation), two a pair.
TEST(Maxwell, StandardLinearSolidMountRootsSolveTheCubic) {
  const double mass = 2.0, k0 = 5e4, k = 2e5, c = 300.0;
  System system = mass_on_maxwell(mass, k, c);
  SpringDamper spring;
  spring.name = "k0";
  spring.body_a = 1;
  spring.body_b = 0;
  spring.stiffness[0] = k0;
  system.springs = {spring};
  finalise(system);
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  const ModalAnalysis modal = modal_analysis(system, data, eq.displacement);
  ASSERT_EQ(modal.damped.size(), 1u);
  ASSERT_EQ(modal.real_roots.size(), 1u);
  const auto cubic = [&](std::complex<double> s) {
    return mass * c * s * s * s + mass * k * s * s + (k0 + k) * c * s + k0 * k;
  };
  const std::complex<double> pair = modal.damped[0].eigenvalue;
  const double scale = std::abs(mass * c * pair * pair * pair);
  EXPECT_LT(std::abs(cubic(pair)), 1e-8 * scale);
  EXPECT_LT(std::abs(cubic(modal.real_roots[0])), 1e-8 * scale);
  // Undamped (relaxed) modes see k0 alone.
  ASSERT_EQ(modal.modes.size(), 1u);
  EXPECT_NEAR(modal.modes[0].frequency, std::sqrt(k0 / mass) / kTwoPi, 1e-8 * std::sqrt(k0 / mass));
}

TEST(Maxwell, StateBlocksLayoutAndLabels) {
  System system = mass_on_maxwell(1.0, 1e4, 10.0);
  system.viscoelastic[0].branches[0].series_stiffness[1] = 2e4;
  system.viscoelastic[0].branches[0].damping[1] = 20.0;
  system.bodies[1].state_index[1] = 0;
  finalise(system);
  ASSERT_EQ(system.dof_count, 2);
  ASSERT_EQ(system.first_order_count, 2);
  ASSERT_EQ(system.blocks.size(), 2u);
  EXPECT_EQ(system.blocks[0].order, StateOrder::second);
  EXPECT_EQ(system.blocks[0].owner_name, "mass");
  EXPECT_EQ(system.blocks[1].order, StateOrder::first);
  EXPECT_EQ(system.blocks[1].owner, StateOwner::viscoelastic);
  EXPECT_EQ(system.blocks[1].offset, 0);
  EXPECT_EQ(system.blocks[1].size, 2);
  EXPECT_EQ(state_label(system, 0), "mass.x");
  EXPECT_EQ(state_label(system, 3), "mass.velocity.y");
  EXPECT_EQ(state_label(system, 5), "arm.stroke.y");

  // The stage writes only its block: ż = (k/c)(Δ − w) per DOF, forces ∓f on the bodies.
  SystemData data = make_data(system);
  const std::vector<double> y = {1e-3, 2e-3, 0.0, 0.0, 4e-4, 5e-4};
  std::vector<double> ydot(6);
  ASSERT_TRUE(rhs(system, data, 0.0, y.data(), ydot.data()));
  EXPECT_DOUBLE_EQ(ydot[4], 1e4 / 10.0 * (1e-3 - 4e-4));
  EXPECT_DOUBLE_EQ(ydot[5], 2e4 / 20.0 * (2e-3 - 5e-4));
  EXPECT_DOUBLE_EQ(ydot[2], -1e4 * (1e-3 - 4e-4) / 1.0);

  // Relaxed states: w = Δ, so a system started there is at rest.
  const auto relaxed = relaxed_first_order_states(system, y.data());
  EXPECT_EQ(relaxed, (std::vector<double>{1e-3, 2e-3}));
}

TEST(Maxwell, NeedsBothStiffnessAndDamping) {
  System system = mass_on_maxwell(1.0, 1e4, 10.0);
  system.viscoelastic[0].branches[0].damping[0] = 0.0;
  EXPECT_THROW(finalise(system), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::model
