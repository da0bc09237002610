// Pit geometry: the element's drop h(s_c) against closed forms at the pit centre, continuity
// and the slope bound across the edges, and the right-hand-side table against the exact drop.
#include "raceway/surface/pit_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace raceway::surface {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Drop at which the circle first touches the two surface edges (∞ when it fits between them).
double edge_drop(double r, double w) {
  return 0.25 * w * w >= r * r ? INFINITY : r - std::sqrt(r * r - 0.25 * w * w);
}

// Step: h(0) = min(d, r − √(r² − w²/4)), both for a bridged narrow pit and a wide one whose
// bottom the element reaches (DESIGN.md §2).
TEST(PitProfile, StepCentreDropIsClosedForm) {
  for (const auto& [r, w, d] :
       {std::tuple{4.77e-3, 1e-3, 0.3e-3}, std::tuple{4.77e-3, 3e-3, 0.1e-3},
        std::tuple{9.83e-3, 2e-3, 0.3e-3}, std::tuple{9.83e-3, 10e-3, 0.3e-3}}) {
    const PitProfile p = make_profile(PitShape::step, w, d);
    EXPECT_NEAR(element_drop(p, r, 0.0), std::min(d, edge_drop(r, w)), 1e-15)
        << "r " << r << " w " << w << " d " << d;
  }
}

// Circular arc of radius R_p = (w²/4 + d²)/2d: an element with r ≤ R_p reaches the bottom,
// a more gently curved one rests on the edges. The arc is 256 chords: chords lie above the arc
// by at most (w/256)²/(8 R_p), the tolerance.
TEST(PitProfile, CircularCentreDropIsClosedForm) {
  for (const auto& [r, w, d] : {std::tuple{4e-3, 10e-3, 0.3e-3}, std::tuple{50e-3, 10e-3, 0.3e-3},
                                std::tuple{9.83e-3, 2e-3, 0.5e-3}}) {
    const double arc_radius = (0.25 * w * w + d * d) / (2 * d);
    const double expected = r <= arc_radius ? d : edge_drop(r, w);
    const double sagitta = std::pow(w / 256, 2) / (8 * arc_radius);
    const PitProfile p = make_profile(PitShape::circular, w, d);
    EXPECT_NEAR(element_drop(p, r, 0.0), expected, sagitta + 1e-15)
        << "r " << r << " w " << w << " d " << d << " R_p " << arc_radius;
  }
}

// Trapezoid, walls at β to the surface: h(0) = min(d, edge, wall), the wall term counting only
// when the circle's touching point lies on the wall segment (see pit_profile.hpp).
TEST(PitProfile, TrapezoidCentreDropIsClosedForm) {
  for (const auto& [r, w, d, beta] :
       {std::tuple{9.83e-3, 10e-3, 0.3e-3, 50 * kDeg}, std::tuple{9.83e-3, 2e-3, 0.3e-3, 50 * kDeg},
        std::tuple{2e-3, 3e-3, 1.2e-3, 60 * kDeg}, std::tuple{1e-3, 3e-3, 2e-3, 60 * kDeg}}) {
    const double centre_height = (r - 0.5 * w * std::sin(beta)) / std::cos(beta);
    const double foot = 0.5 * w * std::cos(beta) - centre_height * std::sin(beta);
    double expected = std::min(d, edge_drop(r, w));
    if (foot >= 0.0 && foot <= d / std::sin(beta)) expected = std::min(expected, r - centre_height);
    const PitProfile p = make_profile(PitShape::trapezoid, w, d, beta);
    EXPECT_NEAR(element_drop(p, r, 0.0), expected, 1e-15)
        << "r " << r << " w " << w << " d " << d << " beta " << beta / kDeg;
  }
  // In the last case a small ball sits on the walls of a deep pit: (r − (w/2) sin β)/cos β
  // is the centre height, h = r − that = 1.598 mm, neither the bottom (2 mm) nor the edges (out of
  // reach).
  const PitProfile deep = make_profile(PitShape::trapezoid, 3e-3, 2e-3, 60 * kDeg);
  EXPECT_NEAR(element_drop(deep, 1e-3, 0.0),
              1e-3 - (1e-3 - 1.5e-3 * std::sin(60 * kDeg)) / std::cos(60 * kDeg), 1e-15);
  EXPECT_LT(element_drop(deep, 1e-3, 0.0), 2e-3 - 1e-4);
}

