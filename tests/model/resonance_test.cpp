// Dynamics against closed-form linear results: the ESA hard-preloaded pair's axial resonance
// from the statics stiffness, and the steady unbalance response of a spring-mass rotor.
#include <gtest/gtest.h>

#include <cmath>

#include "raceway/config/case_config.hpp"
#include "raceway/model/equilibrium.hpp"
#include "raceway/solver/integrator.hpp"
#include "raceway/statics/bearing_set.hpp"
#include "support/test_paths.hpp"

namespace raceway::model {
namespace {

// Zero-crossing frequency of x − x_ref over a run (upward crossings, linear interpolation).
struct CrossingCounter {
  double reference = 0.0;
  double previous = 0.0, previous_t = -1.0;
  std::vector<double> times;
  void add(double t, double x) {
    const double v = x - reference;
    if (previous_t >= 0.0 && previous < 0.0 && v >= 0.0) {
      times.push_back(previous_t + (t - previous_t) * (-previous) / (v - previous));
    }
    previous = v;
    previous_t = t;
  }
  double frequency() const { return (times.size() - 1) / (times.back() - times.front()); }
};

// ESA hard pair (unit #22, 160 N): small axial vibration of the 1.55 kg moving mass at
// √(K_pair/m)/2π, K_pair = 2 dF_a/dδ_a at the preload (two bearings in parallel on the shaft,
// ESA Fig. 2: "approximated by twice the stiffness of a single bearing"), within 1 %.
TEST(Resonance, EsaHardPairAxialFrequencyFromStatics) {
  config::Case c =
      config::read_case(std::string(RACEWAY_SOURCE_DIR) + "/examples/esa_hard_preload_sine.toml");
  System& system = c.system;
  system.excited = false;
  system.excitation = BaseExcitation::none();
  system.gravity = {0, 0, 0};
  system.bodies[2].translational_damping = 0.0;  // shaft
  const double k_single = statics::axial_preload(system.bearings[0].model, 160.0).axial_stiffness;
  const double expected = std::sqrt(2.0 * k_single / 1.55) / (2 * M_PI);
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  EXPECT_NEAR(eq.displacement[0], 0.0, 1e-12);  // symmetric pair, no gravity
  solver::Options options;
  options.relative_tolerance = 1e-10;
  options.absolute_tolerance = 1e-16;
  CrossingCounter counter;
  const double period = 1.0 / expected;
  const auto outcome = solver::integrate(system, data, {1e-8, 0.0}, 0.0, 40 * period, period / 100,
                                         options, [&](double t, const std::vector<double>& y) {
                                           counter.add(t, y[0]);
                                           return true;
                                         });
  ASSERT_TRUE(outcome.complete) << outcome.message;
  ASSERT_GE(counter.times.size(), 30u);
  EXPECT_NEAR(counter.frequency() / expected, 1.0, 0.01)
      << "dynamic " << counter.frequency() << " Hz, statics " << expected << " Hz";
}

// A rotor of mass M on a linear spring k (x and y) with an unbalance m e at speed Ω: the
// steady orbit radius is m e Ω² / |k − M Ω²| (undamped), reached here after the start-up
// transient has been damped out by light damping (ζ = 2 %, amplitude error < 0.1 %).
TEST(Resonance, UnbalanceSteadyOrbitRadius) {
  System system;
  Body ground;
  ground.name = "ground";
  ground.kind = BodyKind::ground;
  Body rotor;
  rotor.name = "rotor";
  rotor.mass = 2.0;
  rotor.state_index = {0, 0, -1, -1, -1};
  system.bodies = {ground, rotor};
  const double k = 2e6, omega = 0.6 * std::sqrt(k / 2.0);
  SpringDamper spring;
  spring.body_a = 1;
  spring.body_b = 0;
  spring.stiffness = {k, k, 0, 0, 0};
  const double c = 2 * 0.02 * std::sqrt(k * 2.0);
  spring.damping = {c, c, 0, 0, 0};
  system.springs.push_back(spring);
  system.speed_profiles.push_back(SpeedProfile::constant(omega));
  system.bodies[1].speed_profile = 0;
  Load unbalance;
  unbalance.kind = LoadKind::unbalance;
  unbalance.body = 1;
  unbalance.unbalance = 1e-3 * 0.01;  // 1 g at 10 mm
  system.loads.push_back(unbalance);
  finalise(system);
  SystemData data = make_data(system);
  // |H| with damping: m e Ω² / √((k − MΩ²)² + (cΩ)²).
  const double expected =
      unbalance.unbalance * omega * omega / std::hypot(k - 2.0 * omega * omega, c * omega);
  double radius_min = 1e9, radius_max = 0.0;
  const double period = 2 * M_PI / omega;
  solver::Options options;
  options.relative_tolerance = 1e-9;
  options.absolute_tolerance = 1e-15;
  solver::integrate(system, data, {0, 0, 0, 0}, 0.0, 300 * period, period / 50, options,
                    [&](double t, const std::vector<double>& y) {
                      if (t > 250 * period) {
                        const double r = std::hypot(y[0], y[1]);
                        radius_min = std::min(radius_min, r);
                        radius_max = std::max(radius_max, r);
                      }
                      return true;
                    });
  EXPECT_NEAR(radius_max / expected, 1.0, 1e-3);
  EXPECT_NEAR(radius_min / expected, 1.0, 1e-3);  // circular orbit
}

}  // namespace
}  // namespace raceway::model
