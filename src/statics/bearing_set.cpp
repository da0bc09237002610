// Bearing and bearing-set statics: closed-form axial preload (thesis eqs. 3.16–3.19), set
// compilation with hard/soft preload, the equilibrium solve and the axial load–deflection curve.
// Conventions and formulas: include/raceway/statics/bearing_set.hpp.
#include "raceway/statics/bearing_set.hpp"

#include <fmt/core.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "raceway/bearing/element_results.hpp"
#include "raceway/core/error.hpp"

namespace raceway::statics {
namespace {

using bearing::BearingData;
using bearing::BearingModel;
using bearing::ElementLaw;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kDofNames[6] = {"x", "y", "z", "theta_x", "theta_y", "ring slide"};

// Axial load of one ball bearing at contact angle α (thesis eq. 3.18), and dF/dα.
double preload_force_at(const BearingModel& m, double alpha, double* derivative) {
  const double A = m.groove_centre_distance;
  const double cos_free = std::cos(m.free_contact_angle);
  const double ca = std::cos(alpha);
  const double sa = std::sin(alpha);
  double k_slope = 0.0;
  const double K = bearing::ball_stiffness_constant(m, ca, &k_slope);
  const double w = std::max(cos_free / ca - 1.0, 0.0);
  // Q = K (A w)ⁿ with n = 3/2 (Hertz) or 1 (the linear contact law).
  // (The Hertz case keeps its sqrt form: the same bits as before the linear law existed.)
  const double n = m.load_exponent;
  const bool hertz = n == 1.5;
  const double wn = hertz ? w * std::sqrt(w) : std::pow(w, n);
  const double scale = m.element_count * (hertz ? A * std::sqrt(A) : std::pow(A, n));
  if (derivative != nullptr) {
    const double dK = -sa * k_slope;  // dK/dα
    const double dw = cos_free * sa / (ca * ca);
    const double dwn = hertz ? 1.5 * std::sqrt(w) : n * std::pow(w, n - 1.0);  // d(wⁿ)/dw
    *derivative = scale * (dK * sa * wn + K * ca * wn + K * sa * dwn * dw);
  }
  return scale * K * sa * wn;
}

double step_cap(const BearingModel& m) {
  if (m.law == ElementLaw::ball) return 0.05 * m.groove_centre_distance;
  return std::max(m.radial_clearance, 1e-3 * m.geometry.element_diameter);
}

// Element stiffness at a deflection of 10 µm times Z: a typical bearing stiffness [N/m].
double typical_stiffness(const BearingModel& m) {
  const double delta = 1e-5;
  const double n = m.load_exponent;
  return m.element_count * n * m.stiffness_constant * std::pow(delta, n - 1.0);
}

Eigen::Matrix<double, 5, 6> local_map(int orientation, double position, bool sliding) {
  Eigen::Matrix<double, 5, 6> T = Eigen::Matrix<double, 5, 6>::Zero();
  const double s = orientation;
  T(0, 0) = 1.0;
  T(0, 4) = position;  // x_b = x + z_b θy
  T(1, 1) = 1.0;
  T(1, 3) = -position;  // y_b = y − z_b θx
  T(2, 2) = s;
  if (sliding) T(2, 5) = s;
  T(3, 3) = s;
  T(4, 4) = s;
  return T;
}

struct Assembly {
  Vector6 residual = Vector6::Zero();  // F_internal − F_ext, full (6)
  Matrix6 jacobian = Matrix6::Zero();
  double potential = 0.0;
  double magnitude = 0.0;
  double spring_force = 0.0;
  double snubber_force = 0.0;
};

// Internal forces of the whole set at the full unknown vector y (shaft + ring slide).
void assemble(const BearingSetModel& m, const Vector6& y, const Vector5& load,
              std::vector<BearingData>& data, std::vector<Vector5>* local, unsigned outputs,
              Assembly& out) {
  out = Assembly{};
  for (size_t b = 0; b < m.bearings.size(); ++b) {
    const SetBearing& sb = m.bearings[b];
    Vector5 u = sb.map * y;
    u[2] += sb.axial_offset;
    u[3] += sb.tilt[0];
    u[4] += sb.tilt[1];
    if (local != nullptr) (*local)[b] = u;
    bearing::evaluate(sb.model, u, sb.extra_clearance, data[b], outputs | bearing::output_jacobian);
    out.residual += sb.map.transpose() * data[b].force;
    out.jacobian += sb.map.transpose() * data[b].stiffness * sb.map;
    out.potential += data[b].energy;
    double total = 0.0;
    for (double q : data[b].load) total += q;
    out.magnitude += total;
  }
  // Preload spring: energy F_s²/(2 k_s) while F_s > 0 (it cannot pull).
  if (m.spring != SpringMount::none) {
    const double k = m.spring_stiffness;
    if (m.spring == SpringMount::sliding_ring) {
      int sigma = 1;
      for (const auto& sb : m.bearings) {
        if (sb.sliding) sigma = sb.orientation;
      }
      const double force = m.spring_force - k * sigma * y[5];
      if (force > 0.0) {
        out.residual[5] -= sigma * force;
        out.jacobian(5, 5) += k;
        out.potential += force * force / (2.0 * k);
        out.spring_force = force;
      }
    } else {
      const double force = m.spring_force - k * y[2];
      if (force > 0.0) {
        out.residual[2] -= force;
        out.jacobian(2, 2) += k;
        out.potential += force * force / (2.0 * k);
        out.spring_force = force;
      }
    }
    out.magnitude += out.spring_force;
  }
  // Snubber: linear end stop beyond the gap.
  if (m.snubber) {
    const SnubberSpec& s = *m.snubber;
    const double z = y[2];
    if (s.direction >= 0 && z > s.gap) {
      const double pen = z - s.gap;
      out.residual[2] += s.stiffness * pen;
      out.jacobian(2, 2) += s.stiffness;
      out.potential += 0.5 * s.stiffness * pen * pen;
      out.snubber_force = s.stiffness * pen;
    }
    if (s.direction <= 0 && z < -s.gap) {
      const double pen = -z - s.gap;
      out.residual[2] -= s.stiffness * pen;
      out.jacobian(2, 2) += s.stiffness;
      out.potential += 0.5 * s.stiffness * pen * pen;
      out.snubber_force = -s.stiffness * pen;
    }
    out.magnitude += std::abs(out.snubber_force);
  }
  for (int i = 0; i < 5; ++i) {
    out.residual[i] -= load[i];
    out.potential -= load[i] * y[i];
  }
}

// Stiffness of the shaft DOFs with the ring slide condensed out (static condensation).
Matrix5 condensed_stiffness(const BearingSetModel& m, const Matrix6& J) {
  Matrix5 K = J.topLeftCorner<5, 5>();
  if (m.unknowns == 6) {
    const double k_ring = J(5, 5);
    const bool coupled = J.col(5).head<5>().norm() > 0.0 || J.row(5).head<5>().norm() > 0.0;
    if (k_ring > 0.0 && coupled) {
      K -= J.col(5).head<5>() * J.row(5).head<5>() / k_ring;
    }
  }
  return K;
}

bool all_rollers(const BearingSetModel& m) {
  for (const auto& b : m.bearings) {
    if (b.model.law != ElementLaw::roller) return false;
  }
  return true;
}

std::string newton_failure_message(const BearingSetModel& m, const LoadCase& load_case,
                                   const NewtonReport& report) {
  std::string text = "no equilibrium found: " + report.failure + ".";
  // A moment load is named as such (finding 20: 1e9 N*m was explained as a radial/axial one).
  const double moment = std::hypot(load_case.fixed[3] ? 0.0 : load_case.load[3],
                                   load_case.fixed[4] ? 0.0 : load_case.load[4]);
  if (moment > 0.0) {
    const double radius = 0.5 * m.bearings[0].model.geometry.pitch_diameter;
    text += fmt::format(
        " The applied moment of {:.4g} N*m needs contact forces of order M/(d_m/2) = {:.4g} N "
        "on this bearing set: check moment_x, moment_y (and their unit).",
        moment, moment / radius);
    return text;
  }
  if (m.arrangement == Arrangement::single &&
      m.bearings[0].model.geometry.type == geometry::BearingType::angular_contact_ball &&
      !load_case.fixed[2]) {
    const double radial = std::hypot(load_case.load[0], load_case.load[1]);
    text += fmt::format(
        " A single angular-contact bearing carries load only through contacts on its thrust "
        "side: with a radial load of {:.4g} N it needs an axial load above roughly "
        "F_r·tan(α₀) = {:.4g} N towards +z (or a held axial displacement, or a second bearing).",
        radial, radial * std::tan(m.bearings[0].model.free_contact_angle));
  }
  return text;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::string implausible_preload(const BearingSetModel& m) {
  const double diameter = m.bearings[0].model.geometry.element_diameter;
  if (std::abs(m.preload_offset) <= diameter) return {};
  return fmt::format(
      "no valid preload state: the preload of {:.4g} N needs an axial interference of {:.4g} mm, "
      "larger than the element diameter ({:.4g} mm), the limit of what the bearing can take; "
      "check preload_force (and its unit)",
      m.preload_force, m.preload_offset * 1e3, diameter * 1e3);
}

AxialPreload axial_preload(const BearingModel& m, double axial_load) {
  if (m.law != ElementLaw::ball) {
    throw ComputeError(
        "a cylindrical roller bearing carries no axial load (no flange contact is modelled), so "
        "it cannot be axially preloaded");
  }
  if (!(axial_load >= 0.0) || !std::isfinite(axial_load)) {
    throw ComputeError(fmt::format(
        "axial preload {} N: a ball bearing is preloaded by a positive axial load", axial_load));
  }
  AxialPreload result;
  const double A = m.groove_centre_distance;
  const double alpha0 = m.free_contact_angle;
  const double Z = m.element_count;
  const double onset = bearing::axial_contact_onset(m, +1);

  if (alpha0 >= kPi / 2.0 - 1e-12) {
    // Thrust ball bearing: δ = δ_a, α = 90° for any load: F = Z K δ^{3/2}.
    const double K = bearing::ball_stiffness_constant(m, 0.0);
    const double n = m.load_exponent;
    const double delta = n == 1.5 ? std::cbrt(std::pow(axial_load / (Z * K), 2.0))
                                  : std::pow(axial_load / (Z * K), 1.0 / n);
    result.contact_angle = kPi / 2.0;
    result.element_deflection = delta;
    result.element_load = axial_load / Z;
    result.axial_shift = delta;
    result.axial_displacement = onset + delta;
    result.axial_stiffness =
        n == 1.5 ? 1.5 * Z * K * std::sqrt(delta) : n * Z * K * std::pow(delta, n - 1.0);
    return result;
  }
  double alpha = alpha0;
  if (axial_load > 0.0) {
    // Newton on g(t) = ln F(α₀ + eᵗ) − ln F_a, nearly linear in t for a power law; bracketed.
    const double span = kPi / 2.0 - alpha0;
    double lo = std::log(1e-15 * std::max(span, 1e-3));
    double hi = std::log(span * (1.0 - 1e-12));
    double t = std::log(0.25 * span);
    const double log_target = std::log(axial_load);
    for (int iteration = 0; iteration < 300; ++iteration) {
      double dF = 0.0;
      const double a = alpha0 + std::exp(t);
      const double F = preload_force_at(m, a, &dF);
      const double g = std::log(F) - log_target;
      if (g > 0.0)
        hi = t;
      else
        lo = t;
      const double dg = dF / F * std::exp(t);
      double next = t - g / dg;
      if (!(next > lo && next < hi) || !std::isfinite(next)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - t) < 1e-15 * std::max(1.0, std::abs(t)) || hi - lo < 1e-15;
      t = next;
      if (done || g == 0.0) break;
    }
    alpha = alpha0 + std::exp(t);
  }
  const double ca = std::cos(alpha);
  double dF = 0.0;
  preload_force_at(m, alpha, &dF);
  result.contact_angle = alpha;
  result.element_deflection = A * (std::cos(alpha0) / ca - 1.0);
  const double d = result.element_deflection;
  result.element_load = bearing::ball_stiffness_constant(m, ca) *
                        (m.load_exponent == 1.5 ? d * std::sqrt(d) : std::pow(d, m.load_exponent));
  result.axial_shift = A * std::sin(alpha - alpha0) / ca;
  result.axial_displacement = onset + result.axial_shift;
  result.axial_stiffness = dF / (A * std::cos(alpha0) / (ca * ca));
  return result;
}

const char* arrangement_name(Arrangement arrangement) {
  switch (arrangement) {
    case Arrangement::single: return "single";
    case Arrangement::back_to_back: return "DB";
    case Arrangement::face_to_face: return "DF";
    case Arrangement::tandem: return "DT";
  }
  return "?";
}

BearingSetModel single_bearing_set(const BearingModel& model) {
  BearingSetModel set;
  SetBearing sb;
  sb.model = model;
  sb.name = model.geometry.name.empty() ? "bearing" : model.geometry.name;
  sb.map = local_map(1, 0.0, false);
  set.bearings.push_back(std::move(sb));
  set.arrangement = Arrangement::single;
  set.unknowns = 5;
  set.length_scale = model.length_scale;
  set.max_step = step_cap(model);
  set.stiffness_scale = typical_stiffness(model);
  return set;
}

void apply_defects(SetBearing& sb, const surface::DefectSet& defects) {
  const surface::SurfaceModel surface =
      surface::compile(defects, sb.model.geometry, sb.model.azimuth, sb.model.slice_position);
  const surface::RingAngles at_rest;
  sb.extra_clearance.clear();
  if (surface.active) {
    sb.extra_clearance.assign(
        static_cast<size_t>(sb.model.element_count) * static_cast<size_t>(sb.model.slice_count),
        0.0);
    surface::extra_clearance(surface, at_rest, sb.extra_clearance);
  }
  // The tilt is given in the system frame; the local frame mirrors θ with the orientation.
  const auto tilt = surface::ring_tilt(surface, at_rest);
  sb.tilt = {sb.orientation * tilt[0], sb.orientation * tilt[1]};
}

BearingSetModel compile_set(const BearingSetSpec& spec) {
  if (!spec.defects.empty() && spec.defects.size() != spec.bearings.size()) {
    throw std::invalid_argument("defects: one DefectSet per bearing expected");
  }
  if (spec.arrangement == Arrangement::single) {
    if (spec.bearings.size() != 1)
      throw std::invalid_argument("a single bearing set needs one bearing");
    BearingSetModel set =
        single_bearing_set(bearing::compile(spec.bearings[0], spec.model_options));
    if (!spec.names.empty()) set.bearings[0].name = spec.names[0];
    if (!spec.defects.empty()) apply_defects(set.bearings[0], spec.defects[0]);
    if (spec.snubber) set.snubber = spec.snubber;
    if (spec.preload != PreloadMethod::none) {
      throw std::invalid_argument(
          "a single bearing is preloaded with an axial load, not a set preload");
    }
    return set;
  }
  if (spec.bearings.size() != 2) throw std::invalid_argument("a bearing pair needs two bearings");
  BearingSetModel set;
  set.arrangement = spec.arrangement;
  set.preload = spec.preload;
  set.snubber = spec.snubber;

  std::array<int, 2> orientation{1, -1};
  if (spec.arrangement == Arrangement::face_to_face) orientation = {-1, 1};
  if (spec.arrangement == Arrangement::tandem) orientation = {1, 1};
  const bool sliding_ring =
      spec.preload == PreloadMethod::soft && spec.arrangement != Arrangement::tandem;

  for (int b = 0; b < 2; ++b) {
    const auto& geometry = spec.bearings[static_cast<size_t>(b)];
    if (!geometry::is_ball_bearing(geometry.type)) {
      throw ComputeError(
          "a cylindrical roller bearing carries no axial load, so it cannot be part of an axially "
          "preloaded pair; use ball bearings (deep-groove or angular-contact)");
    }
    SetBearing sb;
    sb.model = bearing::compile(geometry, spec.model_options);
    sb.name = b < static_cast<int>(spec.names.size()) && !spec.names[static_cast<size_t>(b)].empty()
                  ? spec.names[static_cast<size_t>(b)]
                  : (b == 0 ? "first" : "second");
    sb.orientation = orientation[static_cast<size_t>(b)];
    sb.position = (b == 0 ? -0.5 : 0.5) * spec.spacing;
    sb.sliding = sliding_ring && spec.sliding_bearing == b;
    sb.map = local_map(sb.orientation, sb.position, sb.sliding);
    if (!spec.defects.empty()) apply_defects(sb, spec.defects[static_cast<size_t>(b)]);
    set.bearings.push_back(std::move(sb));
  }
  set.unknowns = sliding_ring ? 6 : 5;

  // Preload: the axial load each bearing carries at the preload state.
  double preload = spec.preload_force;
  switch (spec.preload) {
    case PreloadMethod::none:
      throw std::invalid_argument("a bearing pair needs a preload (hard or soft)");
    case PreloadMethod::hard_force:
    case PreloadMethod::soft:
      if (!(preload > 0.0)) throw std::invalid_argument("preload force must be positive");
      break;
    case PreloadMethod::hard_offset: {
      const double offset = spec.preload_offset;
      if (!(offset > 0.0)) throw std::invalid_argument("preload offset must be positive");
      auto total_shift = [&](double force) {
        double sum = 0.0;
        for (const auto& sb : set.bearings) sum += axial_preload(sb.model, force).axial_shift;
        return sum;
      };
      // Bracket in ln F, then secant/bisection (Σδ_a ∝ F^{2/3} roughly: nearly linear in ln F).
      double lo = std::log(1e-6), hi = std::log(1.0);
      while (total_shift(std::exp(hi)) < offset) {
        lo = hi;
        hi += std::log(4.0);
        if (hi > std::log(1e9)) {
          throw ComputeError(fmt::format(
              "the preload offset {:.6g} mm needs an axial preload above 1e9 N: no real pair",
              offset * 1e3));
        }
      }
      for (int iteration = 0; iteration < 200 && hi - lo > 1e-15; ++iteration) {
        const double mid = 0.5 * (lo + hi);
        (total_shift(std::exp(mid)) < offset ? lo : hi) = mid;
      }
      preload = std::exp(0.5 * (lo + hi));
      break;
    }
  }
  if (spec.arrangement == Arrangement::tandem && spec.preload != PreloadMethod::soft) {
    throw ComputeError(
        "a tandem (DT) pair has both bearings facing the same way, so nothing rigid can preload "
        "one against the other: use a soft (spring) preload, or DB / DF for a hard preload");
  }
  set.preload_force = preload;
  set.preload_offset = 0.0;
  for (auto& sb : set.bearings) {
    const AxialPreload state = axial_preload(sb.model, preload);
    sb.axial_offset = state.axial_displacement;
    set.preload_offset += state.axial_shift;
  }
  if (spec.preload == PreloadMethod::soft) {
    if (!(spec.spring_stiffness > 0.0))
      throw std::invalid_argument("spring stiffness must be positive");
    set.spring_stiffness = spec.spring_stiffness;
    if (sliding_ring) {
      set.spring = SpringMount::sliding_ring;
      set.spring_force = preload;
    } else {
      set.spring = SpringMount::shaft_to_housing;
      set.spring_force = 2.0 * preload;
    }
  }

  set.length_scale = std::max(set.bearings[0].model.length_scale, 0.5 * spec.spacing);
  set.max_step = std::min(step_cap(set.bearings[0].model), step_cap(set.bearings[1].model));
  set.stiffness_scale =
      typical_stiffness(set.bearings[0].model) + typical_stiffness(set.bearings[1].model);
  return set;
}

// ---------------------------------------------------------------------------------------------

SetEquilibrium evaluate_at(const BearingSetModel& m, const Vector5& displacement,
                           double ring_slide) {
  SetEquilibrium result;
  Vector6 y = Vector6::Zero();
  y.head<5>() = displacement;
  if (m.unknowns == 6) y[5] = ring_slide;
  for (const auto& sb : m.bearings) result.bearing_data.push_back(bearing::make_data(sb.model));
  result.bearing_displacement.assign(m.bearings.size(), Vector5::Zero());
  Assembly a;
  assemble(m, y, Vector5::Zero(), result.bearing_data, &result.bearing_displacement,
           bearing::output_all, a);
  result.displacement = displacement;
  result.ring_slide = m.unknowns == 6 ? ring_slide : 0.0;
  result.forces = a.residual.head<5>();
  result.stiffness = condensed_stiffness(m, a.jacobian);
  result.spring_force = a.spring_force;
  result.snubber_force = a.snubber_force;
  if (m.unknowns == 6) {
    result.residual = std::abs(a.residual[5]);
    if (result.residual > 1e-9 * std::max(1.0, a.magnitude)) {
      result.warnings.push_back(fmt::format(
          "the sliding ring is not in equilibrium at the given slide ({:.4g} N unbalanced)",
          a.residual[5]));
    }
  }
  return result;
}

SetEquilibrium solve(const BearingSetModel& m, const LoadCase& load_case,
                     const SolveSettings& settings, const VectorN* start, VectorN* solution) {
  // Free unknowns: shaft DOFs not held (a roller-only set has no axial stiffness: z is held),
  // and the ring slide.
  std::array<bool, 5> fixed = load_case.fixed;
  if (all_rollers(m) && !fixed[2]) {
    if (load_case.load[2] != 0.0) {
      throw ComputeError(fmt::format(
          "a cylindrical roller bearing carries no axial load (no flange contact is modelled): "
          "the axial load of {:.6g} N has no equilibrium",
          load_case.load[2]));
    }
    fixed[2] = true;
  }
  std::vector<int> free;
  for (int i = 0; i < 5; ++i) {
    if (!fixed[i]) free.push_back(i);
  }
  if (m.unknowns == 6) free.push_back(5);
  const Eigen::Index n = static_cast<Eigen::Index>(free.size());

  Vector6 full = Vector6::Zero();
  full.head<5>() = load_case.displacement;
  if (start != nullptr && start->size() == 6) full = *start;
  if (start != nullptr && start->size() == 5) full.head<5>() = *start;
  for (int i = 0; i < 5; ++i) {
    if (fixed[i]) full[i] = load_case.displacement[i];
  }
  Vector5 load = load_case.load;
  for (int i = 0; i < 5; ++i) {
    if (fixed[i]) load[i] = 0.0;
  }

  std::vector<BearingData> data;
  for (const auto& sb : m.bearings) data.push_back(bearing::make_data(sb.model));

  NewtonReport report;
  report.converged = true;
  if (n > 0) {
    Problem problem = [&](const VectorN& y, Evaluation& e) {
      Vector6 trial = full;
      for (Eigen::Index i = 0; i < n; ++i) trial[free[static_cast<size_t>(i)]] = y[i];
      Assembly a;
      assemble(m, trial, load, data, nullptr, bearing::output_jacobian, a);
      e.residual.resize(n);
      e.jacobian.resize(n, n);
      for (Eigen::Index i = 0; i < n; ++i) {
        e.residual[i] = a.residual[free[static_cast<size_t>(i)]];
        for (Eigen::Index j = 0; j < n; ++j) {
          e.jacobian(i, j) = a.jacobian(free[static_cast<size_t>(i)], free[static_cast<size_t>(j)]);
        }
      }
      e.potential = a.potential;
      e.magnitude = a.magnitude;
    };
    NewtonOptions options;
    options.max_iterations = settings.max_iterations;
    options.tolerance = settings.tolerance;
    options.unknown_scale = VectorN::Ones(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const int dof = free[static_cast<size_t>(i)];
      if (dof == 3 || dof == 4) options.unknown_scale[i] = m.length_scale;
    }
    Vector5 scaled_load = load;
    scaled_load[3] /= m.length_scale;
    scaled_load[4] /= m.length_scale;
    options.force_scale = std::max(scaled_load.norm(), 1e-6);
    options.max_step = m.max_step;
    options.stiffness_scale = m.stiffness_scale;
    VectorN y(n);
    for (Eigen::Index i = 0; i < n; ++i) y[i] = full[free[static_cast<size_t>(i)]];
    report = statics::solve(problem, y, options);
    for (Eigen::Index i = 0; i < n; ++i) full[free[static_cast<size_t>(i)]] = y[i];
  }
  if (!report.converged) throw ComputeError(newton_failure_message(m, load_case, report));

  SetEquilibrium result;
  result.bearing_data = std::move(data);
  result.bearing_displacement.assign(m.bearings.size(), Vector5::Zero());
  Assembly a;
  assemble(m, full, Vector5::Zero(), result.bearing_data, &result.bearing_displacement,
           bearing::output_all, a);
  result.displacement = full.head<5>();
  result.ring_slide = m.unknowns == 6 ? full[5] : 0.0;
  result.forces = a.residual.head<5>();
  result.stiffness = condensed_stiffness(m, a.jacobian);
  result.spring_force = a.spring_force;
  result.snubber_force = a.snubber_force;
  result.iterations = report.iterations;
  result.residual = report.residual;
  if (solution != nullptr) *solution = full;

  // Uniqueness: the free block of the (symmetrised, scaled) stiffness must be non-singular.
  if (n > 0) {
    Eigen::MatrixXd block(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        const int di = free[static_cast<size_t>(i)], dj = free[static_cast<size_t>(j)];
        const double si = (di == 3 || di == 4) ? m.length_scale : 1.0;
        const double sj = (dj == 3 || dj == 4) ? m.length_scale : 1.0;
        block(i, j) = 0.5 * (a.jacobian(di, dj) + a.jacobian(dj, di)) / (si * sj);
      }
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(block);
    const auto& values = eigen.eigenvalues();
    const double largest = std::max(values.cwiseAbs().maxCoeff(), 1e-300);
    for (Eigen::Index k = 0; k < n; ++k) {
      if (values[k] <= 1e-9 * largest) {
        Eigen::Index dominant = 0;
        eigen.eigenvectors().col(k).cwiseAbs().maxCoeff(&dominant);
        result.warnings.push_back(fmt::format(
            "the displacement is not unique along {} (zero stiffness there, {} loaded elements): "
            "the loads are exact, that displacement component is one of many",
            kDofNames[free[static_cast<size_t>(dominant)]], [&] {
              int count = 0;
              for (const auto& d : result.bearing_data) count += d.loaded_elements;
              return count;
            }()));
      }
    }
  }
  return result;
}

// ---------------------------------------------------------------------------------------------

AxialCurve axial_curve(const BearingSetModel& m, double from, double to, int points,
                       const SolveSettings& settings, const LoadCase* preload_point) {
  if (points < 2) throw std::invalid_argument("a curve needs at least 2 points");
  if (all_rollers(m)) {
    throw ComputeError(
        "a cylindrical roller bearing carries no axial load (no flange contact is modelled): it "
        "has no axial load–deflection curve");
  }
  if (const std::string m_text = implausible_preload(m); !m_text.empty()) {
    throw ComputeError(m_text);
  }
  AxialCurve curve;
  LoadCase axial;
  axial.fixed = {true, true, false, true, true};

  // Preload point: the set at rest, or one bearing under the load that preloads it.
  {
    const LoadCase& operating = preload_point != nullptr ? *preload_point : axial;
    SetEquilibrium at_rest;
    try {
      at_rest = solve(m, operating, settings);
    } catch (const ComputeError& error) {
      throw ComputeError(fmt::format("preload point: {}", error.what()));
    }
    curve.preload_point_load = operating.load;
    curve.preload_stiffness = at_rest.stiffness;
    curve.linearised_stiffness = at_rest.stiffness(2, 2);
    curve.radial_stiffness = at_rest.stiffness(0, 0);
    curve.moment_stiffness = at_rest.stiffness(3, 3);
  }

  // Points, solved outwards from the preload state on each side (continuation).
  curve.points.resize(static_cast<size_t>(points));
  std::vector<double> loads(static_cast<size_t>(points));
  for (int i = 0; i < points; ++i)
    loads[static_cast<size_t>(i)] = from + (to - from) * i / (points - 1);
  std::vector<int> order(static_cast<size_t>(points));
  for (int i = 0; i < points; ++i) order[static_cast<size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const double fa = loads[static_cast<size_t>(a)], fb = loads[static_cast<size_t>(b)];
    if ((fa >= 0.0) != (fb >= 0.0)) return fa >= 0.0;
    return std::abs(fa) < std::abs(fb);
  });
  VectorN warm_positive = VectorN::Zero(6), warm_negative = VectorN::Zero(6);
  for (int index : order) {
    const double F = loads[static_cast<size_t>(index)];
    LoadCase c = axial;
    c.load[2] = F;
    VectorN& warm = F >= 0.0 ? warm_positive : warm_negative;
    VectorN solution;
    SetEquilibrium e;
    try {
      e = solve(m, c, settings, &warm, &solution);
    } catch (const ComputeError& error) {
      throw ComputeError(fmt::format("axial load {:.6g} N: {}", F, error.what()));
    }
    warm = solution;
    // Plausibility at the two ends, where the contacts are loaded most (issue 17 item 3:
    // `curve --from -1e12 N` answered with rc 0).
    if (index == 0 || index == points - 1) {
      for (size_t b = 0; b < m.bearings.size(); ++b) {
        const std::string implausible = bearing::implausible_result(
            m.bearings[b].model, bearing::element_results(m.bearings[b].model, e.bearing_data[b]),
            "bearing " + m.bearings[b].name);
        if (!implausible.empty()) {
          throw ComputeError(
              fmt::format("axial load {:.6g} N: {}; beyond what the bearings can "
                          "carry: a smaller --from/--to range",
                          F, implausible));
        }
      }
    }
    curve.points[static_cast<size_t>(index)] = {F, e.displacement[2], e.stiffness(2, 2)};
    curve.total_iterations += e.iterations;
    curve.max_residual = std::max(curve.max_residual, e.residual);
  }

  // Transitions, located by displacement: z* where the event happens, then F(z*).
  struct Candidate {
    std::string kind;
    int bearing;
    double z;
    double ring_slide;  // NaN: solve the ring; else hold it
  };
  std::vector<Candidate> candidates;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t b = 0; b < m.bearings.size(); ++b) {
    const SetBearing& sb = m.bearings[b];
    const double onset_plus = bearing::axial_contact_onset(sb.model, +1);
    const double onset_minus = bearing::axial_contact_onset(sb.model, -1);
    if (m.arrangement == Arrangement::single) continue;  // no preload: contact opens at F = 0
    if (!sb.sliding) {
      // σ z* + o_b = onset.
      candidates.push_back(
          {"gapping", static_cast<int>(b), (onset_plus - sb.axial_offset) / sb.orientation, nan});
      if (std::isfinite(onset_minus)) {
        candidates.push_back({"opposite_contact", static_cast<int>(b),
                              (onset_minus - sb.axial_offset) / sb.orientation, nan});
      }
    } else {
      // The sliding ring's bearing unloads together with the spring reaching its free length:
      // w* = σ F_s0 / k_s, then σ (z* + w*) + o_b = onset.
      const double w = sb.orientation * m.spring_force / m.spring_stiffness;
      candidates.push_back(
          {"gapping", static_cast<int>(b), sb.orientation * (onset_plus - sb.axial_offset) - w, w});
    }
  }
  if (m.spring == SpringMount::shaft_to_housing) {
    candidates.push_back({"spring_slack", -1, m.spring_force / m.spring_stiffness, nan});
  }
  if (m.snubber) {
    if (m.snubber->direction >= 0)
      candidates.push_back({"snubber_contact", -1, m.snubber->gap, nan});
    if (m.snubber->direction <= 0)
      candidates.push_back({"snubber_contact", -1, -m.snubber->gap, nan});
  }
  const double low = std::min(from, to), high = std::max(from, to);
  for (const Candidate& c : candidates) {
    if (!std::isfinite(c.z)) continue;
    LoadCase held;
    held.fixed = {true, true, true, true, true};
    held.displacement[2] = c.z;
    SetEquilibrium e;
    if (std::isfinite(c.ring_slide)) {
      e = evaluate_at(m, held.displacement, c.ring_slide);
    } else {
      e = solve(m, held, settings);
    }
    const double F = e.forces[2];
    const double slack = 1e-9 * std::max({std::abs(low), std::abs(high), 1.0});
    if (F < low - slack || F > high + slack) continue;
    Transition t;
    t.kind = c.kind;
    t.bearing = c.bearing;
    if (c.bearing >= 0) t.bearing_name = m.bearings[static_cast<size_t>(c.bearing)].name;
    t.load = F;
    t.deflection = c.z;
    curve.transitions.push_back(std::move(t));
  }
  std::sort(curve.transitions.begin(), curve.transitions.end(),
            [](const Transition& a, const Transition& b) { return a.load < b.load; });
  return curve;
}

}  // namespace raceway::statics
