// `raceway contact BEARING --load Q [--contact-angle A] [--method exact|hamrock_brewe] [--json]`:
// Hertz contact of one rolling element under normal load Q on the inner and outer raceway.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "cli_support.hpp"
#include "commands.hpp"
#include "raceway/analysis/contact_json.hpp"
#include "raceway/bearing/element_results.hpp"
#include "raceway/config/catalogue.hpp"
#include "raceway/contact/hertz_point.hpp"
#include "raceway/contact/line_contact.hpp"
#include "raceway/core/error.hpp"

namespace raceway::app {
namespace {

void print_row(const char* label, double inner, double outer, const char* unit, double scale) {
  fmt::print("{:<30} {:>14.6g} {:>14.6g}  {}\n", label, inner * scale, outer * scale, unit);
}

// Issue 17 item 3: `contact --load 1e15 N` answered with rc 0; beyond the model's validity the
// answer is "cannot compute" (exit 3), naming the quantity and the limit.
void check_plausible(double max_pressure, double approach, double element_diameter,
                     const std::string& load_text) {
  const std::string m =
      bearing::implausible_contact(max_pressure, approach, element_diameter, "this contact");
  if (!m.empty()) {
    throw ComputeError(fmt::format("--load {}: {}; a smaller --load", load_text, m));
  }
}

}  // namespace

void add_contact_command(CLI::App& app) {
  struct Options {
    std::string bearing;
    std::string load;
    std::string contact_angle;
    std::string method = "exact";
    bool json = false;
  };
  static Options o;
  auto* cmd = app.add_subcommand(
      "contact", "Hertz contact of one element under a normal load, inner and outer raceway");
  cmd->add_option("BEARING", o.bearing, "Catalogue name or TOML file with a [bearing] table")
      ->required();
  cmd->add_option("--load", o.load, "Normal load on one rolling element, e.g. \"1000 N\"")
      ->required();
  cmd->add_option("--contact-angle", o.contact_angle,
                  "Contact angle (ball bearings; default the free contact angle)");
  cmd->add_option("--method", o.method,
                  "Ellipticity and elliptic integrals: exact (default) or hamrock_brewe fits")
      ->check(CLI::IsMember({"exact", "hamrock_brewe"}));
  cmd->add_flag("--json", o.json, "Print JSON (SI units)");
  cmd->callback([] {
    const auto bearing = config::resolve_bearing(o.bearing);
    if (bearing.kinematics_only) {
      throw InputError({"<command line>", 0}, "BEARING", "\"" + o.bearing + "\"",
                       "a kinematics-only catalogue entry: no groove curvatures / roller length "
                       "for a contact calculation",
                       "a bearing with full geometry, or a TOML file with catalogue = \"" +
                           bearing.name + "\" and the curvatures (or element_length)");
    }
    const double load = parse_option_quantity(o.load, units::Dimension::force, "--load");
    if (!(load >= 0.0)) {
      throw InputError({"<command line>", 0}, "--load", "\"" + o.load + "\"",
                       "a contact load cannot be negative (a contact cannot pull)", "a force >= 0");
    }
    nlohmann::json out = {{"bearing", bearing.name}, {"load", load}};
    const bool ball = geometry::is_ball_bearing(bearing.type);
    if (ball) {
      double angle = bearing.contact_angle;
      if (!o.contact_angle.empty()) {
        angle = parse_option_quantity(o.contact_angle, units::Dimension::angle, "--contact-angle");
        if (!(angle >= 0.0 && angle < units::pi / 2.0)) {
          throw InputError({"<command line>", 0}, "--contact-angle", "\"" + o.contact_angle + "\"",
                           "out of range", "an angle in [0 deg, 90 deg)");
        }
      }
      const auto method =
          o.method == "exact" ? contact::HertzMethod::exact : contact::HertzMethod::hamrock_brewe;
      const auto c = contact::ball_race_contacts(bearing, angle, method);
      const auto si = contact::evaluate(c.inner, load);
      const auto so = contact::evaluate(c.outer, load);
      check_plausible(std::max(si.max_pressure, so.max_pressure), si.approach + so.approach,
                      bearing.element_diameter, o.load);
      out["contact_angle"] = angle;
      out["method"] = o.method;
      out["load_deflection_exponent"] = 1.5;
      out["inner"] = analysis::contact_json(c.inner, si);
      out["outer"] = analysis::contact_json(c.outer, so);
      out["stiffness_constant_series"] = c.stiffness_constant_series;
      out["total_approach"] = si.approach + so.approach;
      if (o.json) {
        print_json(out);
        return;
      }
      fmt::print("{}: ball on raceway, Q = {:g} N, contact angle {:.2f}°, {} Hertz\n",
                 bearing.name.empty() ? o.bearing : bearing.name, load, angle * 180.0 / units::pi,
                 o.method);
      fmt::print("{:<30} {:>14} {:>14}\n", "", "inner", "outer");
      print_row("curvature sum Σρ", c.inner.curvature.sum, c.outer.curvature.sum, "1/mm", 1e-3);
      print_row("curvature difference F(ρ)", c.inner.curvature.difference,
                c.outer.curvature.difference, "", 1.0);
      print_row("ellipticity κ = a/b", c.inner.ellipse.ellipticity, c.outer.ellipse.ellipticity, "",
                1.0);
      print_row("semi-major axis a", si.a, so.a, "mm", 1e3);
      print_row("semi-minor axis b", si.b, so.b, "mm", 1e3);
      print_row("approach δ", si.approach, so.approach, "µm", 1e6);
      print_row("maximum pressure", si.max_pressure, so.max_pressure, "MPa", 1e-6);
      print_row("K (Q = K δ^1.5)", c.inner.stiffness_constant, c.outer.stiffness_constant,
                "N/m^1.5", 1.0);
      fmt::print("{:<30} {:>14.6g}  N/m^1.5\n", "K_n, inner and outer in series",
                 c.stiffness_constant_series);
      return;
    }
    if (!o.contact_angle.empty()) {
      throw InputError({"<command line>", 0}, "--contact-angle", "\"" + o.contact_angle + "\"",
                       "a cylindrical roller bearing has no contact angle", "leave it out");
    }
    const auto c = contact::roller_race_contacts(bearing);
    const auto si = contact::evaluate(c.inner, load);
    const auto so = contact::evaluate(c.outer, load);
    check_plausible(std::max(si.max_pressure, so.max_pressure), si.approach + so.approach,
                    bearing.element_diameter, o.load);
    out["load_deflection_exponent"] = contact::palmgren_exponent;
    out["inner"] = analysis::contact_json(c.inner, si);
    out["outer"] = analysis::contact_json(c.outer, so);
    out["stiffness_constant_series"] = c.stiffness_constant_series;
    out["total_approach"] = si.approach + so.approach;
    if (o.json) {
      print_json(out);
      return;
    }
    fmt::print("{}: roller on raceway (line contact, Palmgren), Q = {:g} N, l = {:g} mm\n",
               bearing.name.empty() ? o.bearing : bearing.name, load, bearing.element_length * 1e3);
    fmt::print("{:<30} {:>14} {:>14}\n", "", "inner", "outer");
    print_row("effective radius R", c.inner.effective_radius, c.outer.effective_radius, "mm", 1e3);
    print_row("half-width b", si.half_width, so.half_width, "mm", 1e3);
    print_row("approach δ", si.approach, so.approach, "µm", 1e6);
    print_row("maximum pressure", si.max_pressure, so.max_pressure, "MPa", 1e-6);
    print_row("K (Q = K δ^(10/9))", c.inner.stiffness_constant, c.outer.stiffness_constant,
              "N/m^(10/9)", 1.0);
    fmt::print("{:<30} {:>14.6g}  N/m^(10/9)\n", "K_n, inner and outer in series",
               c.stiffness_constant_series);
  });
}

}  // namespace raceway::app
