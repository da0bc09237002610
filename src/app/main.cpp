// raceway: rolling-element bearing analysis and vibration simulation.
#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "raceway/core/error.hpp"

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
  raceway::app::add_analyze_command(app);
  raceway::app::add_diagnose_command(app);
  raceway::app::add_report_command(app);
  raceway::app::add_sweep_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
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
