#include "raceway/core/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace raceway::units {
namespace {

using D = Dimension;
constexpr double inch = 0.0254;
constexpr double pound_force = 4.4482216152605;  // lbf in N (NIST SP 811)
constexpr double pound_mass = 0.45359237;        // lb in kg (exact)
constexpr double psi_pa = pound_force / (inch * inch);

// Symbols as users write them. Alternatives ("um" and "µm", "N*s/m" and "Ns/m") are listed
// separately so that the accepted-unit lists in error messages show what can be typed.
const std::array kUnits{
    Unit{"", D::dimensionless, 1.0},
    Unit{"m", D::length, 1.0},
    Unit{"mm", D::length, 1e-3},
    Unit{"um", D::length, 1e-6},
    Unit{"µm", D::length, 1e-6},
    Unit{"nm", D::length, 1e-9},  // tolerances and waviness amplitudes
    Unit{"in", D::length, inch},
    Unit{"N", D::force, 1.0},
    Unit{"kN", D::force, 1e3},
    Unit{"lbf", D::force, pound_force},
    Unit{"kg", D::mass, 1.0},
    Unit{"g", D::mass, 1e-3},
    Unit{"lb", D::mass, pound_mass},
    Unit{"rad", D::angle, 1.0},
    Unit{"deg", D::angle, pi / 180.0},
    Unit{"mrad", D::angle, 1e-3},
    Unit{"urad", D::angle, 1e-6},
    Unit{"µrad", D::angle, 1e-6},
    Unit{"rad/s", D::angular_speed, 1.0},
    Unit{"rpm", D::angular_speed, 2.0 * pi / 60.0},
    Unit{"Hz", D::angular_speed, 2.0 * pi},
    Unit{"Hz", D::frequency, 1.0},
    Unit{"kHz", D::frequency, 1e3},
    Unit{"s", D::time, 1.0},
    Unit{"ms", D::time, 1e-3},
    Unit{"us", D::time, 1e-6},
    Unit{"µs", D::time, 1e-6},
    Unit{"Pa", D::pressure, 1.0},
    Unit{"kPa", D::pressure, 1e3},
    Unit{"MPa", D::pressure, 1e6},
    Unit{"GPa", D::pressure, 1e9},
    Unit{"psi", D::pressure, psi_pa},
    Unit{"N/m", D::stiffness, 1.0},
    Unit{"N/mm", D::stiffness, 1e3},
    Unit{"N/um", D::stiffness, 1e6},
    Unit{"lbf/in", D::stiffness, pound_force / inch},
    Unit{"N*s/m", D::damping, 1.0},
    Unit{"Ns/m", D::damping, 1.0},
    Unit{"N*s/mm", D::damping, 1e3},
    Unit{"Ns/mm", D::damping, 1e3},
    Unit{"m/s^2", D::acceleration, 1.0},
    Unit{"g", D::acceleration, standard_gravity},
    Unit{"g^2/Hz", D::acceleration_psd, standard_gravity* standard_gravity},
    Unit{"(m/s^2)^2/Hz", D::acceleration_psd, 1.0},
    Unit{"N*m", D::moment, 1.0},
    Unit{"Nm", D::moment, 1.0},
    Unit{"N*mm", D::moment, 1e-3},
    Unit{"Nmm", D::moment, 1e-3},
    Unit{"kg/m^3", D::density, 1.0},
    Unit{"g/cm^3", D::density, 1e3},
    Unit{"kg*m^2", D::inertia, 1.0},
    Unit{"kg*mm^2", D::inertia, 1e-6},
    Unit{"g*mm^2", D::inertia, 1e-9},
    Unit{"m/s", D::velocity, 1.0},
    Unit{"mm/s", D::velocity, 1e-3},
    Unit{"N*m*s/rad", D::rotational_damping, 1.0},
    Unit{"N*m*s", D::rotational_damping, 1.0},
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

std::span<const Unit> known_units() {
  return kUnits;
}

std::string_view dimension_name(Dimension dimension) {
  switch (dimension) {
    case D::dimensionless: return "dimensionless";
    case D::length: return "length";
    case D::force: return "force";
    case D::mass: return "mass";
    case D::angle: return "angle";
    case D::angular_speed: return "speed";
    case D::frequency: return "frequency";
    case D::time: return "time";
    case D::pressure: return "stress";
    case D::stiffness: return "stiffness";
    case D::damping: return "damping";
    case D::acceleration: return "acceleration";
    case D::acceleration_psd: return "acceleration PSD";
    case D::moment: return "moment";
    case D::density: return "density";
    case D::inertia: return "moment of inertia";
    case D::velocity: return "velocity";
    case D::rotational_damping: return "rotational damping";
  }
  return "unknown";
}

std::string_view si_symbol(Dimension dimension) {
  switch (dimension) {
    case D::dimensionless: return "1";
    case D::length: return "m";
    case D::force: return "N";
    case D::mass: return "kg";
    case D::angle: return "rad";
    case D::angular_speed: return "rad/s";
    case D::frequency: return "Hz";
    case D::time: return "s";
    case D::pressure: return "Pa";
    case D::stiffness: return "N/m";
    case D::damping: return "N*s/m";
    case D::acceleration: return "m/s^2";
    case D::acceleration_psd: return "(m/s^2)^2/Hz";
    case D::moment: return "N*m";
    case D::density: return "kg/m^3";
    case D::inertia: return "kg*m^2";
    case D::velocity: return "m/s";
    case D::rotational_damping: return "N*m*s/rad";
  }
  return "?";
}

std::string accepted_units(Dimension dimension) {
  std::string list;
  for (const Unit& unit : kUnits) {
    if (unit.dimension != dimension || unit.symbol.empty()) continue;
    if (!list.empty()) list += ", ";
    list += unit.symbol;
  }
  return list.empty() ? std::string("a plain number") : list;
}

double parse_quantity(std::string_view text, Dimension expected) {
  const std::string_view s = trim(text);
  // std::from_chars accepts no leading '+': allow it by skipping.
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  double number = 0.0;
  const auto [end, ec] = std::from_chars(first, last, number);
  if (ec == std::errc::result_out_of_range) {
    throw std::invalid_argument("'" + std::string(s) +
                                "': the number is beyond the range of a double (|x| < 1.8e308, "
                                "and not below 2.2e-308 unless 0)");
  }
  if (ec == std::errc() && end != first && !std::isfinite(number)) {
    // No physical input is infinite or undefined (issue 17 findings 13, 16).
    throw std::invalid_argument("'" + std::string(s) + "' is not a finite number");
  }
  if (ec != std::errc() || end == first) {
    throw std::invalid_argument(
        "'" + std::string(s) + "' does not start with a number; write e.g. \"1.5 " +
        std::string(accepted_units(expected).substr(0, accepted_units(expected).find(','))) + "\"");
  }
  const std::string_view symbol = trim(std::string_view(end, static_cast<size_t>(last - end)));
  const Unit* same_symbol = nullptr;
  for (const Unit& unit : kUnits) {
    if (unit.symbol != symbol) continue;
    if (unit.dimension == expected || (symbol.empty())) return number * unit.to_si;
    same_symbol = &unit;
  }
  const std::string valid =
      "a " + std::string(dimension_name(expected)) + " in " + accepted_units(expected);
  if (same_symbol != nullptr) {
    throw std::invalid_argument("unit '" + std::string(symbol) + "' is a " +
                                std::string(dimension_name(same_symbol->dimension)) + ", not a " +
                                std::string(dimension_name(expected)) + "; expected " + valid);
  }
  throw std::invalid_argument("unknown unit '" + std::string(symbol) + "'; expected " + valid);
}

double from_si(double value_si, std::string_view symbol) {
  for (const Unit& unit : kUnits) {
    if (unit.symbol == symbol) return value_si / unit.to_si;
  }
  throw std::invalid_argument("unknown unit '" + std::string(symbol) + "'");
}

}  // namespace raceway::units
