// Piecewise-linear speed profiles with the exact (piecewise quadratic) angle; see the header.
#include "raceway/model/speed_profile.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace raceway::model {

SpeedProfile::SpeedProfile(std::vector<double> time, std::vector<double> speed, std::string kind)
    : time_(std::move(time)), speed_(std::move(speed)), kind_(std::move(kind)) {
  if (time_.empty() || time_.size() != speed_.size()) {
    throw std::invalid_argument("SpeedProfile: time and speed need the same length >= 1");
  }
  for (size_t k = 0; k < time_.size(); ++k) {
    if (!std::isfinite(time_[k]) || !std::isfinite(speed_[k])) {
      throw std::invalid_argument("SpeedProfile: time and speed must be finite");
    }
    if (time_[k] < 0.0) throw std::invalid_argument("SpeedProfile: times must be >= 0");
    if (k > 0 && !(time_[k] > time_[k - 1])) {
      throw std::invalid_argument("SpeedProfile: times must be strictly increasing");
    }
  }
  const size_t n = time_.size();
  angle_.resize(n);
  slope_.resize(n - 1);
  // θ(t_0) = ω_0 t_0 (constant speed from t = 0 to the first knot), then the trapezoid rule per
  // segment, which is exact for a linear speed: θ_{k+1} = θ_k + ½(ω_k + ω_{k+1})(t_{k+1} − t_k).
  angle_[0] = speed_[0] * time_[0];
  for (size_t k = 0; k + 1 < n; ++k) {
    const double dt = time_[k + 1] - time_[k];
    slope_[k] = (speed_[k + 1] - speed_[k]) / dt;
    angle_[k + 1] = angle_[k] + 0.5 * (speed_[k] + speed_[k + 1]) * dt;
  }
}

SpeedProfile SpeedProfile::constant(double speed) {
  return SpeedProfile({0.0}, {speed}, "constant");
}

SpeedProfile SpeedProfile::ramp(double start_speed, double end_speed, double ramp_time,
                                double start_time) {
  if (!(ramp_time > 0.0)) throw std::invalid_argument("SpeedProfile::ramp: ramp_time must be > 0");
  if (!(start_time >= 0.0)) {
    throw std::invalid_argument("SpeedProfile::ramp: start_time must be >= 0");
  }
  return SpeedProfile({start_time, start_time + ramp_time}, {start_speed, end_speed}, "ramp");
}

SpeedProfile SpeedProfile::table(std::vector<double> time, std::vector<double> speed) {
  return SpeedProfile(std::move(time), std::move(speed), "table");
}

void SpeedProfile::shift_angle(double angle) {
  for (double& a : angle_) a += angle;
  angle_offset_ += angle;
}

SpeedState SpeedProfile::at(double t) const {
  // Before the first knot: constant ω_0, θ = ω_0 t.
  if (t < time_.front()) return {angle_offset_ + speed_.front() * t, speed_.front(), 0.0};
  // Last knot with t_k <= t (k >= 0 because t >= t_0).
  const size_t k =
      static_cast<size_t>(std::upper_bound(time_.begin(), time_.end(), t) - time_.begin()) - 1;
  const double dt = t - time_[k];
  if (k + 1 == time_.size()) return {angle_[k] + speed_[k] * dt, speed_[k], 0.0};
  // θ = θ_k + ω_k τ + ½ α_k τ², ω = ω_k + α_k τ (τ = t − t_k).
  const double alpha = slope_[k];
  return {angle_[k] + dt * (speed_[k] + 0.5 * alpha * dt), speed_[k] + alpha * dt, alpha};
}

double SpeedProfile::max_speed() const {
  double largest = 0.0;
  for (double w : speed_) largest = std::max(largest, std::abs(w));
  return largest;
}

std::string SpeedProfile::description() const {
  if (kind_ == "constant") {
    return fmt::format("constant {:.6g} rad/s ({:.6g} rpm)", speed_[0],
                       speed_[0] * 30.0 / std::numbers::pi);
  }
  if (kind_ == "ramp") {
    return fmt::format("ramp {:.6g}–{:.6g} rad/s in {:.6g} s from {:.6g} s", speed_[0], speed_[1],
                       time_[1] - time_[0], time_[0]);
  }
  return fmt::format("table of {} points, {:.6g}–{:.6g} s, max {:.6g} rad/s", time_.size(),
                     time_.front(), time_.back(), max_speed());
}

}  // namespace raceway::model
