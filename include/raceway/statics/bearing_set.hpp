// Quasi-static equilibrium of one bearing or a bearing set on a rigid shaft (DESIGN.md §1 layer 7):
// the inverse problem (loads → displacement), axial preload of one bearing (thesis eqs. 3.16–3.19),
// hard- and soft-preloaded pairs (ESA paper 002, Figs. 1–3) with an optional snubber, and the
// pair's axial load–deflection curve with its gapping / snubber transitions.
//
// Conventions: those of bearing/bearing_model.hpp. The shaft displacement (x, y, z, θx, θy) is
// taken at the set centre (midway between the two bearing reference planes; the bearing itself
// for a single bearing), relative to the housing, and is zero at the preload state. The load
// (Fx, Fy, Fz, Mx, My) is the external load applied to the shaft at the set centre; at
// equilibrium it equals the load the set carries.
//
// A pair: the "first" bearing sits at z = −spacing/2, the "second" at +spacing/2. Orientation
// σ = +1 means the bearing carries +z thrust on the shaft (its contact angle opens towards +z),
// σ = −1 mirrored (local z → −z, θ → −θ). Back-to-back (DB, "O": pressure centres outside the
// pair): σ = (+1, −1); face-to-face (DF, "X"): (−1, +1); tandem (DT): (+1, +1).
// Bearing b sees the local inner-ring displacement
//   u_b = (x + z_b θy, y − z_b θx, σ_b (z + w_b) + o_b, σ_b θx, σ_b θy),
// where o_b is its axial displacement at the preload state and w_b the axial slide of a sliding
// inner ring relative to the shaft (0 for a ring fixed on the shaft). Its load, mapped back by
// the transpose of this map (virtual work), adds Mx −= z_b Fy and My += z_b Fx.
//
// Preload (each bearing's axial load at the preload state is F_pre):
// - hard, by force: o_b from axial_preload(model_b, F_pre) — the offsets are fixed by the rigid
//   clamping, so the pair is two bearings in parallel against the shaft (ESA Fig. 2);
// - hard, by axial offset Δ (total axial interference from the just-touching state):
//   F_pre solves Σ_b δ_a,b(F_pre) = Δ;
// - soft (DB/DF): one inner ring slides on the shaft, pushed towards loading its bearing by a
//   spring of stiffness k_s with force F_s = F_pre − k_s σ_s w at slide w (never < 0: a slack
//   spring lets the ring float). ESA Fig. 3;
// - soft (DT): both rings fixed on the shaft; a spring between shaft and housing pushes the
//   shaft towards +z with F_s = 2 F_pre − k_s z (both bearings carry F_pre at rest).
// Snubber: an axial end stop between shaft and housing: force k_sn (|z| − g) once |z| > g on
// the side(s) given.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "raceway/bearing/bearing_model.hpp"
#include "raceway/statics/newton.hpp"
#include "raceway/surface/surface_model.hpp"

