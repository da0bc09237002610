// `raceway freq BEARING --speed S [--outer-speed S] [--contact-angle A] [--json]`: kinematic
// fault frequencies (FTF, BPFO, BPFI, BSF, 2·BSF) of a catalogue or user bearing.
#include <fmt/core.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "raceway/analysis/fault_families.hpp"
#include "raceway/config/catalogue.hpp"
#include "raceway/core/error.hpp"
#include "raceway/kinematics/frequencies.hpp"

namespace raceway::app {

void add_freq_command(CLI::App& app) {
  struct Options {
    std::string bearing;
    std::string speed;
    std::string outer_speed = "0";
    std::string contact_angle;
    bool json = false;
  };
  static Options o;
  auto* cmd = app.add_subcommand(
      "freq", "Kinematic fault frequencies (FTF, BPFO, BPFI, BSF, 2*BSF) without slip");
  cmd->add_option("BEARING", o.bearing, "Catalogue name or TOML file with a [bearing] table")
      ->required();
  cmd->add_option("--speed", o.speed, "Inner-ring (shaft) speed, e.g. \"1797 rpm\", \"30 Hz\"")
      ->required();
  cmd->add_option("--outer-speed", o.outer_speed, "Outer-ring speed (default 0: fixed housing)");
  cmd->add_option("--contact-angle", o.contact_angle,
                  "Operating contact angle instead of the free one, e.g. \"15 deg\"");
  cmd->add_flag("--json", o.json, "Print JSON (frequencies in Hz)");
  cmd->callback([] {
    const auto bearing = config::resolve_bearing(o.bearing);
    constexpr double two_pi = 2.0 * units::pi;
    const double inner_hz =
        parse_option_quantity(o.speed, units::Dimension::angular_speed, "--speed") / two_pi;
    const double outer_hz =
        parse_option_quantity(o.outer_speed, units::Dimension::angular_speed, "--outer-speed") /
        two_pi;
    double angle = bearing.contact_angle;
    if (!o.contact_angle.empty()) {
      angle = parse_option_quantity(o.contact_angle, units::Dimension::angle, "--contact-angle");
      if (!(angle >= 0.0 && angle < units::pi / 2.0)) {
        throw InputError({"<command line>", 0}, "--contact-angle", "\"" + o.contact_angle + "\"",
                         "out of range", "an angle in [0 deg, 90 deg)");
      }
    }
    if (inner_hz == outer_hz) {
      throw InputError({"<command line>", 0}, "--speed", "\"" + o.speed + "\"",
                       "inner and outer ring turn at the same speed: nothing rolls",
                       "ring speeds that differ");
    }
    const auto f = kinematics::defect_frequencies_at(bearing, angle, inner_hz, outer_hz);
    const double relative = std::abs(inner_hz - outer_hz);
    if (o.json) {
      // Families by their machine names (analysis/fault_families.hpp), in Hz and in orders of
      // the relative ring speed.
      print_json({{"bearing", bearing.name},
                  {"contact_angle", angle},
                  {"inner_ring_hz", f.inner_ring},
                  {"outer_ring_hz", f.outer_ring},
                  {"cage_hz", f.cage},
                  {"fault_frequencies", analysis::fault_frequencies_json(f, relative)},
                  {"orders", analysis::fault_frequencies_json(f, relative, relative)}});
      return;
    }
    fmt::print("{}: Z = {}, contact angle {:.2f}°, inner ring {:.4f} Hz, outer ring {:.4f} Hz\n",
               bearing.name.empty() ? o.bearing : bearing.name, bearing.elements,
               angle * 180.0 / units::pi, inner_hz, outer_hz);
    fmt::print("{:<34} {:>12} {:>14}\n", "", "Hz", "x |f_i - f_o|");
    auto row = [&](const char* label, double hz) {
      fmt::print("{:<34} {:>12.4f} {:>14.4f}\n", label, hz, hz / relative);
    };
    row("FTF (cage)", f.ftf);
    row("BPFO (outer race defect)", f.bpfo);
    row("BPFI (inner race defect)", f.bpfi);
    row("BSF (element spin)", f.bsf);
    row("2*BSF (element defect)", f.element_defect);
  });
}

}  // namespace raceway::app
