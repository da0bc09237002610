// Thesis set-ups of issue 15 item 5 at the bearing layer: a radial (deep-groove) ball bearing
// preloaded by interference (negative diametral clearance) and the linear contact law (thesis
// Fig. 6.32), against their closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "raceway/bearing/bearing_model.hpp"
#include "raceway/bearing/reference_bearings.hpp"
#include "raceway/geometry/bearing_geometry.hpp"

namespace raceway::bearing {
namespace {

using reference::cylindrical_roller_rail;
using reference::deep_groove_209;

// Interference P_d < 0: at u = 0 every ball is squeezed by δ₀ = −P_d/2 along its radius, the
// net force is zero, and the radial stiffness is Σ_j k_n cos²ψ_j = (Z/2)·(3/2) K δ₀^{1/2}
// (evenly spaced balls, Z ≥ 3), the same in x and y.
TEST(ThesisSetup, NegativeClearanceOfADeepGrooveBearingIsARadialPreload) {
  const double interference = 4e-6;  // P_d = −4 µm, δ₀ = 2 µm
  const geometry::BearingGeometry g = deep_groove_209(-interference);
  EXPECT_TRUE(geometry::check(g).empty());
  const BearingModel m = compile(g, {.stiffness_angle = StiffnessAngle::free});
  EXPECT_EQ(m.free_contact_angle, 0.0);
  BearingData d = make_data(m);
  evaluate(m, Vector5::Zero(), {}, d, output_jacobian);
  const double delta0 = 0.5 * interference;
  const double q0 = m.stiffness_constant * delta0 * std::sqrt(delta0);
  for (int j = 0; j < m.element_count; ++j) {
    EXPECT_NEAR(d.deflection[static_cast<std::size_t>(j)], delta0, 1e-15) << j;
    EXPECT_NEAR(d.load[static_cast<std::size_t>(j)], q0, 1e-9 * q0) << j;
  }
  EXPECT_EQ(d.loaded_elements, m.element_count);
  EXPECT_LT(d.force.head<2>().norm(), 1e-9 * q0);
  const double radial = 0.5 * m.element_count * 1.5 * m.stiffness_constant * std::sqrt(delta0);
  EXPECT_NEAR(d.stiffness(0, 0), radial, 1e-9 * radial);
  EXPECT_NEAR(d.stiffness(1, 1), radial, 1e-9 * radial);
}

TEST(ThesisSetup, NegativeClearanceIsRefusedForAngularContactAndRollers) {
  geometry::BearingGeometry ac = deep_groove_209(-4e-6);
  ac.type = geometry::BearingType::angular_contact_ball;
  ac.contact_angle = 0.4;
  const auto found = geometry::check(ac);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found[0].key, "diametral_clearance");
  EXPECT_NE(found[0].problem.find("angular-contact"), std::string::npos) << found[0].problem;
  const auto rollers = geometry::check(cylindrical_roller_rail(-4e-6));
  ASSERT_FALSE(rollers.empty());
  EXPECT_EQ(rollers[0].key, "diametral_clearance");
  // An interference beyond the groove geometry is refused too.
  const geometry::BearingGeometry crushed =
      deep_groove_209(-2.1 * geometry::groove_centre_distance(deep_groove_209()));
  EXPECT_FALSE(geometry::check(crushed).empty());
}

// Linear law: Q = k δ with k = dQ/dδ of Hertz at Q_ref = 3/2 K^{2/3} Q_ref^{1/3}. A radial shift
// x of a zero-clearance bearing loads the balls with cos ψ_j > 0 by k x cos ψ_j, so
// F_x = k x Σ_{cos ψ_j > 0} cos² ψ_j exactly (no power law), and the Jacobian is that slope.
TEST(ThesisSetup, LinearContactLawUsesTheHertzTangentAtTheReferenceLoad) {
  const geometry::BearingGeometry g = deep_groove_209(0.0);
  const BearingModel hertz = compile(g, {.stiffness_angle = StiffnessAngle::free});
  const double q_ref = 50.0;
  const BearingModel linear = compile(g, {.stiffness_angle = StiffnessAngle::free,
                                          .contact_law = ContactLaw::linear,
                                          .reference_load = q_ref});
  const double K = hertz.stiffness_constant;
  const double k = 1.5 * std::cbrt(K * K * q_ref);
  EXPECT_NEAR(linear.stiffness_constant, k, 1e-12 * k);
  // The Hertz tangent at the deflection that carries Q_ref is the same k.
  const double delta_ref = std::cbrt(std::pow(q_ref / K, 2.0));
  EXPECT_NEAR(1.5 * K * std::sqrt(delta_ref), k, 1e-9 * k);

  const double x = 3e-6;
  Vector5 u = Vector5::Zero();
  u[0] = x;
  BearingData d = make_data(linear);
  evaluate(linear, u, {}, d, output_jacobian);
  double sum = 0.0;
  for (int j = 0; j < linear.element_count; ++j) {
    const double c = linear.cos_azimuth[static_cast<std::size_t>(j)];
    if (c > 0.0) sum += c * c;
  }
  const double fx = k * x * sum;
  // The sign: the bearing's force is the load it carries (reaction on the outer ring +F).
  EXPECT_NEAR(std::abs(d.force[0]), fx, 1e-6 * fx);
  EXPECT_NEAR(std::abs(d.stiffness(0, 0)), k * sum, 1e-6 * k * sum);
  EXPECT_NEAR(d.energy, 0.5 * fx * x, 1e-6 * fx * x);
  // Rollers have no linear law here.
  EXPECT_THROW(compile(cylindrical_roller_rail(),
                       {.contact_law = ContactLaw::linear, .reference_load = q_ref}),
               std::invalid_argument);
}

}  // namespace
}  // namespace raceway::bearing
