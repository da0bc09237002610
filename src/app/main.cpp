// raceway: rolling-element bearing analysis and vibration simulation.
#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "raceway/core/error.hpp"

namespace {

// An option given with an empty value (`--duration ""`) is an error, not the option left out
// (issue 17 finding 17): every option that takes a value gets this check.
void refuse_empty_values(CLI::App& app) {
  const CLI::Validator non_empty(
      [](std::string& value) {
        return value.empty() ? std::string("an empty value (leave the option out instead)")
                             : std::string();
      },
      "", "NON_EMPTY");
  for (CLI::App* command : app.get_subcommands({})) {
    for (CLI::Option* option : command->get_options()) {
      if (option->get_type_size_max() > 0) option->check(non_empty);
    }
  }
}

}  // namespace

// Exit codes (docs/exit_codes.md): 0 success (and --help, --version), 2 bad input (CLI parse
// errors included), 3 no correct answer, 4 internal or I/O error.
int main(int argc, char** argv) {
  CLI::App app{
      "Raceway: rolling-element bearing analysis and vibration simulation.\n"
      "Values take units (\"7.94 mm\", \"1797 rpm\"); a bare number is SI."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "raceway 0.1.0");
  raceway::app::add_catalogue_command(app);
  raceway::app::add_freq_command(app);
  raceway::app::add_contact_command(app);
  raceway::app::add_static_command(app);
  raceway::app::add_curve_command(app);
  raceway::app::add_run_command(app);
  raceway::app::add_modes_command(app);
  raceway::app::add_damper_command(app);
  raceway::app::add_analyze_command(app);
  raceway::app::add_diagnose_command(app);
  raceway::app::add_report_command(app);
  raceway::app::add_sweep_command(app);
  refuse_empty_values(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // CLI11 prints the message (or the help) and has its own codes 105-114: one contract here.
    return app.exit(error) == 0 ? 0 : 2;
  } catch (const raceway::InputError& error) {
    fmt::print(stderr, "raceway: error: {}\n", error.what());
    return 2;
  } catch (const raceway::ComputeError& error) {
    fmt::print(stderr, "raceway: cannot compute: {}\n", error.what());
    return 3;
  } catch (const std::exception& error) {
    fmt::print(stderr, "raceway: internal error: {}\n", error.what());
    return 4;
  }
  return 0;
}
