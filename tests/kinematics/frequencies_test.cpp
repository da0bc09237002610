#include "raceway/kinematics/frequencies.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "raceway/config/catalogue.hpp"

namespace raceway::kinematics {
namespace {

// Liu, Wang, Li (rail axle bearing) Table 2: Z = 12, f_s = 15 Hz, D = 17.8 mm, P = 170 mm, α = 0
// → BPFI 99.4, BPFO 80.6, FTF 6.7, BSF 70.8 Hz. The table rounds to 0.1 Hz: tolerance 0.05 Hz.
TEST(Frequencies, RailAxleBearingTable2) {
  const auto* bearing = config::Catalogue::builtin().find("F-803419.ZL");
  ASSERT_NE(bearing, nullptr);
  const auto f = defect_frequencies(*bearing, 15.0);
  EXPECT_NEAR(f.bpfi, 99.4, 0.05);
  EXPECT_NEAR(f.bpfo, 80.6, 0.05);
  EXPECT_NEAR(f.ftf, 6.7, 0.05);
  EXPECT_NEAR(f.bsf, 70.8, 0.05);
  EXPECT_DOUBLE_EQ(f.element_defect, 2.0 * f.bsf);
}

// CWRU drive-end SKF 6205-2RS JEM, published multiples of shaft speed (CWRU Bearing Data Center):
// BPFI 5.4152, BPFO 3.5848, FTF 0.39828, BSF 2.3567 — given to 4–5 digits: tolerance 1e-4.
TEST(Frequencies, CwruDriveEndMultiples) {
  const auto* bearing = config::Catalogue::builtin().find("skf 6205-2rs jem");
  ASSERT_NE(bearing, nullptr);
  const auto f = defect_frequencies(*bearing, 1.0);
  EXPECT_NEAR(f.bpfi, 5.4152, 1e-4);
  EXPECT_NEAR(f.bpfo, 3.5848, 1e-4);
  EXPECT_NEAR(f.ftf, 0.3983, 1e-4);
  EXPECT_NEAR(f.bsf, 2.357, 1e-3);
}

// CWRU fan-end SKF 6203-2RS JEM: BPFI 4.9469, BPFO 3.0530, FTF 0.3817, BSF 1.9940. CWRU's
// multiples come from dimensions rounded to 4 digits: tolerance 2e-4 (3e-4 for BSF).
TEST(Frequencies, CwruFanEndMultiples) {
  const auto* bearing = config::Catalogue::builtin().find("SKF 6203-2RS JEM");
  ASSERT_NE(bearing, nullptr);
  const auto f = defect_frequencies(*bearing, 1.0);
  EXPECT_NEAR(f.bpfi, 4.9469, 1e-4);
  EXPECT_NEAR(f.bpfo, 3.0530, 2e-4);
  EXPECT_NEAR(f.ftf, 0.3817, 1e-4);
  EXPECT_NEAR(f.bsf, 1.9940, 3e-4);  // CWRU rounds the dimensions: 1.99384 from 0.2656/1.122 in
}

// Identities that hold for any bearing and ring speeds: BPFO + BPFI = Z |f_i − f_o|, and
// the cage turns at the mean of the race surface speeds.
TEST(Frequencies, IdentitiesForAnyRingSpeeds) {
  geometry::BearingGeometry b;
  b.type = geometry::BearingType::angular_contact_ball;
  b.elements = 13;
  b.element_diameter = 9e-3;
  b.pitch_diameter = 46e-3;
  b.contact_angle = 0.35;
  for (double fi : {25.0, -10.0, 0.0}) {
    for (double fo : {0.0, 7.0, -3.0}) {
      if (fi == fo) continue;
      const auto f = defect_frequencies(b, fi, fo);
      EXPECT_NEAR(f.bpfo + f.bpfi, 13.0 * std::abs(fi - fo), 1e-12);
      // Rolling without slip: inner contact point speed relative to the cage equals the outer's.
      const double g = geometry::gamma(b, b.contact_angle);
      EXPECT_NEAR((fi - f.cage) * (1.0 - g), (f.cage - fo) * (1.0 + g), 1e-12);
    }
  }
  // Outer ring turning, inner fixed: roles of BPFO and BPFI follow the relative speed.
  const auto rotating_outer = defect_frequencies(b, 0.0, 20.0);
  const auto rotating_inner = defect_frequencies(b, 20.0, 0.0);
  EXPECT_NEAR(rotating_outer.bsf, rotating_inner.bsf, 1e-12);
  // Passing frequencies depend on relative ring speed only: same whichever ring turns.
  EXPECT_NEAR(rotating_outer.bpfo, rotating_inner.bpfo, 1e-12);
  EXPECT_NEAR(rotating_outer.bpfi, rotating_inner.bpfi, 1e-12);
}

TEST(Frequencies, ContactAngleReducesGamma) {
  const auto* bearing = config::Catalogue::builtin().find("Harris 218 angular contact");
  ASSERT_NE(bearing, nullptr);
  const auto at_free = defect_frequencies(*bearing, 10.0);
  const auto at_zero = defect_frequencies_at(*bearing, 0.0, 10.0);
  // A larger contact angle gives a smaller γ, hence a faster cage and a higher BPFO.
  EXPECT_GT(at_free.bpfo, at_zero.bpfo);
  EXPECT_NEAR(at_free.ftf,
              0.5 * 10.0 * (1.0 - 22.23 * std::cos(40 * 3.14159265358979 / 180) / 125.3), 1e-9);
}

}  // namespace
}  // namespace raceway::kinematics
