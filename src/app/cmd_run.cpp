// `raceway run CASE.toml -o results.h5 [--duration T] [--sample-rate R] [--csv] [--quiet]
// [--json]`: time-domain simulation of a case file, results to HDF5 (or CSV), a summary of
// every recorded signal (mean, RMS about the mean, peak-to-peak) on stdout.
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include "cli_support.hpp"
#include "commands.hpp"
#include "raceway/contact/hertz_point.hpp"
#include "raceway/contact/line_contact.hpp"
#include "raceway/core/error.hpp"
#include "raceway/io/case_config.hpp"
#include "raceway/io/results_file.hpp"
#include "raceway/model/equilibrium.hpp"
#include "raceway/model/modes.hpp"
#include "report_builder.hpp"

namespace raceway::app {
namespace {

using model::kDofNames;

const char* displacement_unit(int k) {
  return k < 3 ? "m" : "rad";
}
const char* velocity_unit(int k) {
  return k < 3 ? "m/s" : "rad/s";
}
const char* acceleration_unit(int k) {
  return k < 3 ? "m/s^2" : "rad/s^2";
}

constexpr double kPi = 3.14159265358979323846;

// Bearing results over time (docs/results.md, "bearing channels"): the peak Hertz pressure at
// the inner and outer race contacts over all elements, and the load zone. Coefficients are
// precomputed per bearing so that a sample costs one table evaluation and one cbrt per loaded
// ball, one sqrt per race for rollers, and a 120-point scan for the load zone.
//
// Balls: p_max = 3Q/(2πab) with a = a* X^{1/3}, b = b* X^{1/3}, X = 3Qη/(2Σρ) (contact/
// hertz_point.hpp), i.e. p_max = C(α) Q^{1/3}, C = 3/(2π a* b*) (2Σρ/(3η))^{2/3}, at each
// element's own contact angle α_j (as `raceway static`, bearing/element_results.hpp). C depends
// on α through γ = D cos α/d_m only; it is tabulated as a Chebyshev series in c = cos α on
// [0, 1] interpolating 16 exact contact::ball_race_contacts solutions at the Chebyshev nodes (the
// coefficients of this analytic function fall below 1e-13 relative by the 12th term, then reach
// the ellipticity solver's own noise).
// Rollers: p_max = √(q/(π R η)) per slice, q = slice load / slice width (Hertz line contact,
// DESIGN.md §2, E* = 1/η), of the most loaded slice.
// Load zone: the total angular measure of the azimuths ψ at which an element placed there would
// be loaded by the current ring displacement (no surface deviations) — for one contiguous zone
// the classical 2ψ_l (Harris & Kotzalas ch. 7; Stribeck's ±90° = π for a radially loaded
// bearing without clearance), 2π when all azimuths are loaded, 0 when none. Same definition as
// bearing::load_zone_half_angle (`raceway static`'s load_zone_half_angle, times 2): a 120-point
// scan (3°) with the edges refined by bisection to < 1e-12 rad; a zone narrower than 3° between
// two scan points is found around the most deflected element (an arc narrower than 3° that
// contains no element and is not the only one is missed; `raceway static` scans 0.1°).
class BearingMonitor {
 public:
  static constexpr int kTerms = 16;       ///< Chebyshev terms (coefficients fall to ~1e-13 by 12)
  static constexpr int kScan = 120;       ///< load-zone scan points (3°)
  static constexpr int kBisections = 38;  ///< edge to 2π/120/2^38 ≈ 2e-13 rad

