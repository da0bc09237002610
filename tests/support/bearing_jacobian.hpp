// Test support: the bearing Jacobian by central differences of the forces, and a scaled
// comparison of two 5×5 stiffness matrices (every entry in N/m). Used by the bearing-layer
// tests of the series model and of the high-speed model.
#pragma once

#include "raceway/bearing/bearing_model.hpp"

namespace raceway::test {

/// Central finite difference of F at u, step h per DOF (lengths) and h/L (rotations).
inline bearing::Matrix5 finite_difference_jacobian(const bearing::BearingModel& model,
                                                   const bearing::Vector5& u, double h) {
  bearing::BearingData data = bearing::make_data(model);
  bearing::Matrix5 J;
  for (int j = 0; j < 5; ++j) {
    const double step = j >= 3 ? h / model.length_scale : h;
    bearing::Vector5 plus = u, minus = u;
    plus[j] += step;
    minus[j] -= step;
    bearing::evaluate(model, plus, {}, data, bearing::output_forces);
    const bearing::Vector5 f_plus = data.force;
    bearing::evaluate(model, minus, {}, data, bearing::output_forces);
    J.col(j) = (f_plus - data.force) / (2.0 * step);
  }
  return J;
}

/// max |Ĵ_a − Ĵ_b| / max |Ĵ_a| with Ĵ = S⁻¹ J S⁻¹, S = (1, 1, 1, L, L): every entry in N/m.
inline double relative_difference(const bearing::Matrix5& a, const bearing::Matrix5& b,
                                  double length_scale) {
  bearing::Vector5 s;
  s << 1, 1, 1, length_scale, length_scale;
  const bearing::Matrix5 scale = (s * s.transpose()).cwiseInverse();
  const bearing::Matrix5 sa = a.cwiseProduct(scale);
  const bearing::Matrix5 sb = b.cwiseProduct(scale);
  return (sa - sb).cwiseAbs().maxCoeff() / sa.cwiseAbs().maxCoeff();
}

}  // namespace raceway::test
