// Linearised vibration modes of a model::System at its static equilibrium (DESIGN.md §1 layer 8:
// "quasi-static solve → stiffness"). Used by `raceway modes` and stored by `raceway run` so that
// `raceway analyze` can label the resonances it finds (docs/analysis.md).
//
// Undamped modes. With q the state DOFs and F(q) the generalised forces of
// model::generalised_forces (statics: velocities zero, no time loads, shafts at their start
// angle), the tangent stiffness at the equilibrium q₀ is
//   K = −∂F/∂q |q₀,
// by central differences, column j: K_:j = −[F(q₀ + h_j e_j) − F(q₀ − h_j e_j)] / (2 h_j), with
// h_j = 1 nm for a translation and 10 nrad for a rotation (10 nrad at a 0.1 m lever is 1 nm).
// Why these steps: a Hertz contact of deflection δ has a relative truncation error ~(h/δ)² (1e-6
// at δ = 1 µm), and round-off of ~1e-16·|F|/h (1e-4 N/m for 1 kN of contact force, against
// contact stiffnesses of 1e7–1e9 N/m). M = diag(System::dof_inertia) (mass or I_d). The modes
// solve K φ = ω² M φ (Eigen::GeneralizedSelfAdjointEigenSolver on the symmetric part ½(K + Kᵀ)).
// K is exactly symmetric when the forces derive from a potential (springs, gaps, bearings with
// StiffnessAngle::free); with K following the contact angle (StiffnessAngle::actual) it is not
// quite, and the asymmetry max|K − Kᵀ| / max|K| is reported. Gyroscopic coupling and damping do
// not enter the undamped modes.
//
// Damped modes (optional). The first-order state matrix A = ∂ẏ/∂y of model::rhs at t = 0 with
// the base held at rest (any excitation off: the modes of the structure on a clamped table, the
// same for every input), y = [q₀, 0, z₀] (central differences; velocity steps 1 µm/s and 10 µrad/s;
// z₀ the relaxed connector states, stepped like displacements), includes external and contact
// damping, spring–damper damping, gyroscopic coupling and connector states (Maxwell elements: the
// augmented first-order eigenproblem of DESIGN.md §6); its eigenvalues λ with Im λ > 0 are the
// oscillatory modes: damped frequency f_d = Im λ / 2π, ζ = −Re λ / |λ|. Real eigenvalues
// (relaxation, overdamped motions, zero roots of unsupported DOFs) are listed apart.
//
// Mode shapes: φᵀ M φ = 1, sign such that the largest |φ_i| is positive. The dominant DOF of a
// mode is the one with the largest share m_i φ_i² of its modal kinetic energy (unit-consistent
// for translations and rotations; the shares sum to 1).
#pragma once

#include <complex>
#include <span>
#include <string>
#include <vector>

#include "raceway/model/system.hpp"

namespace raceway::model {

struct ModeOptions {
  double length_step = 1e-9;     ///< difference step of a translation DOF [m]
  double angle_step = 1e-8;      ///< difference step of a rotation DOF [rad]
  double velocity_step = 1e-6;   ///< damped modes: step of a translation velocity [m/s]
  double angular_step = 1e-5;    ///< damped modes: step of a rotation velocity [rad/s]
  bool damped = true;            ///< also compute the damped (state-space) modes
  double zero_threshold = 1e-9;  ///< |ω²| below this × max|ω²| is a zero (rigid-body) root
};

/// One undamped mode.
struct Mode {
  double eigenvalue = 0.0;  ///< ω² [1/s²] (0 for a rigid-body mode; < 0: K not positive definite)
  /// Natural frequency √(ω²)/2π [Hz]; an unstable mode (ω² < 0) is given as −√(−ω²)/2π.
  double frequency = 0.0;
  std::vector<double> shape;    ///< φ (n), φᵀ M φ = 1, largest |φ_i| positive
  int dominant_dof = -1;        ///< state DOF with the largest share m_i φ_i²
  double dominant_share = 0.0;  ///< that share, in (0, 1]
};

/// One oscillatory mode of the damped (first-order) system.
struct DampedMode {
  std::complex<double> eigenvalue;  ///< λ [1/s], Im λ > 0
  double frequency = 0.0;           ///< damped natural frequency Im λ / 2π [Hz]
  double undamped_frequency = 0.0;  ///< |λ| / 2π [Hz]
  double damping_ratio = 0.0;       ///< ζ = −Re λ / |λ|
  int dominant_dof = -1;            ///< largest share m_i |φ_i|² of the displacement part
  double dominant_share = 0.0;
};

struct ModalAnalysis {
  Eigen::MatrixXd stiffness;         ///< K = −∂F/∂q (n × n) as differenced, not symmetrised
  Eigen::VectorXd mass;              ///< diagonal of M (n)
  double stiffness_asymmetry = 0.0;  ///< max|K − Kᵀ| / max|K| (0 for an empty K)
  std::vector<Mode> modes;           ///< ascending ω²
  std::vector<DampedMode> damped;    ///< ascending |λ|; empty unless ModeOptions::damped
  /// Real roots λ [1/s] of the damped system, ascending |λ| (|λ| below zero_threshold × the
  /// largest root set to 0): relaxation of connector states (a Maxwell element's −k/c in the
  /// stiff-support limit), overdamped motions, rigid-body zeros.
  std::vector<double> real_roots;
};

/// Tangent stiffness K = −∂F/∂q at displacement q (n) by central differences (statics forces).
Eigen::MatrixXd stiffness_matrix(const System& system, SystemData& data,
                                 std::span<const double> displacement,
                                 const ModeOptions& options = {});

/// Undamped (and damped) modes at the displacement q (n), normally the static equilibrium
/// (model::static_equilibrium). Throws std::invalid_argument when q has the wrong size.
ModalAnalysis modal_analysis(const System& system, SystemData& data,
                             std::span<const double> displacement, const ModeOptions& options = {});

/// "body.dof" of a state DOF, e.g. "shaft.x", "shaft.theta_y".
std::string dof_label(const System& system, int dof);

}  // namespace raceway::model