  explicit BearingMonitor(const bearing::BearingModel& model) : model_(&model) {
    if (model.law == bearing::ElementLaw::ball) {
      // Chebyshev nodes x_k in (−1, 1) ↔ c = (x + 1)/2 in (0, 1).
      std::array<std::array<double, kTerms>, 2> values{};
      for (int k = 0; k < kTerms; ++k) {
        const double x = std::cos(kPi * (k + 0.5) / kTerms);
        const double c = 0.5 * (x + 1.0);
        const auto contacts =
            contact::ball_race_contacts(model.geometry, std::acos(c), model.options.hertz_method);
        values[0][k] = coefficient(contacts.inner);
        values[1][k] = coefficient(contacts.outer);
      }
      for (int race = 0; race < 2; ++race) {
        for (int m = 0; m < kTerms; ++m) {
          double sum = 0.0;
          for (int k = 0; k < kTerms; ++k)
            sum += values[race][k] * std::cos(kPi * m * (k + 0.5) / kTerms);
          series_[race][m] = (m == 0 ? 1.0 : 2.0) * sum / kTerms;
        }
      }
    } else {
      const auto rollers = contact::roller_race_contacts(model.geometry);
      roller_[0] = 1.0 / std::sqrt(kPi * rollers.inner.effective_radius * rollers.inner.compliance *
                                   model.slice_width);
      roller_[1] = 1.0 / std::sqrt(kPi * rollers.outer.effective_radius * rollers.outer.compliance *
                                   model.slice_width);
    }
    for (int m = 0; m < kScan; ++m) {
      scan_cos_[m] = std::cos(2.0 * kPi * m / kScan);
      scan_sin_[m] = std::sin(2.0 * kPi * m / kScan);
    }
    for (int i = 0; i < kBisections; ++i) {
      const double h = 2.0 * kPi / kScan / static_cast<double>(1ull << i);
      half_cos_[i] = std::cos(h);
      half_sin_[i] = std::sin(h);
    }
  }

  /// Peak pressure at the inner (0) and outer (1) race contacts over all elements [Pa].
  std::array<double, 2> max_pressure(const bearing::BearingData& d) const {
    std::array<double, 2> peak{0.0, 0.0};
    if (model_->law == bearing::ElementLaw::ball) {
      for (size_t j = 0; j < d.load.size(); ++j) {
        const double q = d.load[j];
        if (!(q > 0.0)) continue;
        const double x = 2.0 * std::clamp(d.cos_contact_angle[j], 0.0, 1.0) - 1.0;
        // Clenshaw, both races at once.
        double b1[2] = {0.0, 0.0}, b2[2] = {0.0, 0.0};
        for (int m = kTerms - 1; m >= 1; --m) {
          for (int r = 0; r < 2; ++r) {
            const double b0 = 2.0 * x * b1[r] - b2[r] + series_[r][m];
            b2[r] = b1[r];
            b1[r] = b0;
          }
        }
        const double cube_root = std::cbrt(q);
        for (int r = 0; r < 2; ++r) {
          const double c = x * b1[r] - b2[r] + series_[r][0];
          peak[r] = std::max(peak[r], c * cube_root);
        }
      }
      return peak;
    }
    double q_max = 0.0;
    for (double q : d.slice_load) q_max = std::max(q_max, q);
    return {roller_[0] * std::sqrt(q_max), roller_[1] * std::sqrt(q_max)};
  }

  /// Load zone [rad] at the local ring displacement u (definition above). `seed` [rad] is the
  /// azimuth of the most deflected element: a zone narrower than the scan step that lies between
  /// two scan points is found around it.
  double load_zone(const bearing::Vector5& u, double seed) const {
    const Predicate test = predicate(u);
    std::array<unsigned char, kScan> loaded;
    int count = 0;
    for (int m = 0; m < kScan; ++m) {  // branch-free, vectorised
      loaded[m] = test(scan_cos_[m], scan_sin_[m]);
      count += loaded[m];
    }
    if (count == kScan) return 2.0 * kPi;
    const double step = 2.0 * kPi / kScan;
    if (count == 0) {
      if (!test(std::cos(seed), std::sin(seed))) return 0.0;
      const double below = step * std::floor(seed / step);
      return edge(test, seed, below + step, true) - edge(test, below, seed, false);
    }
    // Runs of L loaded scan points hold L − 1 whole steps; each edge adds its part of a step.
    double measure = 0.0;
    int falls = 0;
    for (int m = 0; m < kScan; ++m) {
      const bool here = loaded[m] != 0;
      if (here == (loaded[(m + 1) % kScan] != 0)) continue;
      const double at = scan_edge(test, m, here);
      measure += here ? at : step - at;
      falls += here;
    }
    return measure + step * (count - falls);
  }

 private:
  static double coefficient(const contact::PointContact& c) {
    const double x = 2.0 * c.curvature.sum / (3.0 * c.compliance);
    const double x_third = std::cbrt(x);
    return 3.0 / (2.0 * kPi * c.ellipse.a_star * c.ellipse.b_star) * x_third * x_third;
  }

  struct Predicate;

