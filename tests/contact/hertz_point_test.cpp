#include "raceway/contact/hertz_point.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "raceway/config/catalogue.hpp"
#include "support/constants.hpp"

namespace raceway::contact {
namespace {

using ::raceway::test::constants::kPi;
const double kInf = std::numeric_limits<double>::infinity();

geometry::Material steel() {
  return {2.075e11, 0.3, 7810.0};
}

// Sphere of radius R on a flat: Hertz's circular closed form (Johnson, Contact Mechanics, §4.2)
// a = (3QR/(4E*))^{1/3}, δ = a²/R, p0 = 3Q/(2πa²), with 1/E* = η.
TEST(HertzPoint, SphereOnFlatMatchesCircularClosedForm) {
  const double R = 6e-3;
  const double Q = 850.0;
  const double eta = compliance(steel(), steel());
  const Curvature curvature = curvature_from_radii(R, R, kInf, kInf);
  EXPECT_DOUBLE_EQ(curvature.sum, 2.0 / R);
  EXPECT_EQ(curvature.difference, 0.0);
  const PointContact c = make_point_contact(curvature, eta, HertzMethod::exact);
  EXPECT_NEAR(c.ellipse.ellipticity, 1.0, 1e-15);
  const PointContactState s = evaluate(c, Q);
  const double a = std::cbrt(3.0 * Q * R * eta / 4.0);
  EXPECT_NEAR(s.a / a - 1.0, 0.0, 1e-9);
  EXPECT_NEAR(s.b / a - 1.0, 0.0, 1e-9);
  EXPECT_NEAR(s.approach / (a * a / R) - 1.0, 0.0, 1e-9);
  EXPECT_NEAR(s.max_pressure / (3.0 * Q / (2.0 * kPi * a * a)) - 1.0, 0.0, 1e-9);
  // Q = K δ^{3/2} with the circular K = (4/3) E* √R.
  EXPECT_NEAR(c.stiffness_constant / (4.0 / 3.0 / eta * std::sqrt(R)) - 1.0, 0.0, 1e-9);
}

// Two spheres: the same closed form with 1/R = 1/R₁ + 1/R₂ and two different materials.
TEST(HertzPoint, SphereOnSphereMatchesCircularClosedForm) {
  const double r1 = 5e-3, r2 = 12e-3;
  const geometry::Material ceramic{3.1e11, 0.26, 3200.0};
  const double eta = compliance(steel(), ceramic);
  EXPECT_NEAR(eta, (1 - 0.09) / 2.075e11 + (1 - 0.26 * 0.26) / 3.1e11, 1e-25);
  const PointContact c =
      make_point_contact(curvature_from_radii(r1, r1, r2, r2), eta, HertzMethod::exact);
  const double R = r1 * r2 / (r1 + r2);
  const double Q = 120.0;
  const auto s = evaluate(c, Q);
  const double a = std::cbrt(3.0 * Q * R * eta / 4.0);
  EXPECT_NEAR(s.a / a - 1.0, 0.0, 1e-9);
  EXPECT_NEAR(s.approach / (a * a / R) - 1.0, 0.0, 1e-9);
}

// An independent form of the elliptical Hertz solution (Johnson, Contact Mechanics, eqs. 3.?
// in terms of the eccentricity e): with p0 = 3Q/(2πab),
//   A = (p0 η b/(e² a²)) (𝔎 − 𝔈),  B = (p0 η b/(e² a²)) ((a/b)² 𝔈 − 𝔎),  δ = p0 η b 𝔎,
// where A + B = Σρ/2 and (B − A)/(B + A) = F(ρ). Our a, b, δ come from Harris' dimensionless
// a*, b*, δ*; agreement to 1e-9 checks the whole chain for elongated contacts.
TEST(HertzPoint, EllipticalSolutionSatisfiesJohnsonRelations) {
  const double eta = compliance(steel(), steel());
  for (double F : {0.05, 0.3, 0.6, 0.9, 0.94, 0.99}) {
    const Curvature curvature{250.0, F};
    const PointContact c = make_point_contact(curvature, eta, HertzMethod::exact);
    const auto s = evaluate(c, 1500.0);
    const double e2 = 1.0 - (s.b * s.b) / (s.a * s.a);
    const double K = std::comp_ellint_1(std::sqrt(e2));
    const double E = std::comp_ellint_2(std::sqrt(e2));
    const double scale = s.max_pressure * eta * s.b / (e2 * s.a * s.a);
    const double A = scale * (K - E);
    const double B = scale * ((s.a * s.a) / (s.b * s.b) * E - K);
    EXPECT_NEAR((A + B) / (curvature.sum / 2.0) - 1.0, 0.0, 1e-9) << "F = " << F;
    EXPECT_NEAR((B - A) / (B + A) - F, 0.0, 1e-9) << "F = " << F;
    EXPECT_NEAR(s.approach / (s.max_pressure * eta * s.b * K) - 1.0, 0.0, 1e-9) << "F = " << F;
    EXPECT_NEAR(s.load / (c.stiffness_constant * std::pow(s.approach, 1.5)) - 1.0, 0.0, 1e-12);
  }
}

// Ball in the inner groove of the Harris 209 deep-groove bearing (D = 12.7 mm, d_m = 65 mm,
// f_i = 0.52, α = 0). Reference values computed independently with scipy.special.ellipk/ellipe
// and scipy.optimize.brentq: Σρ = 0.2017781679 /mm, F = 0.9399644149, κ = 9.284936837.
TEST(HertzPoint, BallInConformingInnerGroove) {
  const double D = 12.7e-3, dm = 65e-3, f = 0.52;
  const double g = D / dm;
  const Curvature ci = inner_race_curvature(D, f, g);
  EXPECT_NEAR(ci.sum * 1e-3, 0.2017781679334502, 1e-12);
  EXPECT_NEAR(ci.difference, 0.9399644148539286, 1e-12);
  // Same contact from principal radii: ball D/2 both ways; race convex (d_m − D)/2 in the
  // rolling direction and concave −f D across the groove.
  const Curvature from_radii = curvature_from_radii(D / 2, D / 2, (dm - D) / 2, -f * D);
  EXPECT_NEAR(from_radii.sum / ci.sum - 1.0, 0.0, 1e-12);
  EXPECT_NEAR(from_radii.difference - ci.difference, 0.0, 1e-12);
  const auto e = ellipse_coefficients(ci.difference, HertzMethod::exact);
  EXPECT_NEAR(e.ellipticity / 9.284936836911184 - 1.0, 0.0, 1e-9);
  // Outer groove: scipy gives Σρ = 0.1377972244 /mm, F = 0.9120891554, κ = 7.295107623.
  const Curvature co = outer_race_curvature(D, f, g);
  EXPECT_NEAR(co.sum * 1e-3, 0.13779722441139766, 1e-12);
  EXPECT_NEAR(co.difference, 0.9120891553996717, 1e-12);
  EXPECT_NEAR(
      ellipse_coefficients(co.difference, HertzMethod::exact).ellipticity / 7.295107623447545 - 1.0,
      0.0, 1e-9);
}

// A more conforming groove spreads the load: longer ellipse, lower pressure, stiffer contact.
TEST(HertzPoint, ConformityTrend) {
  const double D = 12.7e-3, g = 0.2;
  const double eta = compliance(steel(), steel());
  double last_pressure = kInf, last_kappa = 0.0;
  for (double f : {0.60, 0.56, 0.53, 0.515, 0.505, 0.5005}) {
    const auto c = make_point_contact(inner_race_curvature(D, f, g), eta, HertzMethod::exact);
    const auto s = evaluate(c, 1000.0);
    EXPECT_LT(s.max_pressure, last_pressure) << "f = " << f;
    EXPECT_GT(c.ellipse.ellipticity, last_kappa) << "f = " << f;
    last_pressure = s.max_pressure;
    last_kappa = c.ellipse.ellipticity;
  }
}

// Brewe & Hamrock (1977) curve fits against the exact solution over the range of ball–raceway
// contacts (2 ≤ R_y/R_x ≤ 40). Tolerance 3 %, the accuracy quoted for these fits; the exact
// comparison (scipy) gives at most 2.1 % (κ), 0.12 % (𝔈), 0.36 % (𝔎) on this range.
TEST(HertzPoint, HamrockBreweFitsWithinTheirAccuracy) {
  for (double ratio = 2.0; ratio <= 40.0; ratio *= 1.1) {
    const double F = (ratio - 1.0) / (ratio + 1.0);
    const auto exact = ellipse_coefficients(F, HertzMethod::exact);
    const auto fit = ellipse_coefficients(F, HertzMethod::hamrock_brewe);
    EXPECT_NEAR(fit.ellipticity / exact.ellipticity, 1.0, 0.03) << "R_y/R_x = " << ratio;
    EXPECT_NEAR(fit.second_kind / exact.second_kind, 1.0, 0.03) << "R_y/R_x = " << ratio;
    EXPECT_NEAR(fit.first_kind / exact.first_kind, 1.0, 0.03) << "R_y/R_x = " << ratio;
    // The derived contact size inherits the fits' accuracy.
    EXPECT_NEAR(fit.a_star / exact.a_star, 1.0, 0.03) << "R_y/R_x = " << ratio;
    EXPECT_NEAR(fit.delta_star / exact.delta_star, 1.0, 0.03) << "R_y/R_x = " << ratio;
  }
}

// Near-circular contacts (F → 0) are solved without cancellation: κ = 1 + 4F/3 + O(F²) from the
// series F = 3e²/8 + O(e⁴).
TEST(HertzPoint, NearCircularEllipticity) {
  for (double F : {1e-6, 1e-5, 1e-4}) {  // (κ − 1 itself is only ~1e-16/F exact in double)
    const double kappa = ellipse_coefficients(F, HertzMethod::exact).ellipticity;
    EXPECT_NEAR((kappa - 1.0) / (4.0 * F / 3.0), 1.0, 10.0 * F) << "F = " << F;
  }
  // Both sides of the series/closed-form switch (m = 0.05) give the same smooth curve.
  const double m = 0.05;
  const double kappa_switch = 1.0 / std::sqrt(1.0 - m);
  const double K = std::comp_ellint_1(std::sqrt(m)), E = std::comp_ellint_2(std::sqrt(m));
  const double k2 = kappa_switch * kappa_switch;
  const double F_switch = ((k2 + 1) * E - 2 * K) / ((k2 - 1) * E);
  EXPECT_NEAR(
      ellipse_coefficients(F_switch * (1 - 1e-9), HertzMethod::exact).ellipticity / kappa_switch,
      1.0, 1e-8);
  EXPECT_NEAR(
      ellipse_coefficients(F_switch * (1 + 1e-9), HertzMethod::exact).ellipticity / kappa_switch,
      1.0, 1e-8);
}

TEST(HertzPoint, RejectsCurvatureDifferenceOutsideRange) {
  EXPECT_THROW(ellipse_coefficients(-0.1, HertzMethod::exact), std::domain_error);
  EXPECT_THROW(ellipse_coefficients(1.0, HertzMethod::exact), std::domain_error);
}

TEST(HertzPoint, SeriesConstantOfEqualContactsAndZeroLoad) {
  // Two equal contacts in series share the approach: K_n = K / 2^{3/2}.
  EXPECT_NEAR(series_stiffness_constant(8e9, 8e9, 1.5), 8e9 / std::pow(2.0, 1.5), 1e-3);
  const auto c = make_point_contact({200.0, 0.9}, 1e-11, HertzMethod::exact);
  const auto s = evaluate(c, 0.0);
  EXPECT_EQ(s.a, 0.0);
  EXPECT_EQ(s.max_pressure, 0.0);
}

TEST(HertzPoint, BearingContactsSeriesDeflectionAddsUp) {
  const auto* bearing = config::Catalogue::builtin().find("Harris 218 angular contact");
  ASSERT_NE(bearing, nullptr);
  const auto contacts = ball_race_contacts(*bearing, bearing->contact_angle, HertzMethod::exact);
  const double Q = 4000.0;
  const double total = evaluate(contacts.inner, Q).approach + evaluate(contacts.outer, Q).approach;
  EXPECT_NEAR(Q / (contacts.stiffness_constant_series * std::pow(total, 1.5)), 1.0, 1e-12);
  // The inner contact (convex race) is smaller and more highly stressed than the outer one.
  EXPECT_GT(evaluate(contacts.inner, Q).max_pressure, evaluate(contacts.outer, Q).max_pressure);
}

}  // namespace
}  // namespace raceway::contact
