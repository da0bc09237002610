// `raceway catalogue [--json]`: the shipped bearings and their sources.
#include <fmt/core.h>

#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "raceway/config/catalogue.hpp"
#include "raceway/core/units.hpp"

namespace raceway::app {

void add_catalogue_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("catalogue", "List the bearings shipped in the catalogue");
  static bool json = false;
  cmd->add_flag("--json", json, "Print the catalogue as JSON (SI units)");
  cmd->callback([] {
    const auto& catalogue = config::Catalogue::builtin();
    if (json) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& b : catalogue.entries()) {
        nlohmann::json entry = {
            {"name", b.name},
            {"type", geometry::type_name(b.type)},
            {"elements", b.elements},
            {"element_diameter", b.element_diameter},
            {"pitch_diameter", b.pitch_diameter},
            {"contact_angle", b.contact_angle},
            {"diametral_clearance", b.diametral_clearance},
            {"bore", b.bore},
            {"outside_diameter", b.outside_diameter},
            {"width", b.width},
            {"source", b.source},
            {"kinematics_only", b.kinematics_only},
        };
        if (geometry::is_ball_bearing(b.type)) {
          entry["inner_groove_curvature"] = b.inner_groove_curvature;
          entry["outer_groove_curvature"] = b.outer_groove_curvature;
        } else {
          entry["element_length"] = b.element_length;
        }
        list.push_back(entry);
      }
      print_json({{"bearings", list}});
      return;
    }
    fmt::print("{:<28} {:<22} {:>3} {:>9} {:>9} {:>7}  {}\n", "name", "type", "Z", "D [mm]",
               "d_m [mm]", "α [°]", "bore x OD x width [mm]");
    for (const auto& b : catalogue.entries()) {
      const std::string envelope = b.bore > 0.0
                                       ? fmt::format("{:g} x {:g} x {:g}", b.bore * 1e3,
                                                     b.outside_diameter * 1e3, b.width * 1e3)
                                       : std::string("-");
      fmt::print("{:<28} {:<22} {:>3} {:>9.3f} {:>9.3f} {:>7.1f}  {}{}\n", b.name,
                 geometry::type_name(b.type), b.elements, b.element_diameter * 1e3,
                 b.pitch_diameter * 1e3, b.contact_angle * 180.0 / units::pi, envelope,
                 b.kinematics_only ? "  (kinematics only)" : "");
    }
    fmt::print(
        "\nNames match case-insensitively; `raceway catalogue --json` gives the sources.\n"
        "Kinematics-only entries give fault frequencies and diagnosis; `static`, `run` and "
        "`contact` need their curvatures.\n");
  });
}

}  // namespace raceway::app
