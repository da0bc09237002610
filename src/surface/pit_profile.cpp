#include "raceway/surface/pit_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace raceway::surface {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kArcChords = 256;

void add(PitProfile& p, double s, double depth) {
  p.position.push_back(s);
  p.value.push_back(depth);
}

// max over s in [lo, hi] ∩ [s_c − r, s_c + r] of √(r² − (s − s_c)²) − p(s) on one segment, or
// −∞ if the segment is out of reach.
double segment_max(double s1, double p1, double s2, double p2, double radius, double centre) {
  const double lo = std::max(s1, centre - radius), hi = std::min(s2, centre + radius);
  if (lo > hi) return -INFINITY;
  const double slope = s2 > s1 ? (p2 - p1) / (s2 - s1) : 0.0;
  const auto bracket = [&](double s) {
    const double x = s - centre;
    const double depth = slope == 0.0 ? p1 : p1 + slope * (s - s1);  // s1 may be −∞
    return std::sqrt(std::max(radius * radius - x * x, 0.0)) - depth;
  };
  // Concave in s: the stationary point if it lies inside, else the better end.
  const double stationary = centre - slope * radius / std::sqrt(1.0 + slope * slope);
  double best = std::max(bracket(lo), bracket(hi));
  if (stationary > lo && stationary < hi) best = std::max(best, bracket(stationary));
  return best;
}

}  // namespace

const char* shape_name(PitShape shape) {
  switch (shape) {
    case PitShape::step: return "step";
    case PitShape::trapezoid: return "trapezoid";
    case PitShape::circular: return "circular";
    case PitShape::table: return "table";
  }
  return "?";
}

PitProfile make_profile(PitShape shape, double width, double depth, double wall_angle) {
  if (!(width > 0.0) || !(depth > 0.0)) {
    throw std::invalid_argument("a pit needs a width and a depth > 0");
  }
  PitProfile p;
  p.shape = shape;
  p.width = width;
  p.depth = depth;
  const double half = 0.5 * width;
  switch (shape) {
    case PitShape::step:
      add(p, -half, 0.0);
      add(p, -half, depth);
      add(p, half, depth);
      add(p, half, 0.0);
      break;
    case PitShape::trapezoid: {
      if (!(wall_angle > 0.0) || wall_angle > 0.5 * kPi + 1e-12) {
        throw std::invalid_argument("a trapezoid pit's wall angle must be in (0°, 90°]");
      }
      p.wall_angle = wall_angle;
      const double run = wall_angle >= 0.5 * kPi ? 0.0 : depth / std::tan(wall_angle);
      if (2.0 * run > width) {
        throw std::invalid_argument(
            "the trapezoid's walls meet above its bottom (2·depth/tan(wall angle) > width)");
      }
      add(p, -half, 0.0);
      add(p, -half + run, depth);
      add(p, half - run, depth);
      add(p, half, 0.0);
      break;
    }
    case PitShape::circular: {
      if (depth > half * (1.0 + 1e-12)) {
        throw std::invalid_argument("a circular pit cannot be deeper than half its width");
      }
      const double radius = (half * half + depth * depth) / (2.0 * depth);
      for (int i = 0; i <= kArcChords; ++i) {
        const double s = -half + width * i / kArcChords;
        // Floor of the arc: centre (R − d) above the surface, so depth √(R² − s²) − (R − d).
        const double floor = std::sqrt(std::max(radius * radius - s * s, 0.0)) - (radius - depth);
        add(p, s, i == 0 || i == kArcChords ? 0.0 : std::max(floor, 0.0));
      }
      break;
    }
    case PitShape::table: throw std::invalid_argument("use make_table_profile for a table");
  }
  return p;
}

PitProfile make_table_profile(std::vector<double> position, std::vector<double> depth) {
  if (position.size() != depth.size() || position.size() < 3) {
    throw std::invalid_argument("a tabulated pit needs at least 3 (position, depth) points");
  }
  for (size_t i = 1; i < position.size(); ++i) {
    if (!(position[i] > position[i - 1])) {
      throw std::invalid_argument("a tabulated pit's positions must increase strictly");
    }
  }
  double deepest = 0.0;
  for (double d : depth) {
    if (!(d >= 0.0)) throw std::invalid_argument("a tabulated pit's depths must be >= 0");
    deepest = std::max(deepest, d);
  }
  if (depth.front() != 0.0 || depth.back() != 0.0) {
    throw std::invalid_argument("a tabulated pit's depth must be 0 at its first and last point");
  }
  if (!(deepest > 0.0)) throw std::invalid_argument("a tabulated pit needs some depth > 0");
  PitProfile p;
  p.shape = PitShape::table;
  p.width = position.back() - position.front();
  p.depth = deepest;
  p.position = std::move(position);
  p.value = std::move(depth);
  return p;
}

double element_drop(const PitProfile& profile, double radius, double centre) {
  const auto& s = profile.position;
  const auto& p = profile.value;
  // The undamaged surface on both sides (p = 0), then every segment of the pit.
  double best = std::max(segment_max(-INFINITY, 0.0, s.front(), 0.0, radius, centre),
                         segment_max(s.back(), 0.0, INFINITY, 0.0, radius, centre));
  for (size_t i = 0; i + 1 < s.size(); ++i) {
    best = std::max(best, segment_max(s[i], p[i], s[i + 1], p[i + 1], radius, centre));
  }
  return std::clamp(radius - best, 0.0, profile.depth);
}

DropTable make_drop_table(const PitProfile& profile, double radius, int intervals) {
  if (intervals < 2) throw std::invalid_argument("a drop table needs at least 2 intervals");
  DropTable t;
  t.start = profile.position.front();
  t.step = (profile.position.back() - profile.position.front()) / intervals;
  t.drop.resize(static_cast<size_t>(intervals) + 1);
  for (int i = 0; i <= intervals; ++i) {
    t.drop[i] = element_drop(profile, radius, t.start + i * t.step);
  }
  t.drop.front() = 0.0;
  t.drop.back() = 0.0;
  return t;
}

}  // namespace raceway::surface
