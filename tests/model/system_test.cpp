#include "raceway/model/system.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "model/test_systems.hpp"
#include "raceway/core/error.hpp"
#include "raceway/model/equilibrium.hpp"
#include "raceway/solver/integrator.hpp"
#include "raceway/statics/bearing_set.hpp"

namespace raceway::model {
namespace {

using test::catalogue_bearing;
using test::shaft_on_bearing;

// The generalised force is the (negative) gradient of the energy: a finite-difference check of
// the point-force/moment mapping, the bearing orientation and the spring/gap signs at once.
TEST(System, ForcesAreMinusEnergyGradient) {
  auto geometry = catalogue_bearing("Harris 218 angular contact");
  System system = shaft_on_bearing(geometry, 3.0, {0, 1, 2, 3, 4});
  system.bearings[0].inner_position = -0.04;
  // A second, mirrored bearing at +40 mm: a back-to-back pair clamped by an axial offset.
  BearingConnector second = system.bearings[0];
  second.name = "rear";
  second.orientation = -1;
  second.inner_position = 0.04;
  second.axial_offset = 5e-6;
  system.bearings[0].axial_offset = 5e-6;
  system.bearings.push_back(second);
  SpringDamper spring;
  spring.body_a = 1;
  spring.body_b = 0;
  spring.position_a = 0.1;
  spring.stiffness = {1e6, 2e6, 3e5, 0, 0};
  spring.preload_force = {0, 0, 50.0, 0, 0};
  system.springs.push_back(spring);
  Gap gap;
  gap.body_a = 1;
  gap.body_b = 0;
  gap.dof = 2;
  gap.side = 1;
  gap.gap = 1e-6;
  gap.stiffness = 1e7;
  system.gaps.push_back(gap);
  system.gravity = {9.81, 0, 0};
  Load load;
  load.body = 1;
  load.position = 0.02;
  load.value = {10, -20, 5, 0.3, -0.1};
  system.loads.push_back(load);
  finalise(system);
  SystemData data = make_data(system);
  const int n = system.dof_count;
  std::vector<double> y = {2e-6, -1e-6, 3e-6, 1e-5, -2e-5, 0, 0, 0, 0, 0};
  generalised_forces(system, data, 0.0, y.data(), y.data() + n, false);
  const std::vector<double> force = data.force;
  for (int i = 0; i < n; ++i) {
    const double h = 1e-10;
    std::vector<double> plus = y, minus = y;
    plus[i] += h;
    minus[i] -= h;
    const double gradient = (mechanical_energy(system, data, 0.0, plus.data()) -
                             mechanical_energy(system, data, 0.0, minus.data())) /
                            (2 * h);
    EXPECT_NEAR(force[i], -gradient, 1e-5 * std::abs(force[i]) + 1e-3) << "DOF " << i;
  }
}

// No damping, no speed, released from a displacement: energy constant to 1e-6 relative over
// 1000 oscillation periods (DESIGN.md §4). K held at the free contact angle so that the contact
// forces derive from the strain energy Σ Q δ / (5/2).
TEST(System, EnergyConservedOverThousandPeriods) {
  auto geometry = catalogue_bearing("Harris 209 deep groove");
  geometry.diametral_clearance = 0.0;
  System system = shaft_on_bearing(geometry, 1.0, {0, 1});
  SystemData data = make_data(system);
  std::vector<double> y0 = {5e-6, 2e-6, 0.0, 0.0};
  const double e0 = mechanical_energy(system, data, 0.0, y0.data());
  // Estimate the period from the linearised stiffness at the release point.
  bearing::Vector5 u = bearing::Vector5::Zero();
  u[0] = 5e-6;
  bearing::evaluate(system.bearings[0].model, u, {}, data.bearings[0], bearing::output_all);
  const double period = 2 * M_PI / std::sqrt(data.bearings[0].stiffness(0, 0) / 1.0);
  solver::Options options;
  options.relative_tolerance = 1e-11;
  options.absolute_tolerance = 1e-17;
  options.velocity_scale = 1e4;
  double worst = 0.0;
  const auto outcome = solver::integrate(
      system, data, y0, 0.0, 1000 * period, period / 4, options,
      [&](double t, const std::vector<double>& y) {
        worst = std::max(worst, std::abs(mechanical_energy(system, data, t, y.data()) / e0 - 1.0));
        return true;
      });
  ASSERT_TRUE(outcome.complete) << outcome.message;
  EXPECT_LT(worst, 1e-6);
}

// Small-amplitude free vibration about the loaded equilibrium: the frequency equals
// √(k/m)/2π with k = ∂F_x/∂x from the bearing's analytic stiffness, within 0.5 %.
TEST(System, SmallVibrationFrequencyMatchesLinearisedStiffness) {
  const auto geometry = catalogue_bearing("Harris 209 deep groove");  // P_d = 15 µm
  System system = shaft_on_bearing(geometry, 2.0, {0});
  Load load;
  load.body = 1;
  load.value = {2000.0, 0, 0, 0, 0};
  system.loads.push_back(load);
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  bearing::Vector5 u = bearing::Vector5::Zero();
  u[0] = eq.displacement[0];
  bearing::evaluate(system.bearings[0].model, u, {}, data.bearings[0], bearing::output_all);
  EXPECT_NEAR(data.bearings[0].force[0], 2000.0, 1e-6);
  const double k = data.bearings[0].stiffness(0, 0);
  const double expected = std::sqrt(k / 2.0) / (2 * M_PI);
  const double amplitude = 1e-3 * eq.displacement[0];
  solver::Options options;
  options.relative_tolerance = 1e-10;
  options.absolute_tolerance = 1e-16;
  std::vector<double> crossings;
  double previous = amplitude, previous_t = 0.0;
  const double period = 1.0 / expected;
  solver::integrate(
      system, data, {eq.displacement[0] + amplitude, 0.0}, 0.0, 50 * period, period / 200, options,
      [&](double t, const std::vector<double>& y) {
        const double x = y[0] - eq.displacement[0];
        if (previous > 0.0 && x <= 0.0) {
          crossings.push_back(previous_t + (t - previous_t) * previous / (previous - x));
        }
        previous = x;
        previous_t = t;
        return true;
      });
  ASSERT_GE(crossings.size(), 40u);
  const double measured = (crossings.size() - 1) / (crossings.back() - crossings.front());
  EXPECT_NEAR(measured / expected, 1.0, 0.005)
      << "measured " << measured << " Hz, linear " << expected << " Hz";
}

// A heavily damped run from rest settles where the static equilibrium solver says.
TEST(System, DampedRunSettlesAtStaticEquilibrium) {
  const auto geometry = catalogue_bearing("Harris 209 deep groove");
  System system = shaft_on_bearing(geometry, 5.0, {0, 1});
  system.gravity = {9.81, 0, 0};
  system.bodies[1].translational_damping = 2e4;
  Load side;
  side.body = 1;
  side.value = {0, 300.0, 0, 0, 0};
  system.loads.push_back(side);
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  std::vector<double> last;
  solver::Options options;
  const auto outcome = solver::integrate(system, data, {0, 0, 0, 0}, 0.0, 0.5, 0.01, options,
                                         [&](double, const std::vector<double>& y) {
                                           last = y;
                                           return true;
                                         });
  ASSERT_TRUE(outcome.complete) << outcome.message;
  EXPECT_NEAR(last[0] / eq.displacement[0], 1.0, 1e-6);
  EXPECT_NEAR(last[1] / eq.displacement[1], 1.0, 1e-6);
  // ... and where the bearing statics layer puts it (statics::solve, thesis eq. 3.26 inverse).
  statics::LoadCase load_case;
  load_case.load << 5.0 * 9.81, 300.0, 0.0, 0.0, 0.0;
  load_case.fixed = {false, false, true, true, true};
  const auto statics_solution =
      statics::solve(statics::single_bearing_set(system.bearings[0].model), load_case);
  EXPECT_NEAR(last[0] / statics_solution.displacement[0], 1.0, 1e-6);
  EXPECT_NEAR(last[1] / statics_solution.displacement[1], 1.0, 1e-6);
}

// Viscous damping per loaded contact, c δ̇_j: for small vibration in x it is a linear damper
// C = Σ_loaded c cos²ψ_j (radial bearing, α = 0), so peaks decay as exp(−C t / 2M).
TEST(System, ViscousContactDampingDecayRate) {
  const auto geometry = catalogue_bearing("Harris 209 deep groove");
  System system = shaft_on_bearing(geometry, 2.0, {0});
  system.bearings[0].damping = ContactDamping::viscous;
  system.bearings[0].damping_coefficient = 300.0;
  Load load;
  load.body = 1;
  load.value = {2000.0, 0, 0, 0, 0};
  system.loads.push_back(load);
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  bearing::Vector5 u = bearing::Vector5::Zero();
  u[0] = eq.displacement[0];
  auto& d = data.bearings[0];
  bearing::evaluate(system.bearings[0].model, u, {}, d, bearing::output_all);
  double damping = 0.0;
  for (int j = 0; j < system.bearings[0].model.element_count; ++j) {
    const double c = system.bearings[0].model.cos_azimuth[j];
    if (d.load[j] > 0.0) damping += 300.0 * c * c;
  }
  const double expected_rate = damping / (2.0 * 2.0);
  const double period = 2 * M_PI / std::sqrt(d.stiffness(0, 0) / 2.0);
  solver::Options options;
  options.relative_tolerance = 1e-10;
  options.absolute_tolerance = 1e-17;
  std::vector<double> peak_t, peak_x;
  double x2 = 0, x1 = 0, t1 = 0;
  int seen = 0;
  solver::integrate(system, data, {eq.displacement[0] + 1e-9, 0.0}, 0.0, 30 * period, period / 400,
                    options, [&](double t, const std::vector<double>& y) {
                      const double x = y[0] - eq.displacement[0];
                      if (seen >= 2 && x1 > x2 && x1 >= x && x1 > 0) {
                        peak_t.push_back(t1);
                        peak_x.push_back(x1);
                      }
                      x2 = x1;
                      x1 = x;
                      t1 = t;
                      ++seen;
                      return true;
                    });
  ASSERT_GE(peak_x.size(), 20u);
  const double rate = std::log(peak_x.front() / peak_x.back()) / (peak_t.back() - peak_t.front());
  EXPECT_NEAR(rate / expected_rate, 1.0, 0.02)
      << "decay " << rate << " 1/s, expected " << expected_rate;
}

TEST(System, UnsupportedBodyHasNoEquilibrium) {
  const auto geometry = catalogue_bearing("F-803419.ZL");
  System system = shaft_on_bearing(geometry, 5.0, {0, 2});  // a roller carries no axial load
  system.gravity = {0, 0, 9.81};
  SystemData data = make_data(system);
  try {
    static_equilibrium(system, data);
    FAIL() << "an axially unsupported body was put in equilibrium";
  } catch (const ComputeError& error) {
    EXPECT_NE(std::string(error.what()).find("net force on z of body 'shaft'"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace raceway::model
