// `raceway modes CASE.toml [--json]`: linearised natural frequencies and mode shapes of a case
// at its static equilibrium (model/modes.hpp): undamped modes with the DOF that dominates each,
// and the damped (state-space) modes with their damping ratios.
#include <fmt/core.h>

#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "raceway/config/case_config.hpp"
#include "raceway/core/error.hpp"
#include "raceway/model/equilibrium.hpp"
#include "raceway/model/modes.hpp"
#include "raceway/signal/peaks.hpp"

namespace raceway::app {

void add_modes_command(CLI::App& app) {
  struct Options {
    std::string case_file;
    bool json = false;
  };
  static Options o;
  auto* cmd = app.add_subcommand(
      "modes",
      "Natural frequencies and mode shapes of a case, linearised at its static equilibrium");
  cmd->add_option("CASE", o.case_file, "Case file (TOML), see docs/case_file.md")->required();
  cmd->add_flag("--json", o.json, "Print JSON (Hz, SI shapes)");
  cmd->callback([] {
    const config::Case c = config::read_case(o.case_file);
    const model::System& system = c.system;
    if (system.state_size() == 0) {
      throw InputError({o.case_file, 0}, "body", "", "the case has no free degree of freedom",
                       "a rigid [[body]] with dofs = [\"x\", ...]");
    }
    model::SystemData data = model::make_data(system);
    const auto eq = model::static_equilibrium(system, data);
    const model::ModalAnalysis modal = model::modal_analysis(system, data, eq.displacement);
    const int n = system.dof_count;
    // A zero root is a direction with no stiffness at the equilibrium (e.g. Z = 3 balls at a
    // light load leave a direction unloaded; a pure Maxwell support holds no static load): its
    // "frequency" 0 is not a natural frequency, and the user must be told, not given f_n 0.
    std::vector<std::string> warnings;
    for (size_t k = 0; k < modal.modes.size(); ++k) {
      if (modal.modes[k].eigenvalue != 0.0) continue;
      warnings.push_back(fmt::format(
          "{}: no stiffness along {} at the static equilibrium (a zero root, not a natural "
          "frequency): nothing supports that direction there, e.g. no rolling element is "
          "loaded along it or its support relaxes",
          signal::natural_frequency_name(static_cast<int>(k) + 1),
          model::dof_label(system, modal.modes[k].dominant_dof)));
    }

    if (o.json) {
      nlohmann::json modes = nlohmann::json::array();
      for (size_t k = 0; k < modal.modes.size(); ++k) {
        const model::Mode& m = modal.modes[k];
        nlohmann::json shape = nlohmann::json::object();
        for (int i = 0; i < n; ++i) shape[model::dof_label(system, i)] = m.shape[i];
        modes.push_back({{"index", k + 1},
                         {"name", signal::natural_frequency_name(static_cast<int>(k) + 1)},
                         {"frequency", m.frequency},
                         {"eigenvalue", m.eigenvalue},
                         {"dominant_dof", model::dof_label(system, m.dominant_dof)},
                         {"dominant_share", m.dominant_share},
                         {"no_stiffness", m.eigenvalue == 0.0},
                         {"shape", shape}});
      }
      nlohmann::json damped = nlohmann::json::array();
      for (const auto& d : modal.damped) {
        damped.push_back(
            {{"frequency", d.frequency},
             {"undamped_frequency", d.undamped_frequency},
             {"damping_ratio", d.damping_ratio},
             {"eigenvalue", {{"real", d.eigenvalue.real()}, {"imag", d.eigenvalue.imag()}}},
             {"dominant_dof", model::dof_label(system, d.dominant_dof)},
             {"dominant_share", d.dominant_share}});
      }
      nlohmann::json equilibrium = nlohmann::json::object();
      for (int i = 0; i < n; ++i) equilibrium[model::dof_label(system, i)] = eq.displacement[i];
      nlohmann::json stiffness = nlohmann::json::array();
      for (int i = 0; i < n; ++i) {
        nlohmann::json row = nlohmann::json::array();
        for (int j = 0; j < n; ++j) row.push_back(modal.stiffness(i, j));
        stiffness.push_back(row);
      }
      print_json({{"case", o.case_file},
                  {"dofs", n},
                  {"equilibrium", equilibrium},
                  {"equilibrium_iterations", eq.iterations},
                  {"equilibrium_residual", eq.residual},
                  {"stiffness", stiffness},
                  {"stiffness_asymmetry", modal.stiffness_asymmetry},
                  {"modes", modes},
                  {"damped_modes", damped},
                  {"connector_states", system.first_order_count},
                  {"real_roots", modal.real_roots},
                  {"warnings", warnings}});
      return;
    }
    fmt::print("{}: {} DOFs, linearised at the static equilibrium ({} iterations)\n", o.case_file,
               n, eq.iterations);
    fmt::print("stiffness asymmetry max|K - K^T| / max|K| = {:.3g} (symmetric part used)\n\n",
               modal.stiffness_asymmetry);
    fmt::print("{:<6} {:>14}  {:<24} {:>7}\n", "mode", "frequency [Hz]", "dominant DOF", "share");
    for (size_t k = 0; k < modal.modes.size(); ++k) {
      const model::Mode& m = modal.modes[k];
      fmt::print("{:<6} {:>14.6g}  {:<24} {:>6.1f}%\n",
                 signal::natural_frequency_name(static_cast<int>(k) + 1), m.frequency,
                 model::dof_label(system, m.dominant_dof), 100.0 * m.dominant_share);
    }
    for (const std::string& w : warnings) fmt::print("warning: {}\n", w);
    if (!modal.damped.empty()) {
      fmt::print("\ndamped (state-space, with damping and gyroscopic terms):\n");
      fmt::print("{:>14} {:>14} {:>10}  {:<24}\n", "f_d [Hz]", "|lambda|/2pi", "zeta",
                 "dominant DOF");
      for (const auto& d : modal.damped) {
        fmt::print("{:>14.6g} {:>14.6g} {:>10.4g}  {:<24}\n", d.frequency, d.undamped_frequency,
                   d.damping_ratio, model::dof_label(system, d.dominant_dof));
      }
    }
    if (system.first_order_count > 0) {
      // With connector states the undamped table sees them relaxed; the state-space roots are
      // the answer, and the real ones are their relaxations (a stuck Dahl bristle adds a root
      // 0: any held friction force below F_c is an equilibrium).
      fmt::print(
          "\n{} connector state(s) (Maxwell strokes, elastomer nodes, friction bristles): the "
          "undamped table "
          "treats them as relaxed; the damped roots above include them (friction as stuck)."
          "\nreal roots [1/s]:",
          system.first_order_count);
      for (double r : modal.real_roots) fmt::print(" {:.6g}", r);
      fmt::print("\n");
    }
  });
}

}  // namespace raceway::app
