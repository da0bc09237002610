#include "raceway/surface/surface_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace raceway::surface {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// x wrapped into [−π, π] without a loop (angles grow without bound during a run).
double wrap(double x) {
  return x - kTwoPi * std::nearbyint(x / kTwoPi);
}

std::array<double, 2> rotated(const std::array<double, 2>& tilt, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * tilt[0] - s * tilt[1], s * tilt[0] + c * tilt[1]};
}

}  // namespace

const char* surface_name(Surface surface) {
  switch (surface) {
    case Surface::outer_race: return "outer_race";
    case Surface::inner_race: return "inner_race";
    case Surface::element: return "element";
  }
  return "?";
}

bool DefectSet::empty() const {
  bool sized = false;
  for (double d : diameter_deviation) sized = sized || d != 0.0;
  return waviness.empty() && pits.empty() && !sized && inner_tilt == std::array<double, 2>{} &&
         outer_tilt == std::array<double, 2>{};
}

SurfaceModel compile(const DefectSet& defects, const geometry::BearingGeometry& geometry,
                     std::span<const double> azimuth, std::span<const double> slice_position) {
  SurfaceModel m;
  m.defects = defects;
  const int z = geometry.elements;
  if (static_cast<int>(azimuth.size()) != z) {
    throw std::invalid_argument("surface::compile: one azimuth per element expected");
  }
  m.element_count = z;
  m.slice_count = slice_position.empty() ? 1 : static_cast<int>(slice_position.size());
  m.azimuth.assign(azimuth.begin(), azimuth.end());
  const double d = geometry.element_diameter, dm = geometry.pitch_diameter;
  const double cos_alpha = std::cos(geometry.contact_angle);
  m.element_radius = 0.5 * d;
  m.outer_contact_radius = 0.5 * (dm + d * cos_alpha);
  m.inner_contact_radius = 0.5 * (dm - d * cos_alpha);
  const double gamma = d * cos_alpha / dm;
  m.spin_ratio = dm / (2.0 * d) * (1.0 - gamma * gamma);

  const auto check_element = [z](int j, const char* what) {
    if (j < 0 || j >= z) {
      throw std::invalid_argument(std::string(what) + ": element " + std::to_string(j) +
                                  " does not exist (0 to " + std::to_string(z - 1) + ")");
    }
  };

  for (const Waviness& w : defects.waviness) {
    for (const WavinessOrder& o : w.orders) {
      if (o.order < 1) throw std::invalid_argument("waviness order must be >= 1");
      if (o.amplitude == 0.0) continue;
      if (w.surface != Surface::element) {
        m.harmonics.push_back({w.surface, -1, static_cast<double>(o.order), o.amplitude, o.phase});
        continue;
      }
      if (w.elements.empty()) {
        for (int j = 0; j < z; ++j) {
          m.harmonics.push_back({w.surface, j, static_cast<double>(o.order), o.amplitude, o.phase});
        }
      }
      for (int j : w.elements) {
        check_element(j, "element waviness");
        m.harmonics.push_back({w.surface, j, static_cast<double>(o.order), o.amplitude, o.phase});
      }
    }
  }

  m.base_clearance.assign(static_cast<size_t>(z), 0.0);
  if (!defects.diameter_deviation.empty()) {
    if (static_cast<int>(defects.diameter_deviation.size()) != z) {
      throw std::invalid_argument("diameter_deviation needs one value per element (" +
                                  std::to_string(z) + ")");
    }
    for (int j = 0; j < z; ++j) m.base_clearance[j] = -defects.diameter_deviation[j];
  }

  // Relative radii of curvature in the rolling direction (see the header).
  const double outer_radius = 1.0 / (1.0 / m.element_radius - 1.0 / m.outer_contact_radius);
  const double inner_radius = 1.0 / (1.0 / m.element_radius + 1.0 / m.inner_contact_radius);
  for (const Pit& pit : defects.pits) {
    SurfaceModel::CompiledPit c;
    c.surface = pit.surface;
    c.element = pit.element;
    c.angle = pit.angle;
    const double circumference =
        kTwoPi * (pit.surface == Surface::outer_race   ? m.outer_contact_radius
                  : pit.surface == Surface::inner_race ? m.inner_contact_radius
                                                       : m.element_radius);
    if (!(pit.profile.width < 0.5 * circumference)) {
      throw std::invalid_argument(
          "a pit must be narrower than half the circumference of its "
          "surface (" +
          std::to_string(0.5 * circumference * 1e3) + " mm)");
    }
    if (pit.surface == Surface::element) check_element(pit.element, "element pit");
    if (pit.surface != Surface::inner_race)
      c.outer_drop = make_drop_table(pit.profile, outer_radius);
    if (pit.surface != Surface::outer_race)
      c.inner_drop = make_drop_table(pit.profile, inner_radius);
    c.covers_slice.assign(static_cast<size_t>(m.slice_count), 0);
    for (int k = 0; k < m.slice_count; ++k) {
      const double zk = slice_position.empty() ? 0.0 : slice_position[k];
      c.covers_slice[k] =
          pit.axial_extent <= 0.0 || std::abs(zk - pit.axial_position) <= 0.5 * pit.axial_extent;
    }
    m.pits.push_back(std::move(c));
  }

  m.inner_tilt = defects.inner_tilt;
  m.outer_tilt = defects.outer_tilt;
  m.tilted = m.inner_tilt != std::array<double, 2>{} || m.outer_tilt != std::array<double, 2>{};
  bool sized = false;
  for (double e : m.base_clearance) sized = sized || e != 0.0;
  m.active = !m.harmonics.empty() || !m.pits.empty() || sized;
  return m;
}

