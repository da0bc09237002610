// Bearing geometry and material: what a rolling-element bearing is, in SI, and the physical
// constraints a bearing must satisfy before anything is computed with it.
//
// Relations from DESIGN.md §2 and Harris & Kotzalas, Rolling Bearing Analysis (5th ed.), ch. 2:
// groove-centre distance A = (f_i + f_o − 1) D, γ = D cos α / d_m, and for ball bearings the free
// contact angle from diametral clearance cos α₀ = 1 − P_d / (2A) (Harris eq. 2.9).
#pragma once

#include <string>
#include <vector>

namespace raceway::geometry {

enum class BearingType { deep_groove_ball, angular_contact_ball, cylindrical_roller };

/// Config spelling of a type ("deep_groove_ball", ...).
const char* type_name(BearingType type);
bool is_ball_bearing(BearingType type);

/// Linear-elastic isotropic material of rings and elements.
struct Material {
  double youngs_modulus = 2.075e11;  ///< [Pa]; bearing steel as in Harris & Kotzalas ch. 6
  double poissons_ratio = 0.3;       ///< [1]
  double density = 7810.0;           ///< [kg/m^3], AISI 52100
};

/// One bearing, all lengths in metres and angles in radians. Optional envelope dimensions are 0
/// when not given.
struct BearingGeometry {
  std::string name;    ///< catalogue name or user label
  std::string source;  ///< where the data come from (catalogue entries always say)
  BearingType type = BearingType::deep_groove_ball;
  int elements = 0;                     ///< Z, number of balls or rollers
  double element_diameter = 0.0;        ///< D [m]
  double pitch_diameter = 0.0;          ///< d_m [m]
  double contact_angle = 0.0;           ///< free (unloaded) contact angle α₀ [rad]
  double inner_groove_curvature = 0.0;  ///< f_i = r_i / D, ball bearings only
  double outer_groove_curvature = 0.0;  ///< f_o = r_o / D, ball bearings only
  double element_length = 0.0;          ///< effective roller length l [m], rollers only
  double diametral_clearance = 0.0;     ///< P_d [m]
  double bore = 0.0;                    ///< [m], 0 = not given
  double outside_diameter = 0.0;        ///< [m], 0 = not given
  double width = 0.0;                   ///< [m], 0 = not given
  /// Only the kinematic geometry is known (Z, D, d_m, α: e.g. the test bearings of public data
  /// sets): good for defect frequencies and diagnosis; curvatures / roller length are absent, so
  /// contact mechanics (`static`, `run`, `contact`) refuse it (config::require_contact_geometry).
  bool kinematics_only = false;
  Material material;
};

/// A broken physical constraint: which key, its value as text, and what would be valid.
struct Violation {
  std::string key;      ///< key relative to the bearing table, e.g. "elements"
  std::string value;    ///< offending value, formatted in the unit users typically write
  std::string problem;  ///< plain-language statement of what is wrong
  std::string valid;    ///< what would be valid
};

/// Every constraint the bearing breaks (empty = valid). Checks Z ≥ 3, elements fit on the pitch
/// circle, D < d_m, 0.5 < f < 1 for balls, α₀ in [0°, 90°), P_d ≥ 0, roller length, envelope
/// consistency, material moduli and Poisson ratio.
std::vector<Violation> check(const BearingGeometry& bearing);

/// A = (f_i + f_o − 1) D, distance between the groove curvature centres [m] (ball bearings).
double groove_centre_distance(const BearingGeometry& bearing);

/// γ = D cos α / d_m at a given contact angle [1].
double gamma(const BearingGeometry& bearing, double contact_angle);

/// Free contact angle implied by the diametral clearance, cos α₀ = 1 − P_d/(2A) [rad].
double contact_angle_from_clearance(const BearingGeometry& bearing);

/// Inner / outer raceway contact diameters at the free contact angle: d_m ∓ D cos α₀ [m].
double inner_raceway_diameter(const BearingGeometry& bearing);
double outer_raceway_diameter(const BearingGeometry& bearing);

}  // namespace raceway::geometry
