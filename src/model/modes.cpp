// Linearised modes at the static equilibrium; method and conventions in
// include/raceway/model/modes.hpp.
#include "raceway/model/modes.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace raceway::model {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void check_size(const System& system, std::span<const double> displacement) {
  if (static_cast<int>(displacement.size()) != system.dof_count) {
    throw std::invalid_argument("modal analysis: the displacement has " +
                                std::to_string(displacement.size()) + " values, the system " +
                                std::to_string(system.dof_count) + " DOFs");
  }
}

// Dominant DOF by the share w_i |φ_i|² / Σ w |φ|².
template <typename Vector>
void dominant(const Eigen::VectorXd& mass, const Vector& shape, int& dof, double& share) {
  double total = 0.0, best = -1.0;
  dof = -1;
  for (Eigen::Index i = 0; i < mass.size(); ++i) {
    const double e = mass[i] * std::norm(shape[i]);
    total += e;
    if (e > best) {
      best = e;
      dof = static_cast<int>(i);
    }
  }
  share = total > 0.0 ? best / total : 0.0;
}

}  // namespace

// The two halves of modal_analysis (undamped K, M modes; state-matrix modes).
static void undamped_modes(const System& system, SystemData& data,
                           std::span<const double> displacement, const ModeOptions& options,
                           ModalAnalysis& result);
static void damped_modes(const System& system, SystemData& data,
                         std::span<const double> displacement, const ModeOptions& options,
                         ModalAnalysis& result);

std::string dof_label(const System& system, int dof) {
  return system.bodies[static_cast<size_t>(system.dof_body[static_cast<size_t>(dof)])].name + "." +
         kDofNames[static_cast<size_t>(system.dof_axis[static_cast<size_t>(dof)])];
}

Eigen::MatrixXd stiffness_matrix(const System& system, SystemData& data,
                                 std::span<const double> displacement, const ModeOptions& options) {
  check_size(system, displacement);
  const int n = system.dof_count;
  Eigen::MatrixXd k(n, n);
  const std::vector<double> zero_velocity(static_cast<size_t>(n), 0.0);
  std::vector<double> q(displacement.begin(), displacement.end());
  Eigen::VectorXd plus(n);
  for (int j = 0; j < n; ++j) {
    const double h =
        system.dof_axis[static_cast<size_t>(j)] < 3 ? options.length_step : options.angle_step;
    const double q0 = q[static_cast<size_t>(j)];
    q[static_cast<size_t>(j)] = q0 + h;
    generalised_forces(system, data, 0.0, q.data(), zero_velocity.data(), false);
    plus = Eigen::Map<const Eigen::VectorXd>(data.force.data(), n);
    q[static_cast<size_t>(j)] = q0 - h;
    generalised_forces(system, data, 0.0, q.data(), zero_velocity.data(), false);
    k.col(j) = -(plus - Eigen::Map<const Eigen::VectorXd>(data.force.data(), n)) / (2.0 * h);
    q[static_cast<size_t>(j)] = q0;
  }
  return k;
}

ModalAnalysis modal_analysis(const System& system, SystemData& data,
                             std::span<const double> displacement, const ModeOptions& options) {
  check_size(system, displacement);
  const int n = system.dof_count;
  ModalAnalysis result;
  result.mass = Eigen::Map<const Eigen::VectorXd>(system.dof_inertia.data(), n);
  if (system.state_size() == 0) return result;
  if (n > 0) undamped_modes(system, data, displacement, options, result);
  if (!options.damped) return result;
  damped_modes(system, data, displacement, options, result);
  return result;
}

static void undamped_modes(const System& system, SystemData& data,
                           std::span<const double> displacement, const ModeOptions& options,
                           ModalAnalysis& result) {
  const int n = system.dof_count;
  result.stiffness = stiffness_matrix(system, data, displacement, options);
  const Eigen::MatrixXd& k = result.stiffness;
  const double k_max = k.cwiseAbs().maxCoeff();
  result.stiffness_asymmetry =
      k_max > 0.0 ? (k - k.transpose()).cwiseAbs().maxCoeff() / k_max : 0.0;

  // Undamped: K_s φ = ω² M φ.
  const Eigen::MatrixXd k_symmetric = 0.5 * (k + k.transpose());
  const Eigen::MatrixXd m = result.mass.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k_symmetric, m);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("modal analysis: the generalised eigenvalue problem did not converge");
  }
  const Eigen::VectorXd& omega2 = solver.eigenvalues();
  const double omega2_max = omega2.cwiseAbs().maxCoeff();
  for (int i = 0; i < n; ++i) {
    Mode mode;
    double w2 = omega2[i];
    if (std::abs(w2) <= options.zero_threshold * omega2_max) w2 = 0.0;
    mode.eigenvalue = w2;
    mode.frequency = std::copysign(std::sqrt(std::abs(w2)), w2) / kTwoPi;
    Eigen::VectorXd phi = solver.eigenvectors().col(i);
    const double norm = std::sqrt(phi.dot(result.mass.cwiseProduct(phi)));
    if (norm > 0.0) phi /= norm;
    Eigen::Index largest = 0;
    phi.cwiseAbs().maxCoeff(&largest);
    if (phi[largest] < 0.0) phi = -phi;
    mode.shape.assign(phi.data(), phi.data() + n);
    dominant(result.mass, phi, mode.dominant_dof, mode.dominant_share);
    result.modes.push_back(std::move(mode));
  }
}

