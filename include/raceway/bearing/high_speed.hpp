// High-speed quasi-statics of ball bearings (Jones–Harris): each ball's centrifugal force and
// gyroscopic moment, so that its inner and outer contacts carry different loads at different
// angles. Harris & Kotzalas, "Advanced Concepts of Bearing Technology" (Vol. 2) ch. 3 §3.2;
// A. B. Jones, ASME J. Basic Eng. 82 (1960) 309–320. Layer: bearing (DESIGN.md §1 layer 6).
//
// In the radial plane of ball j (azimuth ψ_j; r outward, z axial) the outer groove curvature
// centre is the origin; the inner one sits at P = (P_r, P_z) = (h_r + u_r − e_j, h_z + u_z), the
// (q, p) of bearing_model.hpp. The ball centre X = (X_r, X_z) is the per-ball unknown:
//   δ_o = |X| − (f_o − ½)D,        (cos α_o, sin α_o) = X / |X|
//   δ_i = |P − X| − (f_i − ½)D,    (cos α_i, sin α_i) = (P − X) / |P − X|
//   Q_o = K_o(α_o) δ_o^{3/2},      Q_i = K_i(α_i) δ_i^{3/2}   (each race its own Hertz constant)
// Ball equilibrium (Harris Vol. 2 eqs. 3.40–3.41, λ as below):
//   Q_i sin α_i − Q_o sin α_o − λ_i (M_g/D) cos α_i + λ_o (M_g/D) cos α_o = 0
//   Q_i cos α_i − Q_o cos α_o + λ_i (M_g/D) sin α_i − λ_o (M_g/D) sin α_o + F_c = 0
// with the centrifugal force F_c = ½ m d_m ω_m² and the gyroscopic moment M_g = J ω_R ω_m sin β
// (m = ρπD³/6, J = mD²/10). Raceway control (Harris Vol. 2 §3.2.2; Jones): the gyroscopic moment
// is resisted by friction at the controlling race, a tangential force 2M_g/D there:
// outer control λ_o = 2, λ_i = 0; inner control λ_i = 2, λ_o = 0; none: no gyroscopic moment.
// Kinematics with the inner ring turning at ω and the outer ring still (Harris Vol. 2 eqs.
// 3.19–3.23), γ' = D/d_m, β the angle of the ball's spin axis:
//   outer control tan β = sin α_o/(cos α_o + γ'),  inner control tan β = sin α_i/(cos α_i − γ')
//   A_o = (cos α_o + tan β sin α_o)/(1 + γ' cos α_o),  A_i = (cos α_i + tan β sin α_i)/(1 − γ' cos
//   α_i) ω_m/ω = A_o/(A_i + A_o),   |ω_R|/ω = 1/(γ' cos β (A_i + A_o)).
// (At α_i = α_o = α, β = α: ω_m = ω(1 − γ cos α)/2 and |ω_R| = ω d_m(1 − γ²)/(2D), γ = D cos α/d_m:
// the kinematic FTF and ball spin of the frequency layer.) With "none" β follows outer control
// for the kinematics.
// The inner ring carries, per ball, the force g the ball takes from it (its Q_i along the inner
// normal plus the inner friction λ_i M_g/D (sin α_i, −cos α_i)), applied at the inner groove
// centre (with the moment of the friction about it); summed as in bearing_model.hpp. Its
// Jacobian ∂F/∂u comes from the implicit function theorem on each ball's 2×2 equilibrium,
// by forward-mode automatic differentiation (Eigen's AutoDiffScalar): exact, no finite steps.
// At ω = 0 the ball centre lies on the line of centres and the loads equal the series law of
// bearing_model.hpp (tested to 1e-12).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace raceway::bearing {

/// Which race's friction resists the gyroscopic moment of the balls.
enum class RacewayControl {
  outer,  ///< the common assumption for a turning inner ring (Harris Vol. 2 §3.2.2): default
  inner,
  none,  ///< no gyroscopic moment (centrifugal force only)
};

/// Config spelling: "outer", "inner", "none".
const char* raceway_control_name(RacewayControl control);
/// The control of a config spelling; nullopt for any other text.
std::optional<RacewayControl> raceway_control_from_name(std::string_view name);

/// Per-model constants of the high-speed ball model (filled by compile() when
/// ModelOptions::speed_effects is set; at ring_speed 0 it reproduces the series law).
struct HighSpeedModel {
  bool active = false;
  double ring_speed = 0.0;  ///< ω, inner-ring speed, outer ring still [rad/s]
  RacewayControl control = RacewayControl::outer;
  double element_diameter = 0.0;     ///< D [m]
  double pitch_diameter = 0.0;       ///< d_m [m]
  double ball_mass = 0.0;            ///< m = ρπD³/6 [kg]
  double ball_polar_inertia = 0.0;   ///< J = mD²/10 [kg·m²]
  double inner_centre_offset = 0.0;  ///< (f_i − ½)D [m]
  double outer_centre_offset = 0.0;  ///< (f_o − ½)D [m]
  double diameter_ratio = 0.0;       ///< γ' = D/d_m
  /// K of one race at cos α on a uniform grid (same layout as StiffnessTable) [N/m^{3/2}]; a
  /// single value (intervals = 0) when the stiffness is held at the free angle.
  std::vector<double> inner_value, inner_slope, outer_value, outer_slope;
  int intervals = 0;
};

/// Per-ball results of the high-speed model (sized by make_data when the model is active).
struct HighSpeedData {
  /// Inner-ring speed for the next evaluate [rad/s]; < 0: the model's ring_speed. The dynamics
  /// set it from the speed profiles at every right-hand side.
  double ring_speed = -1.0;
  std::vector<double> ball_radial;          ///< X_r [m] (also the next call's starting point)
  std::vector<double> ball_axial;           ///< X_z [m]
  std::vector<double> inner_deflection;     ///< δ_i [m]
  std::vector<double> outer_deflection;     ///< δ_o [m]
  std::vector<double> inner_load;           ///< Q_i [N]
  std::vector<double> outer_load;           ///< Q_o [N]
  std::vector<double> inner_contact_angle;  ///< α_i [rad]
  std::vector<double> outer_contact_angle;  ///< α_o [rad]
  std::vector<double> centrifugal_force;    ///< F_c [N]
  std::vector<double> gyroscopic_moment;    ///< M_g [N·m]
  std::vector<double> orbital_speed;        ///< ω_m [rad/s]
  std::vector<double> spin_speed;           ///< |ω_R| [rad/s]
  std::vector<int> valid;                   ///< 1 once ball j has a converged X to start from
};

}  // namespace raceway::bearing
