// Prescribed shaft (ring) speed versus time: constant, linear ramp, piecewise-linear table.
//
// A profile is a piecewise-linear speed ω(t) through knots (t_k, ω_k), held constant before the
// first knot and after the last. The angle is the exact integral from t = 0,
//   θ(t) = θ_k + ω_k (t − t_k) + ½ α_k (t − t_k)²,  α_k = (ω_{k+1} − ω_k)/(t_{k+1} − t_k),
// with θ_k accumulated over the knots (piecewise quadratic), so the unbalance force
// m e (ω² cos θ + α sin θ) and the cage/defect angles stay exact during a run-up (DESIGN.md §2;
// the rail axle case ramps 0 → 94.2 rad/s in 0.02 s).
//
// at() is const, allocation-free and thread-safe: it is called in every right-hand side.
#pragma once

#include <string>
#include <vector>

namespace raceway::model {

/// Rotation state of a prescribed-speed body at one instant.
struct SpeedState {
  double angle;         ///< rotation angle since t = 0 [rad]
  double speed;         ///< angular speed [rad/s]
  double acceleration;  ///< angular acceleration [rad/s^2] (right-continuous at knots)
};

class SpeedProfile {
 public:
  /// Constant speed `speed` [rad/s] for all t; θ = ω t.
  static SpeedProfile constant(double speed);

  /// Linear ramp from `start_speed` to `end_speed` [rad/s] over `ramp_time` [s] (> 0) starting at
  /// `start_time` [s] (≥ 0); `start_speed` before, `end_speed` after.
  static SpeedProfile ramp(double start_speed, double end_speed, double ramp_time,
                           double start_time = 0.0);

  /// Piecewise-linear speed [rad/s] through (time[k], speed[k]); time [s] ≥ 0 and strictly
  /// increasing, at least one point. Constant speed[0] before time[0], speed.back() after the last.
  static SpeedProfile table(std::vector<double> time, std::vector<double> speed);

  /// Angle (exact integral of the speed from t = 0), speed and acceleration at time t [s].
  /// Negative t follows the constant speed before the first knot.
  SpeedState at(double t) const;
  /// Add `angle` [rad] to the angle at every time (a run that continues another's rotation:
  /// continuation sweeps).
  void shift_angle(double angle);

  /// Largest |speed| [rad/s] reached (for step-size and output-rate checks).
  double max_speed() const;

  /// One line for logs and result files, e.g. "ramp 0–94.2 rad/s in 0.02 s from 0 s".
  std::string description() const;

  /// Knot times [s] and speeds [rad/s] (size n ≥ 1).
  const std::vector<double>& knot_time() const { return time_; }
  const std::vector<double>& knot_speed() const { return speed_; }

 private:
  SpeedProfile(std::vector<double> time, std::vector<double> speed, std::string kind);

  std::vector<double> time_;   ///< knot times [s] (n)
  std::vector<double> speed_;  ///< knot speeds [rad/s] (n)
  std::vector<double> angle_;  ///< θ(t_k) [rad] (n)
  double angle_offset_ = 0.0;  ///< added by shift_angle (also before the first knot)
  std::vector<double> slope_;  ///< α_k on [t_k, t_{k+1}) [rad/s^2] (n − 1)
  std::string kind_;           ///< "constant", "ramp" or "table" (for description())
};

}  // namespace raceway::model
