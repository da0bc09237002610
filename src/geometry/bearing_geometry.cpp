#include "raceway/geometry/bearing_geometry.hpp"

#include <fmt/core.h>

#include <cmath>

#include "raceway/core/units.hpp"

namespace raceway::geometry {
namespace {

std::string mm(double metres) {
  return fmt::format("\"{:g} mm\"", metres * 1e3);
}
std::string deg(double radians) {
  return fmt::format("\"{:g} deg\"", radians * 180.0 / units::pi);
}
std::string plain(double value) {
  return fmt::format("{:g}", value);
}

}  // namespace

const char* type_name(BearingType type) {
  switch (type) {
    case BearingType::deep_groove_ball: return "deep_groove_ball";
    case BearingType::angular_contact_ball: return "angular_contact_ball";
    case BearingType::cylindrical_roller: return "cylindrical_roller";
  }
  return "?";
}

bool is_ball_bearing(BearingType type) {
  return type != BearingType::cylindrical_roller;
}

double groove_centre_distance(const BearingGeometry& b) {
  return (b.inner_groove_curvature + b.outer_groove_curvature - 1.0) * b.element_diameter;
}

double gamma(const BearingGeometry& b, double contact_angle) {
  return b.element_diameter * std::cos(contact_angle) / b.pitch_diameter;
}

double contact_angle_from_clearance(const BearingGeometry& b) {
  // Harris eq. 2.9: cos α₀ = 1 − P_d / (2A); for rollers and zero clearance the angle is 0.
  if (!is_ball_bearing(b.type) || b.diametral_clearance <= 0.0) return 0.0;
  const double cos_alpha = 1.0 - b.diametral_clearance / (2.0 * groove_centre_distance(b));
  return std::acos(std::max(-1.0, std::min(1.0, cos_alpha)));
}

double inner_raceway_diameter(const BearingGeometry& b) {
  return b.pitch_diameter - b.element_diameter * std::cos(b.contact_angle);
}

double outer_raceway_diameter(const BearingGeometry& b) {
  return b.pitch_diameter + b.element_diameter * std::cos(b.contact_angle);
}

std::vector<Violation> check(const BearingGeometry& b) {
  std::vector<Violation> found;
  auto add = [&](std::string key, std::string value, std::string problem, std::string valid) {
    found.push_back({std::move(key), std::move(value), std::move(problem), std::move(valid)});
  };
  const bool ball = is_ball_bearing(b.type);
  const double D = b.element_diameter;
  const double dm = b.pitch_diameter;

  if (b.elements < 3) {
    add("elements", plain(b.elements), "too few rolling elements to support a shaft",
        "an integer >= 3");
  }
  if (!(D > 0.0)) add("element_diameter", mm(D), "must be positive", "a length > 0");
  if (!(dm > 0.0)) add("pitch_diameter", mm(dm), "must be positive", "a length > 0");
  if (D > 0.0 && dm > 0.0) {
    if (D >= dm) {
      add("element_diameter", mm(D), "is not smaller than the pitch diameter " + mm(dm),
          "element_diameter < pitch_diameter");
    } else if (b.elements >= 3) {
      // Neighbouring element centres are a chord d_m sin(π/Z) apart; they must not overlap.
      const double chord = dm * std::sin(units::pi / b.elements);
      if (D >= chord) {
        const int max_elements = static_cast<int>(std::floor(units::pi / std::asin(D / dm)));
        add("elements", plain(b.elements),
            fmt::format("{} elements of {} do not fit on a pitch circle of {} (they would overlap)",
                        b.elements, mm(D), mm(dm)),
            fmt::format("at most {} elements of this size", max_elements));
      }
    }
  }

  if (b.kinematics_only) {
    // Curvatures, roller length and clearance are not known; the kinematics need none of them.
  } else if (ball) {
    for (const auto& [key, value] :
         {std::pair{"inner_groove_curvature", b.inner_groove_curvature},
          std::pair{"outer_groove_curvature", b.outer_groove_curvature}}) {
      if (!(value > 0.5 && value < 1.0)) {
        add(key, plain(value),
            value <= 0.5 ? "a groove tighter than the ball (r/D <= 0.5) cannot hold it"
                         : "groove radius ratio r/D must be below 1",
            "a ratio r/D with 0.5 < r/D < 1 (typically 0.515 to 0.53)");
      }
    }
  } else {
    if (!(b.element_length > 0.0)) {
      add("element_length", mm(b.element_length), "a cylindrical roller needs a length",
          "a length > 0");
    } else if (b.width > 0.0 && b.element_length > b.width) {
      add("element_length", mm(b.element_length), "is longer than the bearing width " + mm(b.width),
          "element_length <= width");
    }
    if (b.contact_angle != 0.0) {
      add("contact_angle", deg(b.contact_angle),
          "a cylindrical roller bearing has no contact angle", "0 deg, or leave it out");
    }
  }

  if (!(b.contact_angle >= 0.0 && b.contact_angle < units::pi / 2.0)) {
    add("contact_angle", deg(b.contact_angle), "out of range", "an angle in [0 deg, 90 deg)");
  }
  // A negative P_d of a deep-groove ball bearing is a radial interference (radial preload, as
  // in thesis ch. 6): each ball is squeezed by −P_d/2 with the rings centred. An angular-contact
  // bearing is preloaded axially instead, and a roller bearing's clearance stays ≥ 0.
  const bool deep_groove = b.type == BearingType::deep_groove_ball;
  if (!std::isfinite(b.diametral_clearance)) {
    add("diametral_clearance", mm(b.diametral_clearance), "must be finite", "a length");
  } else if (b.diametral_clearance < 0.0 && !deep_groove) {
    add("diametral_clearance", mm(b.diametral_clearance),
        b.type == BearingType::angular_contact_ball
            ? "an angular-contact bearing cannot have a negative clearance (it is preloaded "
              "axially)"
            : "clearance cannot be negative",
        b.type == BearingType::angular_contact_ball
            ? "a length >= 0; preload it with the connector's preload or axial_offset"
            : "a length >= 0");
  } else if (b.diametral_clearance < 0.0 && b.contact_angle != 0.0) {
    add("diametral_clearance", mm(b.diametral_clearance),
        "a radial interference (negative clearance) gives a free contact angle of 0, but "
        "contact_angle is not 0",
        "contact_angle = 0 with a negative diametral_clearance, or a clearance >= 0");
  } else if (ball && b.diametral_clearance < 0.0 && D > 0.0 && b.inner_groove_curvature > 0.5 &&
             b.outer_groove_curvature > 0.5 &&
             -b.diametral_clearance >= 2.0 * groove_centre_distance(b)) {
    add("diametral_clearance", mm(b.diametral_clearance),
        "an interference this large would crush the balls (-P_d >= 2A)",
        "-P_d < 2(f_i + f_o - 1)D = " + mm(2.0 * groove_centre_distance(b)) +
            " (a radial preload of a few µm is usual)");
  } else if (ball && b.inner_groove_curvature > 0.5 && b.outer_groove_curvature > 0.5 && D > 0.0 &&
             b.diametral_clearance >= 2.0 * groove_centre_distance(b)) {
    add("diametral_clearance", mm(b.diametral_clearance),
        "so large that the ball cannot touch both grooves (P_d >= 2A)",
        "P_d < 2(f_i + f_o - 1)D = " + mm(2.0 * groove_centre_distance(b)));
  } else if (!ball && D > 0.0 && b.diametral_clearance >= D) {
    add("diametral_clearance", mm(b.diametral_clearance), "larger than the roller itself",
        "a clearance much smaller than the roller diameter");
  }

  // Envelope: the bore must lie inside the inner raceway and the outside diameter outside the
  // outer raceway (rings need material).
  if (D > 0.0 && dm > D) {
    if (b.bore < 0.0 || (b.bore > 0.0 && b.bore >= dm - D)) {
      add("bore", mm(b.bore), "does not leave room for the inner ring under the elements",
          "0 < bore < pitch_diameter - element_diameter = " + mm(dm - D));
    }
    if (b.outside_diameter < 0.0 || (b.outside_diameter > 0.0 && b.outside_diameter <= dm + D)) {
      add("outside_diameter", mm(b.outside_diameter),
          "does not leave room for the outer ring around the elements",
          "outside_diameter > pitch_diameter + element_diameter = " + mm(dm + D));
    }
  }
  if (b.width < 0.0) add("width", mm(b.width), "must be positive", "a length > 0");

  if (!(b.material.youngs_modulus > 0.0)) {
    add("material.youngs_modulus", plain(b.material.youngs_modulus), "must be positive",
        "a modulus > 0, e.g. \"208 GPa\"");
  }
  if (!(b.material.poissons_ratio > -1.0 && b.material.poissons_ratio < 0.5)) {
    add("material.poissons_ratio", plain(b.material.poissons_ratio),
        "outside the range of a stable isotropic solid", "a ratio in (-1, 0.5)");
  }
  if (!(b.material.density > 0.0)) {
    add("material.density", plain(b.material.density), "must be positive",
        "a density > 0 in kg/m^3");
  }
  return found;
}

}  // namespace raceway::geometry