// Entry and exit are continuous and no steeper than the geometry allows: the circle touching
// an edge at horizontal offset ε has dh/ds = ε/√(r² − ε²), and ε ≤ min(w/2, √(2rd − d²)).
TEST(PitProfile, DropIsContinuousSymmetricAndBounded) {
  const double r = 9.83e-3, w = 10e-3, d = 0.3e-3;
  for (PitShape shape : {PitShape::step, PitShape::trapezoid, PitShape::circular}) {
    const PitProfile p = make_profile(shape, w, d, 50 * kDeg);
    const double eps = std::min(0.5 * w, std::sqrt(2 * r * d - d * d));
    const double slope_bound = eps / std::sqrt(r * r - eps * eps);
    const int n = 20000;
    const double ds = (w + 2e-3) / n;
    double previous = element_drop(p, r, -0.5 * w - 1e-3), steepest = 0.0;
    EXPECT_EQ(previous, 0.0);
    for (int i = 1; i <= n; ++i) {
      const double s = -0.5 * w - 1e-3 + i * ds;
      const double h = element_drop(p, r, s);
      ASSERT_GE(h, 0.0);
      ASSERT_LE(h, d);
      EXPECT_NEAR(h, element_drop(p, r, -s), 1e-15);
      steepest = std::max(steepest, std::abs(h - previous) / ds);
      previous = h;
    }
    EXPECT_LE(steepest, slope_bound * 1.001) << shape_name(shape);
    EXPECT_EQ(element_drop(p, r, 0.5 * w + 1e-9), 0.0);
  }
}

// The table the right-hand side uses against the exact drop, and a tabulated profile with the
// trapezoid's vertices gives the trapezoid's drop.
TEST(PitProfile, TableMatchesExactDrop) {
  const double r = 9.83e-3, w = 10e-3, d = 0.3e-3;
  for (PitShape shape : {PitShape::step, PitShape::trapezoid, PitShape::circular}) {
    const PitProfile p = make_profile(shape, w, d, 50 * kDeg);
    const DropTable table = make_drop_table(p, r);
    double worst = 0.0;
    for (int i = 0; i <= 10007; ++i) {
      const double s = -0.6 * w + 1.2 * w * i / 10007;
      worst = std::max(worst, std::abs(table.at(s) - element_drop(p, r, s)));
    }
    EXPECT_LT(worst, 2e-3 * d) << shape_name(shape);
  }
  const PitProfile trapezoid = make_profile(PitShape::trapezoid, w, d, 50 * kDeg);
  const PitProfile table = make_table_profile(trapezoid.position, trapezoid.value);
  for (double s : {-4.9e-3, -4.0e-3, -1e-3, 0.0, 3e-3, 4.8e-3}) {
    EXPECT_NEAR(element_drop(table, r, s), element_drop(trapezoid, r, s), 1e-15);
  }
}

TEST(PitProfile, RejectsImpossibleShapes) {
  EXPECT_THROW(make_profile(PitShape::step, 0.0, 1e-4), std::invalid_argument);
  EXPECT_THROW(make_profile(PitShape::step, 1e-3, -1e-4), std::invalid_argument);
  EXPECT_THROW(make_profile(PitShape::circular, 1e-3, 0.6e-3), std::invalid_argument);
  EXPECT_THROW(make_profile(PitShape::trapezoid, 1e-3, 1e-3, 45 * kDeg), std::invalid_argument);
  EXPECT_THROW(make_profile(PitShape::trapezoid, 1e-3, 1e-4, 0.0), std::invalid_argument);
  EXPECT_THROW(make_table_profile({0.0, 1e-3, 1e-3}, {0.0, 1e-4, 0.0}), std::invalid_argument);
  EXPECT_THROW(make_table_profile({0.0, 1e-3, 2e-3}, {0.0, 1e-4, 1e-4}), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::surface
