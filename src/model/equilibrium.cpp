#include "raceway/model/equilibrium.hpp"

#include <fmt/core.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "raceway/core/error.hpp"

namespace raceway::model {
namespace {

Eigen::VectorXd forces_at(const System& system, SystemData& data, const Eigen::VectorXd& q,
                          const std::vector<double>& zero_velocity) {
  generalised_forces(system, data, 0.0, q.data(), zero_velocity.data(), false);
  return Eigen::Map<const Eigen::VectorXd>(data.force.data(), system.dof_count);
}

}  // namespace

EquilibriumResult static_equilibrium(const System& system, SystemData& data,
                                     std::vector<double> start) {
  const int n = system.dof_count;
  EquilibriumResult result;
  if (n == 0) {
    result.first_order = relaxed_first_order_states(system, nullptr);
    return result;
  }
  const std::vector<double> zero_velocity(static_cast<size_t>(n), 0.0);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  if (static_cast<int>(start.size()) == n) q = Eigen::Map<Eigen::VectorXd>(start.data(), n);

  // Force scale: gravity and preload-like loads, so that the tolerance is relative.
  double scale = 1.0;
  for (const Body& b : system.bodies) {
    scale = std::max(scale, b.mass * std::sqrt(system.gravity[0] * system.gravity[0] +
                                               system.gravity[1] * system.gravity[1] +
                                               system.gravity[2] * system.gravity[2]));
  }
  for (const Load& l : system.loads) {
    for (double v : l.value) scale = std::max(scale, std::abs(v));
  }
  for (const SpringDamper& s : system.springs) {
    for (double v : s.preload_force) scale = std::max(scale, std::abs(v));
  }
  const double tolerance = 1e-10 * scale;

  Eigen::VectorXd f = forces_at(system, data, q, zero_velocity);
  // Regularised Newton on the tangent stiffness K = −∂F/∂q (positive semi-definite for a stable
  // structure): (K + μ D) Δ = F, D = diag(K) floored by a reference stiffness. With μ large the
  // step follows the force (a gradient step, which crosses clearances where K = 0); with μ → 0 it
  // is Newton's step. A step is kept when |F| does not grow: in a clearance F is constant, and
  // the body must be allowed to travel to contact.
  Eigen::MatrixXd stiffness(n, n);
  double mu = 1.0;
  for (int iteration = 1; iteration <= 300; ++iteration) {
    result.iterations = iteration;
    if (f.lpNorm<Eigen::Infinity>() <= tolerance) break;
    // Central differences with a step relative to the DOF's scale (nm for lengths, nrad).
    for (int j = 0; j < n; ++j) {
      const double h = 1e-9 + 1e-6 * std::abs(q[j]);
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      stiffness.col(j) = -(forces_at(system, data, qp, zero_velocity) -
                           forces_at(system, data, qm, zero_velocity)) /
                         (2.0 * h);
    }
    // Reference stiffness: the largest diagonal term, or (no contact yet) a step of 1 µm under F.
    const double k_max = stiffness.diagonal().cwiseAbs().maxCoeff();
    const double k_ref = k_max > 0.0 ? k_max : f.lpNorm<Eigen::Infinity>() / 1e-6;
    Eigen::VectorXd scale(n);
    for (int i = 0; i < n; ++i) scale[i] = std::max(std::abs(stiffness(i, i)), 1e-6 * k_ref);
    bool accepted = false;
    for (int attempt = 0; attempt < 40 && !accepted; ++attempt) {
      Eigen::MatrixXd system_matrix = stiffness;
      for (int i = 0; i < n; ++i) system_matrix(i, i) += mu * scale[i];
      const Eigen::VectorXd step = system_matrix.partialPivLu().solve(f);
      const Eigen::VectorXd trial = q + step;
      const Eigen::VectorXd f_trial = forces_at(system, data, trial, zero_velocity);
      if (step.allFinite() && f_trial.allFinite() && f_trial.squaredNorm() <= f.squaredNorm() &&
          step.squaredNorm() > 0.0) {
        q = trial;
        f = f_trial;
        mu = std::max(mu / 4.0, 1e-12);
        accepted = true;
      } else {
        mu = std::max(mu * 4.0, 1e-6);
      }
    }
    if (!accepted) break;
  }
  result.residual = f.lpNorm<Eigen::Infinity>();
  if (!(result.residual <= tolerance)) {
    int worst = 0;
    f.cwiseAbs().maxCoeff(&worst);
    throw ComputeError(fmt::format(
        "no static equilibrium found after {} iterations: the net force on {} of body '{}' "
        "stays {:.3g} (tolerance {:.3g}); is every body supported in every free direction "
        "(gravity, preload) by a bearing, spring or gap?",
        result.iterations, kDofNames[system.dof_axis[worst]],
        system.bodies[system.dof_body[worst]].name, result.residual, tolerance));
  }
  result.displacement.assign(q.data(), q.data() + n);
  result.first_order = relaxed_first_order_states(system, result.displacement.data());
  return result;
}

}  // namespace raceway::model