static void damped_modes(const System& system, SystemData& data,
                         std::span<const double> displacement, const ModeOptions& options,
                         ModalAnalysis& result) {
  const int n = system.dof_count;
  // Damped: A = ∂ẏ/∂y of rhs at t = 0, y = [q₀, 0, z₀] with the connector states relaxed at q₀
  // (the augmented first-order system when connectors own states), linearised with the base
  // held at its reference position: q₀ is the equilibrium of a resting base, and the modes are
  // those of the structure on a clamped table. Evaluating the rhs with the excitation on put
  // the base at its d(0), v(0) instead — 754 µm for a 0.04 g²/Hz random input, past the ESA
  // pair's 60 µm snubber — and linearised a different, snubber-stiffened state (issue 14: damped
  // mode 2024.64 Hz under random input against 777.06 Hz under sine).
  System held = system;
  held.excitation = BaseExcitation::none();
  const int states = system.state_size();
  std::vector<double> y(static_cast<size_t>(states), 0.0);
  std::copy(displacement.begin(), displacement.end(), y.begin());
  const std::vector<double> relaxed = relaxed_first_order_states(system, y.data());
  std::copy(relaxed.begin(), relaxed.end(), y.begin() + 2 * n);
  std::vector<double> plus(static_cast<size_t>(states)), minus(static_cast<size_t>(states));
  Eigen::MatrixXd a(states, states);
  for (int j = 0; j < states; ++j) {
    // Steps by unit: displacements and connector strokes (m, rad) like q, velocities like q̇.
    const bool first_order = j >= 2 * n;
    const bool rotation = (first_order ? system.first_order_axis[static_cast<size_t>(j - 2 * n)]
                                       : system.dof_axis[static_cast<size_t>(j % n)]) >= 3;
    const bool velocity = j >= n && !first_order;
    const double h = !velocity ? (rotation ? options.angle_step : options.length_step)
                               : (rotation ? options.angular_step : options.velocity_step);
    const double y0 = y[static_cast<size_t>(j)];
    y[static_cast<size_t>(j)] = y0 + h;
    rhs(held, data, 0.0, y.data(), plus.data());
    y[static_cast<size_t>(j)] = y0 - h;
    rhs(held, data, 0.0, y.data(), minus.data());
    y[static_cast<size_t>(j)] = y0;
    for (int i = 0; i < states; ++i) {
      a(i, j) = (plus[static_cast<size_t>(i)] - minus[static_cast<size_t>(i)]) / (2.0 * h);
    }
  }
  // The rows of q̇ = v are exactly [0 I 0]: the differences are exact up to round-off.
  a.topRows(n).setZero();
  a.block(0, n, n, n).setIdentity();
  Eigen::EigenSolver<Eigen::MatrixXd> state_solver(a);
  if (state_solver.info() != Eigen::Success) {
    throw std::runtime_error(
        "modal analysis: the state-matrix eigenvalue problem did not converge");
  }
  std::vector<double> real_roots;
  double largest_root = 0.0;
  for (int i = 0; i < states; ++i)
    largest_root = std::max(largest_root, std::abs(state_solver.eigenvalues()[i]));
  for (int i = 0; i < states; ++i) {
    const std::complex<double> lambda = state_solver.eigenvalues()[i];
    if (std::abs(lambda.imag()) <= 1e-9 * std::abs(lambda)) {
      real_roots.push_back(lambda.real());
      continue;
    }
    if (!(lambda.imag() > 0.0)) continue;
    DampedMode mode;
    mode.eigenvalue = lambda;
    mode.frequency = lambda.imag() / kTwoPi;
    mode.undamped_frequency = std::abs(lambda) / kTwoPi;
    mode.damping_ratio = -lambda.real() / std::abs(lambda);
    const Eigen::VectorXcd shape = state_solver.eigenvectors().col(i).head(n);
    dominant(result.mass, shape, mode.dominant_dof, mode.dominant_share);
    result.damped.push_back(mode);
  }
  // Non-oscillatory roots: relaxation of connector states, overdamped motions, zero roots.
  for (double& r : real_roots) {
    if (std::abs(r) <= options.zero_threshold * largest_root) r = 0.0;
  }
  std::sort(real_roots.begin(), real_roots.end(),
            [](double x, double y_root) { return std::abs(x) < std::abs(y_root); });
  result.real_roots = std::move(real_roots);
  std::sort(result.damped.begin(), result.damped.end(),
            [](const DampedMode& x, const DampedMode& y_mode) {
              return std::abs(x.eigenvalue) < std::abs(y_mode.eigenvalue);
            });
}

}  // namespace raceway::model
