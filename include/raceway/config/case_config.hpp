// A dynamics case file (`raceway run CASE.toml`): [simulation], [[body]], [[connector]],
// [[load]], [excitation] → a compiled model::System plus run settings. Schema with every key,
// unit and default: docs/case_file.md.
//
// Everything is validated before any computation; each error names the file, line, key, value
// and what would be valid (config::TableReader).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "raceway/model/system.hpp"
#include "raceway/solver/integrator.hpp"

namespace raceway::config {

enum class InitialState {
  equilibrium,  ///< static equilibrium under gravity, preload and constant loads (default)
  rest,         ///< all displacements zero
};

struct SimulationSettings {
  double duration = 0.0;     ///< [s]
  double sample_rate = 0.0;  ///< output rate [Hz]
  solver::Options solver;
  InitialState initial_state = InitialState::equilibrium;
};

struct Case {
  std::string path;         ///< the case file as given
  std::string config_text;  ///< its text (stored in the results)
  model::System system;
  SimulationSettings simulation;
  /// Per state DOF: displacement and velocity added to the initial state (a release test).
  std::vector<double> initial_offset;    ///< (n)
  std::vector<double> initial_velocity;  ///< (n)
};

/// Command-line overrides of [simulation] values (nullopt = keep the file's).
struct CaseOverrides {
  std::optional<double> duration;
  std::optional<double> sample_rate;
};

Case read_case(const std::string& path, const CaseOverrides& overrides = {});

/// The case as Raceway understood it, as TOML in SI units: defaults filled in, catalogue
/// bearings written out with their source, preload offsets resolved. Stored in every results
/// file next to the text the user wrote, so a result can be reproduced without the catalogue.
std::string resolved_config(const Case& c);

/// Same from text in memory (tests); `origin` names it in messages, and relative file paths in
/// the case (an excitation file) resolve against its directory.
Case read_case_text(const std::string& text, const std::string& origin,
                    const CaseOverrides& overrides = {});

}  // namespace raceway::config
