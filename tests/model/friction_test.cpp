// Coulomb friction in parallel with a spring (issue 14 item 8, model::FrictionLaw): the loop a
// displacement cycle draws, against Coulomb's rectangle 4 F_c X and the laws' closed forms; the
// Dahl bristle as a first-order state block (layout, labels, relaxed in statics, energy).
//
// Rig: a base body (the shaker table, prescribed d(t) = X sin ωt up to sign, no start window)
// and ground, joined by a friction-only spring_damper. No body has a DOF: the motion is exactly
// prescribed, so the loop is the law's own, quasi-static or not.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "raceway/model/equilibrium.hpp"
#include "raceway/model/system.hpp"
#include "raceway/solver/integrator.hpp"
#include "support/constants.hpp"

namespace raceway::model::friction_test {

using ::raceway::test::constants::kTwoPi;

constexpr double kCoulomb = 10.0;      // F_c [N]
constexpr double kAmplitude = 100e-6;  // X [m]

Body fixed_body(const char* name, BodyKind kind) {
  Body b;
  b.name = name;
  b.kind = kind;
  return b;
}

// Table (A) sliding on ground (B) along z with d(t) = −(a/ω²) sin ωt = X sin(ωt + π).
System friction_rig(double frequency, FrictionLaw law, double regularisation) {
  System system;
  system.bodies = {fixed_body("ground", BodyKind::ground), fixed_body("table", BodyKind::base)};
  const double omega = kTwoPi * frequency;
  system.excitation = BaseExcitation::sine(frequency, kAmplitude * omega * omega).with_fade_in(0.0);
  system.excited = true;
  system.excitation_axis = 2;
  SpringDamper sp;
  sp.name = "slide";
  sp.body_a = 1;
  sp.body_b = 0;
  sp.friction_law = law;
  sp.friction_force[2] = kCoulomb;
  if (law == FrictionLaw::dahl) sp.friction_stiffness = kCoulomb / regularisation;
  if (law == FrictionLaw::tanh) sp.friction_velocity = regularisation;
  system.springs = {sp};
  finalise(system);
  return system;
}

solver::Options tight() {
  solver::Options o;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-16;
  o.velocity_scale = 1.0;
  return o;
}

// ∮ f dΔ over the last of `periods` cycles (trapezoid on `per_period` samples a cycle): the
// energy the friction dissipates per cycle [J].
double loop_area(const System& system, double frequency, int periods, int per_period) {
  SystemData data = make_data(system);
  const double period = 1.0 / frequency;
  std::vector<double> force, displacement;
  const std::vector<double> start(static_cast<size_t>(system.state_size()), 0.0);
  auto sample = [&](double t, const std::vector<double>& y) {
    if (t < (periods - 1) * period - 1e-12) return true;
    std::vector<double> ydot(y.size());
    rhs(system, data, t, y.data(), ydot.data());
    force.push_back(data.spring_friction[0][2]);
    displacement.push_back(system.excitation.at(t).displacement);
    return true;
  };
  if (system.state_size() == 0) {
    // Stateless (tanh): the force is a function of the prescribed motion alone.
    for (int i = 0; i <= periods * per_period; ++i) sample(i * period / per_period, start);
  } else {
    const auto outcome = solver::integrate(system, data, start, 0.0, periods * period,
                                           period / per_period, tight(), sample);
    EXPECT_TRUE(outcome.complete) << outcome.message;
  }
  double area = 0.0;
  for (size_t i = 1; i < force.size(); ++i) {
    area += 0.5 * (force[i] + force[i - 1]) * (displacement[i] - displacement[i - 1]);
  }
  return area;
}

// Dahl (exponent 1) on a symmetric cycle ±X: the branches are f = F_c − (F_c + f_s) e^{−s/w_c}
// with s the travel since the reversal and f_s = F_c tanh(X/w_c) the force at the reversal, so
// the loop encloses 4 F_c (X − w_c tanh(X/w_c)) (derived in model/system.hpp's terms).
double dahl_area(double presliding) {
  return 4.0 * kCoulomb * (kAmplitude - presliding * std::tanh(kAmplitude / presliding));
}

TEST(Friction, DahlLoopAreaIsTheClosedFormAndCoulombsWithinFivePercent) {
  // w_c = 1 % of X: the loop is 4 F_c X (1 − 0.01) — within 5 % of Coulomb's rectangle, the
  // issue's criterion, with the presliding displacement playing the part of the regularisation.
  const double coulomb_area = 4.0 * kCoulomb * kAmplitude;
  for (double presliding : {0.01 * kAmplitude, 0.2 * kAmplitude}) {
    const System system = friction_rig(1.0, FrictionLaw::dahl, presliding);
    ASSERT_EQ(system.first_order_count, 1);
    const double area = loop_area(system, 1.0, 2, 20000);
    // Trapezoid on 20 000 samples a cycle and the 1e-10 integration: 1e-5 of the loop.
    EXPECT_NEAR(area, dahl_area(presliding), 1e-5 * coulomb_area) << presliding;
    if (presliding <= 0.01 * kAmplitude) {
      EXPECT_NEAR(area, coulomb_area, 0.05 * coulomb_area);
    }
  }
}

TEST(Friction, DahlLoopDoesNotDependOnTheRate) {
  // Rate-independent hysteresis: 1 Hz and 200 Hz cycles of the same amplitude, the same loop.
  const double presliding = 0.05 * kAmplitude;
  const double slow = loop_area(friction_rig(1.0, FrictionLaw::dahl, presliding), 1.0, 2, 20000);
  const double fast =
      loop_area(friction_rig(200.0, FrictionLaw::dahl, presliding), 200.0, 2, 20000);
  EXPECT_NEAR(fast, slow, 1e-5 * slow);
}

TEST(Friction, TanhLoopAreaWithinFivePercentOfCoulombAtOnePercentVelocity) {
  // f = F_c tanh(v/v_s) with v = X ω cos φ: the loop is X F_c ∫₀^{2π} tanh(cos φ/ε) cos φ dφ,
  // ε = v_s/(X ω). At ε = 1 % (the bound) it is within 5 % of 4 F_c X; the quadrature
  // of that integral (Simpson, 2·10⁵ panels) gives the value to 1e-6.
  const double frequency = 1.0;
  const double peak_velocity = kAmplitude * kTwoPi * frequency;
  const double coulomb_area = 4.0 * kCoulomb * kAmplitude;
  for (double epsilon : {0.01, 0.1}) {
    const System system = friction_rig(frequency, FrictionLaw::tanh, epsilon * peak_velocity);
    ASSERT_EQ(system.first_order_count, 0);  // stateless
    const double area = loop_area(system, frequency, 1, 20000);
    const int panels = 200000;
    double integral = 0.0;
    for (int i = 0; i <= panels; ++i) {
      const double phi = kTwoPi * i / panels;
      const double weight = (i == 0 || i == panels) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      integral += weight * std::tanh(std::cos(phi) / epsilon) * std::cos(phi);
    }
    integral *= kTwoPi / panels / 3.0;
    EXPECT_NEAR(area, kAmplitude * kCoulomb * integral, 1e-5 * coulomb_area) << epsilon;
    EXPECT_LT(area, coulomb_area);
    if (epsilon <= 0.01) {
      EXPECT_NEAR(area, coulomb_area, 0.05 * coulomb_area);
    }
  }
}

TEST(Friction, DahlBristleIsAStateBlockRelaxedInStatics) {
  // A 1 kg slider on a spring to ground, with Dahl friction to ground: one bristle state after
  // the body's DOF, labelled "<spring>.bristle.z"; statics relaxes it (w = 0, no friction
  // force), so the equilibrium is the spring's own; the bristle stores ½ σ w².
  System system;
  system.bodies = {fixed_body("ground", BodyKind::ground)};
  Body slider;
  slider.name = "slider";
  slider.mass = 1.0;
  slider.state_index = {-1, -1, 0, -1, -1};
  system.bodies.push_back(slider);
  system.gravity = {0.0, 0.0, -9.81};
  SpringDamper sp;
  sp.name = "mount";
  sp.body_a = 1;
  sp.body_b = 0;
  sp.stiffness[2] = 1e5;
  sp.friction_law = FrictionLaw::dahl;
  sp.friction_force[2] = 5.0;
  sp.friction_stiffness = 1e6;
  system.springs = {sp};
  finalise(system);
  ASSERT_EQ(system.dof_count, 1);
  ASSERT_EQ(system.first_order_count, 1);
  ASSERT_EQ(system.blocks.size(), 2u);
  EXPECT_EQ(system.blocks[1].owner, StateOwner::spring);
  EXPECT_EQ(state_label(system, 2), "mount.bristle.z");
  SystemData data = make_data(system);
  const EquilibriumResult eq = static_equilibrium(system, data);
  ASSERT_EQ(eq.first_order.size(), 1u);
  EXPECT_EQ(eq.first_order[0], 0.0);
  EXPECT_NEAR(eq.displacement[0], -9.81 / 1e5, 1e-12);
  // At rest at equilibrium with w = 0: no friction force, no bristle rate, no acceleration.
  std::vector<double> y = {eq.displacement[0], 0.0, 0.0}, ydot(3);
  rhs(system, data, 0.0, y.data(), ydot.data());
  EXPECT_EQ(data.spring_friction[0][2], 0.0);
  EXPECT_EQ(ydot[2], 0.0);
  EXPECT_NEAR(ydot[1], 0.0, 1e-9);
  // Sliding up at 1 m/s with the bristle at half its limit: ẇ = v (1 − f/F_c) = 0.5 m/s, and the
  // friction (2.5 N) pulls the ground along +z, the slider towards −z.
  y = {eq.displacement[0], 1.0, 2.5e-6};
  rhs(system, data, 0.0, y.data(), ydot.data());
  EXPECT_DOUBLE_EQ(data.spring_friction[0][2], 2.5);
  EXPECT_DOUBLE_EQ(ydot[2], 0.5);
  EXPECT_NEAR(ydot[1], -2.5, 1e-9);
  // Energy: ½ σ w² is part of it.
  const double with = mechanical_energy(system, data, 0.0, y.data());
  y[2] = 0.0;
  const double without = mechanical_energy(system, data, 0.0, y.data());
  EXPECT_NEAR(with - without, 0.5 * 1e6 * 2.5e-6 * 2.5e-6, 1e-15);
}

// Free vibration of a mass on a spring with Coulomb friction (Den Hartog, Trans. ASME 53
// (1931) APM-53-9; Inman, Engineering Vibration §2.7): the period stays 2π√(m/k) and every
// half cycle the amplitude drops by exactly 2 F_c/k, until an extremum falls inside the
// stick band |x| ≤ F_c/k. m = 1 kg, k = 1e5 N/m, F_c = 5 N: 100 µm per half cycle from 1 mm.
// Dahl with w_c = 0.1 µm (0.1 % of the drop): each extremum within 0.5 µm of the closed form.
TEST(Friction, DahlFreeVibrationLosesTwiceTheFrictionOverStiffnessPerHalfCycle) {
  const double mass = 1.0, k = 1e5, coulomb = 5.0, x0 = 1e-3;
  System system;
  system.bodies = {fixed_body("ground", BodyKind::ground)};
  Body slider;
  slider.name = "slider";
  slider.mass = mass;
  slider.state_index = {-1, -1, 0, -1, -1};
  system.bodies.push_back(slider);
  SpringDamper sp;
  sp.name = "mount";
  sp.body_a = 1;
  sp.body_b = 0;
  sp.stiffness[2] = k;
  sp.friction_law = FrictionLaw::dahl;
  sp.friction_force[2] = coulomb;
  sp.friction_stiffness = coulomb / 1e-7;
  system.springs = {sp};
  finalise(system);
  SystemData data = make_data(system);
  const double period = kTwoPi * std::sqrt(mass / k);
  std::vector<double> x;
  solver::Options o = tight();
  const auto outcome =
      solver::integrate(system, data, {x0, 0.0, 0.0}, 0.0, 6.0 * period, period / 4000.0, o,
                        [&](double, const std::vector<double>& y) {
                          x.push_back(y[0]);
                          return true;
                        });
  ASSERT_TRUE(outcome.complete) << outcome.message;
  // The extrema (local maxima of |x|) after n half cycles: |x_n| = x0 − n · 2F_c/k; checked
  // for n = 1..7 (0.9 mm down to 0.3 mm), well before the motion sticks.
  const double drop = 2.0 * coulomb / k;
  std::vector<double> extrema;
  for (size_t i = 1; i + 1 < x.size(); ++i) {
    if (std::abs(x[i]) >= std::abs(x[i - 1]) && std::abs(x[i]) > std::abs(x[i + 1])) {
      extrema.push_back(std::abs(x[i]));
    }
  }
  ASSERT_GE(extrema.size(), 8u);
  for (size_t n = 1; n < 8; ++n) {
    EXPECT_NEAR(extrema[n - 1], x0 - static_cast<double>(n) * drop, 0.5e-6) << n;
  }
}

TEST(Friction, AFrictionLawNeedsItsRegularisation) {
  System dahl = friction_rig(1.0, FrictionLaw::dahl, 1e-6);
  dahl.springs[0].friction_stiffness = 0.0;
  EXPECT_THROW(finalise(dahl), std::invalid_argument);
  System tanh = friction_rig(1.0, FrictionLaw::tanh, 1e-6);
  tanh.springs[0].friction_velocity = 0.0;
  EXPECT_THROW(finalise(tanh), std::invalid_argument);
}

}  // namespace raceway::model::friction_test
