// Subcommands of the `raceway` executable. Each add_*_command registers one subcommand with its
// options and its callback. Callbacks throw raceway::InputError for bad input (exit code 2) and
// raceway::ComputeError when no correct answer can be computed (exit code 3); main() prints the
// message to stderr. Normal output goes to stdout: text for people, or JSON in SI with --json.
#pragma once

#include <CLI/CLI.hpp>

namespace raceway::app {

void add_catalogue_command(CLI::App& app);  // cmd_catalogue.cpp
void add_freq_command(CLI::App& app);       // cmd_freq.cpp
void add_contact_command(CLI::App& app);    // cmd_contact.cpp
void add_static_command(CLI::App& app);     // cmd_static.cpp
void add_curve_command(CLI::App& app);      // cmd_curve.cpp
void add_run_command(CLI::App& app);        // cmd_run.cpp
void add_analyze_command(CLI::App& app);    // cmd_analyze.cpp
void add_diagnose_command(CLI::App& app);   // cmd_diagnose.cpp
void add_modes_command(CLI::App& app);      // cmd_modes.cpp
void add_damper_command(CLI::App& app);     // cmd_damper.cpp
void add_report_command(CLI::App& app);     // cmd_report.cpp
void add_sweep_command(CLI::App& app);      // cmd_sweep.cpp

}  // namespace raceway::app