  // Offset from ψ_m of the edge in scan interval [ψ_m, ψ_m + step] (state `here` at ψ_m), by
  // bisection: the lower end moves by halving steps h_i = step/2^i, its cos/sin by rotation with
  // the tabulated cos/sin h_i (no libm call).
  double scan_edge(const Predicate& test, int m, bool here) const {
    const double step = 2.0 * kPi / kScan;
    double a = 0.0;
    double ca = scan_cos_[m], sa = scan_sin_[m];
    for (int i = 1; i < kBisections; ++i) {
      const double cm = ca * half_cos_[i] - sa * half_sin_[i];
      const double sm = sa * half_cos_[i] + ca * half_sin_[i];
      if (test(cm, sm) == here) {
        a += step / static_cast<double>(1ull << i);
        ca = cm;
        sa = sm;
      }
    }
    return a + 0.5 * step / static_cast<double>(1ull << (kBisections - 1));
  }

  // Edge between a (state `at_a`) and b > a, by plain bisection (the rare narrow-zone path).
  static double edge(const Predicate& test, double a, double b, bool at_a) {
    for (int i = 0; i < 60 && b - a > 1e-13; ++i) {
      const double mid = 0.5 * (a + b);
      (test(std::cos(mid), std::sin(mid)) == at_a ? a : b) = mid;
    }
    return 0.5 * (a + b);
  }

  // Would an element at azimuth ψ (cos ψ, sin ψ) be loaded, δ(ψ) > 0 (bearing_model.hpp)?
  // Balls: p² + q² > A² (and p > 0 in a one-sided groove); rollers: the end slice of a tilted
  // roller, radial + |tilt|·(l − w)/2 > 0.
  struct Predicate {
    bool ball;
    bool one_sided;
    double p0, pc, ps, q0, qc, qs, a2;  // p = p0 + pc c + ps s, q = q0 + qc c + qs s (balls)
    double r0, rc, rs, tc, ts, end;     // radial = r0 + rc c + rs s, tilt = tc c + ts s (rollers)
    bool operator()(double c, double s) const {
      if (ball) {
        const double p = p0 + pc * c + ps * s;
        const double q = q0 + qc * c + qs * s;
        return (p * p + q * q > a2) & (!one_sided | (p > 0.0));
      }
      return r0 + rc * c + rs * s + std::abs(tc * c + ts * s) * end > 0.0;
    }
  };
  Predicate predicate(const bearing::Vector5& u) const {
    const bearing::BearingModel& m = *model_;
    const double r = m.inner_groove_centre_radius;
    const double a = m.groove_centre_distance;
    return {m.law == bearing::ElementLaw::ball,
            m.one_sided_groove,
            m.groove_centre_axial + u[2],
            -r * u[4],
            r * u[3],
            m.groove_centre_radial,
            u[0],
            u[1],
            a * a,
            -m.radial_clearance,
            u[0],
            u[1],
            u[4],
            -u[3],
            0.5 * (m.geometry.element_length - m.slice_width)};
  }

  const bearing::BearingModel* model_;
  std::array<std::array<double, kTerms>, 2> series_{};
  std::array<double, 2> roller_{};
  std::array<double, kScan> scan_cos_{};
  std::array<double, kScan> scan_sin_{};
  std::array<double, kBisections> half_cos_{};
  std::array<double, kBisections> half_sin_{};
};

// What each recorded column is computed from; `recorder_values` fills one row.
struct Recorder {
  std::vector<io::Channel> channels;
  std::vector<double> row;
  std::vector<double> ydot;
  std::vector<BearingMonitor> bearing_monitors;  ///< one per bearing connector