void extra_clearance(const SurfaceModel& m, const RingAngles& angles, std::span<double> clearance,
                     std::span<double> clearance_rate) {
  const int z = m.element_count, ns = m.slice_count;
  const bool rates = !clearance_rate.empty();
  const double spin = m.spin_ratio * (angles.inner - angles.outer);
  const double spin_rate = m.spin_ratio * (angles.inner_rate - angles.outer_rate);
  const double outer_rate = angles.cage_rate - angles.outer_rate;  // element over outer race
  const double inner_rate = angles.cage_rate - angles.inner_rate;  // element over inner race
  // Per element first (waviness, size), then per slice (pits), written once per contact.
  for (int j = 0; j < z; ++j) {
    const double psi = m.azimuth[j] + angles.cage;
    double e = m.base_clearance[j], e_rate = 0.0;
    for (const auto& h : m.harmonics) {
      switch (h.surface) {
        case Surface::outer_race: {
          const double phase = h.order * (psi - angles.outer) + h.phase;
          e += h.amplitude * std::cos(phase);
          if (rates) e_rate -= h.amplitude * h.order * outer_rate * std::sin(phase);
          break;
        }
        case Surface::inner_race: {
          const double phase = h.order * (psi - angles.inner) + h.phase;
          e -= h.amplitude * std::cos(phase);
          if (rates) e_rate += h.amplitude * h.order * inner_rate * std::sin(phase);
          break;
        }
        case Surface::element:
          if (h.element == j) {
            const double at_outer = h.phase - h.order * spin;
            const double at_inner = h.phase + h.order * (kPi - spin);
            e -= h.amplitude * (std::cos(at_outer) + std::cos(at_inner));
            if (rates) {
              e_rate -=
                  h.amplitude * h.order * spin_rate * (std::sin(at_outer) + std::sin(at_inner));
            }
          }
          break;
      }
    }
    for (int k = 0; k < ns; ++k) {
      clearance[static_cast<size_t>(j) * ns + k] = e;
      if (rates) clearance_rate[static_cast<size_t>(j) * ns + k] = e_rate;
    }
  }
  for (const auto& pit : m.pits) {
    for (int j = 0; j < z; ++j) {
      double drop = 0.0, drop_rate = 0.0;
      const double psi = m.azimuth[j] + angles.cage;
      switch (pit.surface) {
        case Surface::outer_race: {
          const double s = m.outer_contact_radius * wrap(psi - angles.outer - pit.angle);
          drop = pit.outer_drop.at(s);
          if (rates) drop_rate = pit.outer_drop.slope(s) * m.outer_contact_radius * outer_rate;
          break;
        }
        case Surface::inner_race: {
          const double s = m.inner_contact_radius * wrap(psi - angles.inner - pit.angle);
          drop = pit.inner_drop.at(s);
          if (rates) drop_rate = pit.inner_drop.slope(s) * m.inner_contact_radius * inner_rate;
          break;
        }
        case Surface::element: {
          if (j != pit.element) continue;
          const double so = m.element_radius * wrap(pit.angle + spin);
          const double si = m.element_radius * wrap(pit.angle + spin - kPi);
          drop = pit.outer_drop.at(so) + pit.inner_drop.at(si);
          if (rates) {
            drop_rate = (pit.outer_drop.slope(so) + pit.inner_drop.slope(si)) * m.element_radius *
                        spin_rate;
          }
          break;
        }
      }
      if (drop == 0.0 && drop_rate == 0.0) continue;
      for (int k = 0; k < ns; ++k) {
        if (!pit.covers_slice[k]) continue;
        clearance[static_cast<size_t>(j) * ns + k] += drop;
        if (rates) clearance_rate[static_cast<size_t>(j) * ns + k] += drop_rate;
      }
    }
  }
}

std::array<double, 2> ring_tilt(const SurfaceModel& m, const RingAngles& angles) {
  const auto inner = rotated(m.inner_tilt, angles.inner);
  const auto outer = rotated(m.outer_tilt, angles.outer);
  return {inner[0] - outer[0], inner[1] - outer[1]};
}

}  // namespace raceway::surface
