// Local defects (pits, spalls) as depth profiles, and how far a rolling element sinks into one
// (DESIGN.md §2 "Surface deviations"; Liu, Wang & Li §2.2, Fig. 3 for the three pit shapes).
//
// A pit is a depth profile p(s) ≥ 0 [m] along the arc length s [m] of the surface that carries
// it, measured from the pit centre, zero outside |s| < w/2. The element that rolls over it has a
// radius of curvature r in the rolling direction; with its centre above s_c it sinks by
//   h(s_c) = r − max_{|s − s_c| ≤ r} [ √(r² − (s − s_c)²) − p(s) ]
// (the circle is lowered until it first touches the profile), so 0 ≤ h ≤ max p, a narrow pit is
// bridged (the element rests on its edges), and entry and exit follow the geometry: an element
// entering a step pit sinks by ε²/2r after travelling ε past the edge.
//
// Every shape is a polyline (the arc as 256 chords, sagitta error < 2e-5 of the depth), and h is
// exact for a polyline: on each segment p is linear, the bracket is concave in s, and its maximum
// is at the stationary point s − s_c = −b r/√(1 + b²) (b the segment's slope) or at an end.
//
// Shapes (w = width at the surface, d = depth, β = wall angle):
//   step:      vertical walls, flat bottom;
//   trapezoid: walls at β to the surface (β = 90° is the step; the rail paper's pits: 50°),
//              bottom width w − 2d/tan β (must be ≥ 0);
//   circular:  a circular arc through the edges with sagitta d, radius (w²/4 + d²)/(2d)
//              (d ≤ w/2: no undercut);
//   table:     (s, depth) points from the user, linear between them, zero at both ends.
// Closed forms at the centre (s_c = 0), used by the tests:
//   step:      h = min(d, r − √(r² − w²/4));
//   circular:  h = d if r ≤ R_p (the element fits the arc), else r − √(r² − w²/4);
//   trapezoid: h = min(d, edge, wall) with edge = r − √(r² − w²/4) and, when the touching point
//              lies on the wall, wall = r − (r − (w/2) sin β)/cos β.
#pragma once

#include <cstddef>
#include <vector>

namespace raceway::surface {

enum class PitShape { step, trapezoid, circular, table };

/// Config spelling ("step", "trapezoid", "circular", "table").
const char* shape_name(PitShape shape);

/// A pit's depth profile: polyline points (s, p), s non-decreasing, p ≥ 0, p = 0 at both ends.
/// Two points with the same s make a vertical wall.
struct PitProfile {
  PitShape shape = PitShape::step;
  double width = 0.0;            ///< w, extent at the surface [m]
  double depth = 0.0;            ///< d, largest depth [m]
  double wall_angle = 0.0;       ///< β [rad], trapezoid only: as given (to write the pit back)
  std::vector<double> position;  ///< s of each vertex from the pit centre [m]
  std::vector<double> value;     ///< p at each vertex [m]
};

/// Step, trapezoid or circular profile. Throws std::invalid_argument for a width or depth ≤ 0,
/// a trapezoid whose walls meet above the bottom (2d/tan β > w) or β outside (0°, 90°], or a
/// circular pit deeper than half its width.
PitProfile make_profile(PitShape shape, double width, double depth, double wall_angle = 0.0);

/// Tabulated profile: positions strictly increasing (first < 0 < last is not required; the pit
/// is centred on s = 0 of the table), depths ≥ 0 with the end depths 0. Throws
/// std::invalid_argument otherwise.
PitProfile make_table_profile(std::vector<double> position, std::vector<double> depth);

/// h(s_c): how far an element of rolling radius r [m] with its centre above s_c [m] sinks into
/// the pit, exactly for the polyline (see the header comment). 0 outside the pit.
double element_drop(const PitProfile& profile, double radius, double centre);

/// h(s_c) tabulated on a uniform grid over the pit's extent, for the right-hand side: linear
/// interpolation, no allocation, 0 outside. With 1024 intervals the error against element_drop
/// is below 1e-4 of the depth for the shipped shapes (tested).
struct DropTable {
  double start = 0.0;        ///< s of the first node [m]
  double step = 0.0;         ///< node spacing [m]
  std::vector<double> drop;  ///< h at each node [m]; first and last are 0

  double at(double centre) const {
    const double x = (centre - start) / step;
    if (!(x > 0.0) || x >= static_cast<double>(drop.size() - 1)) return 0.0;
    const auto i = static_cast<std::size_t>(x);
    const double w = x - static_cast<double>(i);
    return drop[i] + w * (drop[i + 1] - drop[i]);
  }
  /// dh/ds_c of the interpolant [1] (0 outside).
  double slope(double centre) const {
    const double x = (centre - start) / step;
    if (!(x > 0.0) || x >= static_cast<double>(drop.size() - 1)) return 0.0;
    const auto i = static_cast<std::size_t>(x);
    return (drop[i + 1] - drop[i]) / step;
  }
};

DropTable make_drop_table(const PitProfile& profile, double radius, int intervals = 1024);

}  // namespace raceway::surface