  void add(std::string name, std::string unit, std::string description) {
    channels.push_back({std::move(name), std::move(unit), std::move(description)});
  }
};

Recorder make_recorder(const model::System& system) {
  Recorder r;
  const bool excited = system.excited;
  for (const model::Body& body : system.bodies) {
    if (body.kind == model::BodyKind::base && excited) {
      const char* axis = kDofNames[system.excitation_axis];
      r.add(body.name + ".displacement." + axis, "m", "prescribed base displacement");
      r.add(body.name + ".velocity." + axis, "m/s", "prescribed base velocity");
      r.add(body.name + ".acceleration." + axis, "m/s^2", "prescribed base acceleration");
    }
    if (body.kind != model::BodyKind::rigid) continue;
    for (int k = 0; k < model::kDofCount; ++k) {
      if (body.state_index[k] < 0) continue;
      r.add(body.name + "." + kDofNames[k], displacement_unit(k), "absolute displacement");
      r.add(body.name + ".velocity." + kDofNames[k], velocity_unit(k), "absolute velocity");
      r.add(body.name + ".acceleration." + kDofNames[k], acceleration_unit(k),
            "absolute acceleration");
      if (excited && k == system.excitation_axis) {
        r.add(body.name + ".relative." + kDofNames[k], "m", "displacement relative to the base");
      }
    }
    if (body.speed_profile >= 0) {
      r.add(body.name + ".speed", "rad/s", "prescribed spin speed");
      r.add(body.name + ".angle", "rad", "spin angle");
    }
  }
  for (const model::BearingConnector& c : system.bearings) {
    const char* parts[] = {"force.x", "force.y", "force.z", "moment.x", "moment.y"};
    for (int k = 0; k < model::kDofCount; ++k) {
      r.add(c.name + "." + parts[k], k < 3 ? "N" : "N*m",
            "load carried by the bearing (bearing frame), acting on the outer body");
    }
    r.add(c.name + ".cage_angle", "rad", "cage angle θ_c (element azimuths turn with it)");
    r.add(c.name + ".max_element_load", "N", "largest element load");
    r.add(c.name + ".loaded_elements", "1", "number of loaded elements");
    r.add(c.name + ".max_pressure.inner", "Pa",
          "peak Hertz contact pressure at the inner race over all elements");
    r.add(c.name + ".max_pressure.outer", "Pa",
          "peak Hertz contact pressure at the outer race over all elements");
    r.add(c.name + ".load_zone", "rad",
          "angular extent of the loaded azimuths (2 psi_l for one zone; pi = Stribeck's +-90 deg)");
    r.bearing_monitors.emplace_back(c.model);
    if (c.record_elements) {
      for (int j = 0; j < c.model.element_count; ++j) {
        r.add(fmt::format("{}.element_{}.load", c.name, j), "N", "element load Q_j");
        r.add(fmt::format("{}.element_{}.contact_angle", c.name, j), "rad",
              "element contact angle");
      }
    }
  }
  for (const model::Gap& g : system.gaps) r.add(g.name + ".force", "N", "gap contact force");
  for (const model::SpringDamper& sp : system.springs) {
    for (int k = 0; k < model::kDofCount; ++k) {
      if (sp.stiffness[k] == 0.0 && sp.damping[k] == 0.0 && sp.preload_force[k] == 0.0) continue;
      r.add(sp.name + ".force." + kDofNames[k], k < 3 ? "N" : "N*m",
            "force of the spring on its second body");
    }
  }
  r.row.resize(r.channels.size());
  return r;
}

void fill_row(const model::System& system, model::SystemData& data, Recorder& r, double t,
              const std::vector<double>& y) {
  r.ydot.resize(y.size());
  model::rhs(system, data, t, y.data(), r.ydot.data());
  const int n = system.dof_count;
  const bool excited = system.excited;
  const model::BaseMotion base = system.excitation.at(t);
  size_t c = 0;
  for (const model::Body& body : system.bodies) {
    if (body.kind == model::BodyKind::base && excited) {
      r.row[c++] = base.displacement;
      r.row[c++] = base.velocity;
      r.row[c++] = base.acceleration;
    }
    if (body.kind != model::BodyKind::rigid) continue;
    for (int k = 0; k < model::kDofCount; ++k) {
      const int i = body.state_index[k];
      if (i < 0) continue;
      r.row[c++] = y[static_cast<size_t>(i)];
      r.row[c++] = y[static_cast<size_t>(n + i)];
      r.row[c++] = r.ydot[static_cast<size_t>(n + i)];
      if (excited && k == system.excitation_axis)
        r.row[c++] = y[static_cast<size_t>(i)] - base.displacement;
    }
    if (body.speed_profile >= 0) {
      const model::SpeedState s = system.speed_profiles[body.speed_profile].at(t);
      r.row[c++] = s.speed;
      r.row[c++] = s.angle;
    }
  }
  for (size_t b = 0; b < system.bearings.size(); ++b) {
    const auto& d = data.bearings[b];
    const int s = system.bearings[b].orientation;
    const double f[5] = {d.force[0], d.force[1], s * d.force[2], s * d.force[3], s * d.force[4]};
    for (double v : f) r.row[c++] = v;
    r.row[c++] = model::cage_angle(system, b, t);
    r.row[c++] = d.load.empty() ? 0.0 : *std::max_element(d.load.begin(), d.load.end());
    r.row[c++] = d.loaded_elements;
    const BearingMonitor& monitor = r.bearing_monitors[b];
    const std::array<double, 2> pressure = monitor.max_pressure(d);
    r.row[c++] = pressure[0];
    r.row[c++] = pressure[1];
    // Seed of the load-zone search: the azimuth of the most deflected element, in [0, 2π).
    const auto deepest = std::max_element(d.deflection.begin(), d.deflection.end());
    double seed = 0.0;
    if (deepest != d.deflection.end()) {
      const auto j = static_cast<size_t>(deepest - d.deflection.begin());
      seed = std::fmod(system.bearings[b].model.azimuth[j] + model::cage_angle(system, b, t),
                       2.0 * kPi);
      if (seed < 0.0) seed += 2.0 * kPi;
    }
    r.row[c++] = monitor.load_zone(data.bearing_u[b], seed);
    if (system.bearings[b].record_elements) {
      for (size_t j = 0; j < d.load.size(); ++j) {
        r.row[c++] = d.load[j];
        r.row[c++] = d.contact_angle[j];
      }
    }
  }
  for (double f : data.gap_force) r.row[c++] = f;
  for (size_t i = 0; i < system.springs.size(); ++i) {
    const model::SpringDamper& sp = system.springs[i];
    for (int k = 0; k < model::kDofCount; ++k) {
      if (sp.stiffness[k] == 0.0 && sp.damping[k] == 0.0 && sp.preload_force[k] == 0.0) continue;
      r.row[c++] = data.spring_force[i][k];
    }
  }
}

// Undamped natural frequencies at the static equilibrium as root attributes (docs/results.md):
// natural_frequency_count, natural_frequency_<k> [Hz] ascending, natural_frequency_<k>_dof (the
// dominant DOF, "shaft.x"). `equilibrium` is the run's own when it starts from equilibrium;
// otherwise it is solved here, and a case without one stores count 0 and the reason in
// natural_frequency_status.
void store_natural_frequencies(io::ResultsWriter& writer, const model::System& system,
                               model::SystemData& data, std::vector<double> equilibrium) {
  std::string status = "at the static equilibrium";
  std::vector<model::Mode> modes;
  try {
    if (static_cast<int>(equilibrium.size()) != system.dof_count) {
      equilibrium = model::static_equilibrium(system, data).displacement;
    }
    modes = model::modal_analysis(system, data, equilibrium, {.damped = false}).modes;
  } catch (const std::exception& error) {  // ComputeError: no equilibrium; the run goes on
    status = std::string("not computed: ") + error.what();
  }
  writer.set_attribute("natural_frequency_count", double(modes.size()));
  writer.set_attribute("natural_frequency_status", status);
  for (size_t k = 0; k < modes.size(); ++k) {
    writer.set_attribute(fmt::format("natural_frequency_{}", k + 1), modes[k].frequency);
    writer.set_attribute(fmt::format("natural_frequency_{}_dof", k + 1),
                         model::dof_label(system, modes[k].dominant_dof));
  }
}

// Wave passage frequencies of each bearing's waviness at the ring speeds at the end of the run
// (surface/surface_model.hpp), as root attributes wave_passage.<bearing>.<surface>.<order> [Hz]
// for the labels of `raceway analyze` (docs/results.md).
void store_wave_passage(io::ResultsWriter& writer, const model::System& system, double end_time) {
  const auto ring_hz = [&](int body) {
    const int profile = system.bodies[static_cast<size_t>(body)].speed_profile;
    return profile < 0 ? 0.0
                       : system.speed_profiles[static_cast<size_t>(profile)].at(end_time).speed /
                             (2.0 * 3.14159265358979323846);
  };
  for (const auto& c : system.bearings) {
    for (const auto& w : surface::wave_passage_frequencies(
             c.surface.defects, c.model.geometry, ring_hz(c.inner_body), ring_hz(c.outer_body))) {
      writer.set_attribute(
          fmt::format("wave_passage.{}.{}.{}", c.name, surface::surface_name(w.surface), w.order),
          w.frequency);
    }
  }
}

// Streaming summary of one column.
struct Summary {
  double sum = 0.0, sum_squares = 0.0;
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  long count = 0;
  void add(double v) {
    sum += v;
    sum_squares += v * v;
    min = std::min(min, v);
    max = std::max(max, v);
    ++count;
  }
  double mean() const { return count > 0 ? sum / static_cast<double>(count) : 0.0; }
  double rms_about_mean() const {
    if (count == 0) return 0.0;
    const double m = mean();
    return std::sqrt(std::max(0.0, sum_squares / static_cast<double>(count) - m * m));
  }
};

}  // namespace

void add_run_command(CLI::App& app) {
  struct Options {
    std::string case_file;
    std::string output;
    std::string duration;
    std::string sample_rate;
    bool csv = false;
    bool quiet = false;
    bool json = false;
    std::string report;
  };
  static Options o;
  auto* cmd = app.add_subcommand("run", "Simulate a case file in time; results to HDF5 or CSV");
  cmd->add_option("CASE", o.case_file, "Case file (TOML), see docs/case_file.md")->required();
  cmd->add_option("-o,--output", o.output, "Results file (default: CASE with .h5 or .csv)");
  cmd->add_option("--duration", o.duration, "Override [simulation] duration, e.g. \"0.2 s\"");
  cmd->add_option("--sample-rate", o.sample_rate, "Override the output rate, e.g. \"20 kHz\"");
  cmd->add_flag("--csv", o.csv, "Write CSV instead of HDF5");
  cmd->add_flag("--quiet", o.quiet, "No progress on stderr");
  cmd->add_flag("--json", o.json, "Summary as JSON on stdout");
  cmd->add_option("--report", o.report,
                  "Then write `raceway report` figures and index.html to this directory");
  cmd->callback([] {
    // A missing matplotlib should stop the run before it starts, not after an hour.
    if (!o.report.empty()) check_report_preconditions(o.report, {});
    io::CaseOverrides overrides;
    if (!o.duration.empty()) {
      overrides.duration = parse_option_quantity(o.duration, units::Dimension::time, "--duration");
    }
    if (!o.sample_rate.empty()) {
      overrides.sample_rate =
          parse_option_quantity(o.sample_rate, units::Dimension::frequency, "--sample-rate");
    }
    io::Case c = io::read_case(o.case_file, overrides);
    std::string output = o.output;
    if (output.empty()) {
      output =
          std::filesystem::path(o.case_file).replace_extension(o.csv ? ".csv" : ".h5").string();
    }

    // Initial state.
    model::SystemData data = model::make_data(c.system);
    const int n = c.system.dof_count;
    std::vector<double> y(static_cast<size_t>(2 * n), 0.0);
    int equilibrium_iterations = 0;
    std::vector<double> equilibrium;  // for the natural frequencies
    if (c.simulation.initial_state == io::InitialState::equilibrium) {
      const auto eq = model::static_equilibrium(c.system, data);
      std::copy(eq.displacement.begin(), eq.displacement.end(), y.begin());
      equilibrium_iterations = eq.iterations;
      equilibrium = eq.displacement;
    }
    for (int i = 0; i < n; ++i) {
      y[static_cast<size_t>(i)] += c.initial_offset[static_cast<size_t>(i)];
      y[static_cast<size_t>(n + i)] = c.initial_velocity[static_cast<size_t>(i)];
    }

    Recorder recorder = make_recorder(c.system);
    io::RunMetadata metadata;
    metadata.program_version = "raceway 0.1.0";
    metadata.config_path = o.case_file;
    metadata.config_text = c.config_text;
    metadata.text_attributes = {{"integrator", solver::method_name(c.simulation.solver.method)},
                                {"excitation", c.system.excitation.description()},
                                {"resolved_config", io::resolved_config(c)}};
    metadata.numeric_attributes = {{"sample_rate", c.simulation.sample_rate},
                                   {"duration", c.simulation.duration},
                                   {"relative_tolerance", c.simulation.solver.relative_tolerance},
                                   {"absolute_tolerance", c.simulation.solver.absolute_tolerance},
                                   {"equilibrium_iterations", double(equilibrium_iterations)}};
    io::ResultsWriter writer(output, recorder.channels, metadata,
                             o.csv ? io::ResultsFormat::csv : io::ResultsFormat::hdf5);
    store_natural_frequencies(writer, c.system, data, std::move(equilibrium));
    store_wave_passage(writer, c.system, c.simulation.duration);

    std::vector<Summary> summary(recorder.channels.size());
    const auto wall_start = std::chrono::steady_clock::now();
    auto last_report = wall_start;
    const bool tty = isatty(fileno(stderr)) != 0;
    const double duration = c.simulation.duration;
    auto observe = [&](double t, const std::vector<double>& state) {
      fill_row(c.system, data, recorder, t, state);
      writer.append(t, recorder.row);
      for (size_t i = 0; i < summary.size(); ++i) summary[i].add(recorder.row[i]);
      const auto now = std::chrono::steady_clock::now();
      if (!o.quiet && now - last_report > std::chrono::seconds(1)) {
        last_report = now;
        const double wall = std::chrono::duration<double>(now - wall_start).count();
        const double eta = t > 0.0 ? wall * (duration - t) / t : 0.0;
        fmt::print(stderr, "{}t = {:.4g} / {:.4g} s ({:.0f} %), wall {:.1f} s, ETA {:.1f} s{}",
                   tty ? "\r" : "", t, duration, 100.0 * t / duration, wall, eta, tty ? "" : "\n");
      }
      return true;
    };
    const solver::Outcome outcome =
        solver::integrate(c.system, data, y, 0.0, duration, 1.0 / c.simulation.sample_rate,
                          c.simulation.solver, observe);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (!o.quiet && tty) fmt::print(stderr, "\n");
    writer.set_attribute("steps", double(outcome.statistics.steps));
    writer.set_attribute("rhs_evaluations", double(outcome.statistics.rhs_evaluations));
    writer.set_attribute("error_test_failures", double(outcome.statistics.error_test_failures));
    writer.set_attribute("wall_time", wall);
    writer.finish(outcome.complete, outcome.complete ? "complete" : outcome.message);
    // A diverged run is reported too (what it recorded is what shows why it diverged).
    std::optional<ReportResult> report;
    if (!o.report.empty() && writer.rows() >= 2) report = write_report(output, o.report, {});

    nlohmann::json signals = nlohmann::json::object();
    for (size_t i = 0; i < summary.size(); ++i) {
      signals[recorder.channels[i].name] = {{"unit", recorder.channels[i].unit},
                                            {"mean", summary[i].mean()},
                                            {"rms", summary[i].rms_about_mean()},
                                            {"peak_to_peak", summary[i].max - summary[i].min}};
    }
    if (o.json) {
      nlohmann::json report_json = nullptr;
      if (report) report_json = {{"directory", report->directory}, {"figures", report->figures}};
      print_json({{"output", output},
                  {"report", report_json},
                  {"complete", outcome.complete},
                  {"message", outcome.message},
                  {"end_time", outcome.end_time},
                  {"samples", writer.rows()},
                  {"wall_time", wall},
                  {"steps", outcome.statistics.steps},
                  {"rhs_evaluations", outcome.statistics.rhs_evaluations},
                  {"signals", signals}});
    } else {
      fmt::print("{}: {} samples, {:.4g} s simulated in {:.2f} s wall ({} steps, {} rhs) -> {}\n",
                 o.case_file, writer.rows(), outcome.end_time, wall, outcome.statistics.steps,
                 outcome.statistics.rhs_evaluations, output);
      fmt::print("{:<40} {:>8} {:>14} {:>14} {:>14}\n", "signal", "unit", "mean", "rms",
                 "peak-to-peak");
      for (size_t i = 0; i < summary.size(); ++i) {
        fmt::print("{:<40} {:>8} {:>14.6g} {:>14.6g} {:>14.6g}\n", recorder.channels[i].name,
                   recorder.channels[i].unit, summary[i].mean(), summary[i].rms_about_mean(),
                   summary[i].max - summary[i].min);
      }
      if (report) {
        fmt::print("report: {} figures -> {}/index.html\n", report->figures.size(),
                   report->directory);
      } else if (!o.report.empty()) {
        fmt::print("report: none, fewer than 2 samples recorded\n");
      }
    }
    if (!outcome.complete) {
      throw ComputeError(outcome.message +
                         " (results up to t = " + fmt::format("{:.6g}", outcome.end_time) +
                         " s kept in " + output + ", marked incomplete)");
    }
  });
}

}  // namespace raceway::app
