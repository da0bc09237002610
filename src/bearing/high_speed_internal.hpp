// Internal to the bearing layer: the pieces of the high-speed model that bearing_model.cpp calls
// (compile, make_data, evaluate dispatch) and the table builder they share.
#pragma once

#include <functional>

#include "raceway/bearing/bearing_model.hpp"

namespace raceway::bearing {

/// K(c) on c = cos α ∈ [0, 1] as a cubic Hermite table from a Chebyshev interpolant of k_of_c.
StiffnessTable stiffness_table_of(const std::function<double(double)>& k_of_c);

/// Fill model.high_speed (inactive unless options.speed_effects).
void compile_high_speed(const geometry::BearingGeometry& geometry, const ModelOptions& options,
                        double free_contact_angle, HighSpeedModel& hs);

/// The ball loop of evaluate() with speed effects (same arguments as the series kernels).
void evaluate_high_speed(const BearingModel& model, const Vector5& u, const double* extra,
                         int extra_stride, BearingData& data, unsigned outputs,
                         const double* cos_psi, const double* sin_psi);

}  // namespace raceway::bearing