namespace raceway::statics {

using bearing::Matrix5;
using bearing::Vector5;

// ---------------------------------------------------------------------------------------------
// Axial preload of one ball bearing (closed form).

/// Pure axial load F_a on one ball bearing: thesis eq. 3.18 / DESIGN.md §2 "Preload",
///   F_a = Z K(α) A^{3/2} sin α (cos α₀ / cos α − 1)^{3/2},
/// solved for α (K at the free angle or at α, as the model says), then
///   δ = A (cos α₀/cos α − 1) (thesis eq. 3.17),  δ_a = A sin(α − α₀)/cos α (thesis eq. 3.19).
struct AxialPreload {
  double contact_angle = 0.0;       ///< loaded contact angle α [rad]
  double element_deflection = 0.0;  ///< δ of every ball [m]
  double element_load = 0.0;        ///< Q = K(α) δ^{3/2} [N]
  double axial_shift = 0.0;         ///< δ_a, inner-ring axial shift from just touching [m]
  double axial_displacement = 0.0;  ///< u_z in the model frame = contact onset + δ_a [m]
  double axial_stiffness = 0.0;     ///< dF_a/dδ_a [N/m]
};
/// Throws ComputeError for a roller bearing (no axial capacity) or F_a < 0.
AxialPreload axial_preload(const bearing::BearingModel& model, double axial_load);

// ---------------------------------------------------------------------------------------------
// Sets.

enum class Arrangement { single, back_to_back, face_to_face, tandem };
enum class PreloadMethod { none, hard_force, hard_offset, soft };

/// Config spelling: "single", "DB", "DF", "DT".
const char* arrangement_name(Arrangement arrangement);

struct SnubberSpec {
  double gap = 0.0;        ///< axial travel of the shaft before contact [m], ≥ 0
  double stiffness = 0.0;  ///< [N/m], > 0
  int direction = 0;       ///< +1: stops +z travel, −1: stops −z travel, 0: both
};

struct BearingSetSpec {
  std::vector<geometry::BearingGeometry> bearings;  ///< 1 (single) or 2 (first, second)
  std::vector<std::string> names;                   ///< display names (default "first"/"second")
  Arrangement arrangement = Arrangement::single;
  double spacing = 0.0;  ///< axial distance between the two reference planes [m]
  PreloadMethod preload = PreloadMethod::none;
  double preload_force = 0.0;     ///< F_pre [N] (hard_force, soft)
  double preload_offset = 0.0;    ///< Δ [m] (hard_offset)
  double spring_stiffness = 0.0;  ///< k_s [N/m] (soft)
  int sliding_bearing = 0;        ///< soft DB/DF: index of the sliding inner ring (0 or 1)
  std::optional<SnubberSpec> snubber;
  bearing::ModelOptions model_options;
  /// Defects per bearing (surface layer), empty or one per bearing; statics sees them at zero
  /// ring and cage angles (element j at ψ₀ + 2πj/Z).
  std::vector<surface::DefectSet> defects;
};

struct SetBearing {
  bearing::BearingModel model;
  std::string name;
  int orientation = 1;                  ///< σ_b
  double position = 0.0;                ///< z_b [m]
  double axial_offset = 0.0;            ///< o_b [m]
  bool sliding = false;                 ///< its inner ring slides (unknown w, index 5)
  std::vector<double> extra_clearance;  ///< e per contact from its defects (empty = none) [m]
  std::array<double, 2> tilt{};         ///< misalignment added to the local (θx, θy) [rad]
  /// Local map u_b = T u_shaft (+ o_b on z), columns (x, y, z, θx, θy, w).
  Eigen::Matrix<double, 5, 6> map = Eigen::Matrix<double, 5, 6>::Zero();
};

enum class SpringMount { none, sliding_ring, shaft_to_housing };

/// A compiled set: constant during a run.
struct BearingSetModel {
  std::vector<SetBearing> bearings;
  Arrangement arrangement = Arrangement::single;
  PreloadMethod preload = PreloadMethod::none;
  double preload_force = 0.0;   ///< each bearing's axial load at the preload state [N]
  double preload_offset = 0.0;  ///< total axial interference from just touching [m]
  SpringMount spring = SpringMount::none;
  double spring_stiffness = 0.0;  ///< k_s [N/m]
  double spring_force = 0.0;      ///< spring force at the preload state [N]
  std::optional<SnubberSpec> snubber;
  int unknowns = 5;              ///< 5, or 6 with a sliding ring
  double length_scale = 0.0;     ///< turns rotations into lengths [m]
  double max_step = 0.0;         ///< Newton step cap [m]
  double stiffness_scale = 0.0;  ///< typical stiffness [N/m]
};

/// Compile a set (solves the preload offsets). Throws ComputeError for a set that cannot be
/// built (e.g. a roller bearing in a preloaded pair) and std::invalid_argument for bad specs.
BearingSetModel compile_set(const BearingSetSpec& spec);
/// A single bearing as a set (no preload, the bearing at the origin).
BearingSetModel single_bearing_set(const bearing::BearingModel& model);

/// Give a compiled set bearing its defects (extra clearance and tilt at zero angles).
void apply_defects(SetBearing& bearing, const surface::DefectSet& defects);

/// Conditions on the shaft DOFs: a DOF is either free with an applied load, or held.
struct LoadCase {
  Vector5 load = Vector5::Zero();          ///< applied on the free DOFs [N, N·m]
  std::array<bool, 5> fixed{};             ///< true: DOF held at displacement[i]
  Vector5 displacement = Vector5::Zero();  ///< held values; start for the free DOFs
};

/// A preload whose axial interference exceeds the element diameter (issue 17 item 3: a
/// preload_force of 1e12 N gave 11 m in a 24.5 mm bearing) as a sentence; "" otherwise.
std::string implausible_preload(const BearingSetModel& m);

struct SolveSettings {
  int max_iterations = 200;
  double tolerance = 1e-12;  ///< on the residual, relative to the load / internal force scale
};

/// Equilibrium of a set (or one bearing).
struct SetEquilibrium {
  Vector5 displacement = Vector5::Zero();     ///< shaft at the set centre (x, y, z, θx, θy)
  double ring_slide = 0.0;                    ///< w of the sliding ring [m]
  Vector5 forces = Vector5::Zero();           ///< load carried = applied (reactions on held DOFs)
  Matrix5 stiffness = Matrix5::Zero();        ///< ∂F/∂u at the set centre, ring condensed out
  std::vector<Vector5> bearing_displacement;  ///< u_b, local (per bearing)
  std::vector<bearing::BearingData> bearing_data;  ///< evaluated at u_b (per bearing)
  double spring_force = 0.0;                       ///< [N]
  double snubber_force = 0.0;  ///< axial force the snubber carries (signed like Fz) [N]
  int iterations = 0;
  double residual = 0.0;  ///< scaled residual norm at the end [N]
  std::vector<std::string> warnings;
};

/// Solve for the displacement under a load case. `start` (optional) is an initial guess of the
/// full unknown vector (shaft + ring), e.g. the previous point of a curve. Throws ComputeError
/// with a plain-language message when no equilibrium is found.
SetEquilibrium solve(const BearingSetModel& model, const LoadCase& load_case,
                     const SolveSettings& settings = {}, const VectorN* start = nullptr,
                     VectorN* solution = nullptr);

/// Forces, stiffness and element data at a given shaft displacement (and ring slide).
SetEquilibrium evaluate_at(const BearingSetModel& model, const Vector5& displacement,
                           double ring_slide = 0.0);

// ---------------------------------------------------------------------------------------------
// Axial load–deflection curve.

struct CurvePoint {
  double load = 0.0;        ///< applied axial load Fz [N]
  double deflection = 0.0;  ///< shaft axial displacement from the preload state [m]
  double stiffness = 0.0;   ///< tangent stiffness dFz/dz [N/m]
};

struct Transition {
  std::string kind;  ///< "gapping", "opposite_contact", "snubber_contact", "spring_slack"
  int bearing = -1;  ///< index of the bearing concerned, -1 for the snubber / a shaft spring
  std::string bearing_name;
  double load = 0.0;        ///< [N]
  double deflection = 0.0;  ///< [m]
};

struct AxialCurve {
  std::vector<CurvePoint> points;
  std::vector<Transition> transitions;  ///< inside [from, to], sorted by load
  double linearised_stiffness = 0.0;    ///< dFz/dz at the preload point [N/m]
  double radial_stiffness = 0.0;        ///< ∂Fx/∂x at the preload point [N/m]
  double moment_stiffness = 0.0;        ///< ∂Mx/∂θx at the preload point [N·m/rad]
  Matrix5 preload_stiffness = Matrix5::Zero();
  /// Load on the shaft at the preload point [N, N·m]: zero for a pair (its preload is internal);
  /// for one bearing, the operating load it is preloaded with (axial_curve's `preload_point`).
  Vector5 preload_point_load = Vector5::Zero();
  int total_iterations = 0;
  double max_residual = 0.0;  ///< largest final residual over the points [N]
};

/// Curve over `points` loads evenly spaced from `from` to `to` (x, y, θ held at 0). Points are
/// solved outwards from the preload state (continuation). Transitions are located exactly, by
/// displacement: the shaft position where a bearing's contacts close/open, the snubber gap, or
/// the spring's free length, and the load there.
/// `preload_point`: where the stiffness at the preload point is taken. A pair is preloaded by
/// its own fit or spring, so nullptr (no external load) is its preload point. A single bearing
/// is preloaded by an external load (an axial preload, a radial load): pass it here — at zero
/// load a Hertz contact has no stiffness (Q = K δ^{3/2}: dQ/dδ = 1.5 K^{2/3} Q^{1/3} → 0).
AxialCurve axial_curve(const BearingSetModel& model, double from, double to, int points,
                       const SolveSettings& settings = {}, const LoadCase* preload_point = nullptr);

}  // namespace raceway::statics
