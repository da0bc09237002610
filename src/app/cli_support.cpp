#include "cli_support.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "raceway/analysis/stored_frequencies.hpp"
#include "raceway/config/catalogue.hpp"
#include "raceway/core/error.hpp"

namespace raceway::app {

double parse_option_quantity(const std::string& text, units::Dimension dimension,
                             const std::string& option_name) {
  try {
    return units::parse_quantity(text, dimension);
  } catch (const std::invalid_argument& error) {
    throw InputError({"<command line>", 0}, option_name, "\"" + text + "\"", error.what());
  }
}

analysis::BearingAtSpeed named_bearing_at_speed(const std::string& bearing,
                                                const std::string& speed,
                                                const io::SampledSignal& input) {
  analysis::BearingAtSpeed b{config::resolve_bearing(bearing), 0.0};
  if (!speed.empty()) {
    b.shaft_hz = parse_option_quantity(speed, units::Dimension::angular_speed, "--speed") /
                 (2.0 * units::pi);
  } else if (const auto from_file = analysis::shaft_speed_from_file(input)) {
    b.shaft_hz = *from_file;
  } else {
    throw InputError(command_line, "--speed", "", "no shaft speed given and none in the file",
                     "--speed with a unit, e.g. \"1797 rpm\", or a file with one *RPM variable");
  }
  if (!(b.shaft_hz > 0.0) || !std::isfinite(b.shaft_hz)) {
    throw InputError(command_line, "--speed", "\"" + speed + "\"", "not a positive speed",
                     "a finite shaft speed > 0, e.g. \"1797 rpm\"");
  }
  return b;
}

void print_json(const nlohmann::json& value) {
  const std::string text = value.dump(2);
  std::fputs(text.c_str(), stdout);
  std::fputc('\n', stdout);
}

}  // namespace raceway::app
