#include "raceway/contact/line_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "raceway/config/catalogue.hpp"
#include "raceway/contact/hertz_point.hpp"
#include "support/constants.hpp"

namespace raceway::contact {
namespace {

using ::raceway::test::constants::kPi;

// Palmgren, in his units (Harris eq. 6.52): δ[mm] = 3.84e-5 Q[N]^0.9 / l[mm]^0.8.
TEST(LineContact, PalmgrenDeflectionInItsOwnUnits) {
  const double l_mm = 41.2;
  const auto c = make_line_contact(5e-3, l_mm * 1e-3, palmgren_reference_compliance());
  for (double Q : {100.0, 2500.0, 30000.0}) {
    const double delta_mm = 3.84e-5 * std::pow(Q, 0.9) / std::pow(l_mm, 0.8);
    EXPECT_NEAR(evaluate(c, Q).approach * 1e3 / delta_mm, 1.0, 1e-12) << "Q = " << Q;
  }
}

// Hertz line contact (Johnson §4.2): the elliptical pressure integrates to the load per unit
// length, q = π b p0 / 2, and b = √(4qR/(πE*)).
TEST(LineContact, HertzHalfWidthAndPressure) {
  const double eta = palmgren_reference_compliance();
  const double R = 7.3e-3, l = 20e-3, Q = 9000.0;
  const auto s = evaluate(make_line_contact(R, l, eta), Q);
  const double q = Q / l;
  EXPECT_NEAR(kPi * s.half_width * s.max_pressure / 2.0 / q, 1.0, 1e-12);
  EXPECT_NEAR(s.half_width / std::sqrt(4.0 * q * R * eta / kPi), 1.0, 1e-12);
}

TEST(LineContact, SofterMaterialScalesStiffness) {
  const double eta = palmgren_reference_compliance();
  const auto steel = make_line_contact(5e-3, 10e-3, eta);
  const auto soft = make_line_contact(5e-3, 10e-3, 2.0 * eta);
  EXPECT_NEAR(soft.stiffness_constant / steel.stiffness_constant, 0.5, 1e-12);
}

// Rail axle bearing F-803419.ZL: both races follow Palmgren's law (independent of the race
// radius), so the series constant is K / 2^{10/9}; the convex inner contact is narrower and
// more highly stressed.
TEST(LineContact, RollerBearingContacts) {
  const auto* bearing = config::Catalogue::builtin().find("f-803419.zl");
  ASSERT_NE(bearing, nullptr);
  const auto c = roller_race_contacts(*bearing);
  EXPECT_NEAR(
      c.stiffness_constant_series / (c.inner.stiffness_constant / std::pow(2.0, 10.0 / 9.0)), 1.0,
      1e-12);
  const double D = 17.8e-3, dm = 170e-3;
  EXPECT_NEAR(c.inner.effective_radius, 1.0 / (2.0 / D + 2.0 / (dm - D)), 1e-15);
  EXPECT_NEAR(c.outer.effective_radius, 1.0 / (2.0 / D - 2.0 / (dm + D)), 1e-15);
  EXPECT_GT(evaluate(c.inner, 10000.0).max_pressure, evaluate(c.outer, 10000.0).max_pressure);
}

}  // namespace
}  // namespace raceway::contact
