// Helpers shared by the subcommands: command-line quantities with units, JSON output.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "raceway/core/error.hpp"
#include "raceway/core/units.hpp"

namespace raceway::app {

/// Where an InputError about a command-line option points.
inline const SourceLocation command_line{"<command line>", 0};

/// Parse an option value such as "1797 rpm" into SI; InputError naming the option otherwise.
double parse_option_quantity(const std::string& text, units::Dimension dimension,
                             const std::string& option_name);

/// Print JSON to stdout, indented, with a trailing newline.
void print_json(const nlohmann::json& value);

}  // namespace raceway::app
