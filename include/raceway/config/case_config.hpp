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

#include "raceway/core/error.hpp"
#include "raceway/io/results_file.hpp"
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

/// A [body.speed] table as read, in SI with its defaults. The profile keeps only its knots (a ramp
/// starting at t₀ > 0 keeps t₀ + ramp_time, not ramp_time), so resolved_config writes this.
struct SpeedInput {
  std::string type;                 ///< "constant", "ramp" or "table"
  double speed = 0.0;               ///< constant [rad/s]
  double start_speed = 0.0;         ///< ramp [rad/s]
  double end_speed = 0.0;           ///< ramp [rad/s]
  double ramp_time = 0.0;           ///< ramp [s]
  double start_time = 0.0;          ///< ramp [s]
  std::vector<double> time;         ///< table [s]
  std::vector<double> table_speed;  ///< table [rad/s]
};

/// An [excitation] table as read, in SI with its defaults. The model keeps what the run needs
/// (ω rather than f, the synthesised random motion rather than its table), so resolved_config
/// writes this.
struct ExcitationInput {
  std::string type;              ///< "sine", "sweep", "random", "file"; "" = no excitation
  std::string direction;         ///< "x", "y" or "z"
  double frequency = 0.0;        ///< sine [Hz]
  double amplitude = 0.0;        ///< sine, sweep [m/s^2]
  double phase = 0.0;            ///< sine [rad]
  double start_frequency = 0.0;  ///< sweep [Hz]
  double stop_frequency = 0.0;   ///< sweep [Hz]
  double octaves_per_minute = 0.0;
  std::string sweep;                  ///< sweep: "up" or "down"
  std::vector<double> psd_frequency;  ///< random [Hz]
  std::vector<double> psd;            ///< random [(m/s^2)^2/Hz], scaled to `rms` when given
  long long seed = 1;                 ///< random
  std::string path;                   ///< file: the record, as an absolute path
  std::string column;                 ///< file: "" = the only column besides time
  double fade_in = 0.0;               ///< start window [s] as applied (default 3/f_min)
};

/// The [output] table: which channels a run writes and how (docs/case_file.md "Output").
struct OutputSettings {
  /// Channel names or glob patterns (fnmatch: *, ?, [...]); empty = every channel. Checked
  /// against the run's channels by run::CaseRun (a pattern that matches nothing is an error).
  std::vector<std::string> signals;
  SourceLocation signals_location;  ///< where `signals` was written, for those errors
  io::SignalStorage storage;        ///< precision ("float64" | "float32") and compression
};

struct Case {
  std::string path;         ///< the case file as given
  std::string config_text;  ///< its text (stored in the results)
  model::System system;
  SimulationSettings simulation;
  OutputSettings output;
  /// Per state DOF: displacement and velocity added to the initial state (a release test).
  std::vector<double> initial_offset;    ///< (n)
  std::vector<double> initial_velocity;  ///< (n)
  /// What the model cannot tell back exactly, for resolved_config.
  std::vector<SpeedInput> speed_inputs;  ///< one per system.speed_profiles
  ExcitationInput excitation_input;      ///< type "" when the case has no [excitation]
};

/// Command-line overrides of [simulation] values (nullopt = keep the file's).
struct CaseOverrides {
  std::optional<double> duration;
  std::optional<double> sample_rate;
};

Case read_case(const std::string& path, const CaseOverrides& overrides = {});

/// Every file a case reads: the case file itself (its path as given) and a measured excitation
/// record. Outputs must not overwrite any of them (io::check_output_path).
std::vector<std::string> input_files(const Case& c);

/// The case as Raceway understood it, as a case file in SI units: defaults filled in, catalogue
/// bearings written out with their source, preloads as the axial offsets they resolve to, random
/// waviness as its drawn orders and phases, measured records by absolute path. Stored in every
/// results file next to the text the user wrote. It reads back (read_case_text) as the same
/// System and settings, so a run of it records bit-identical channels, and resolved_config of
/// that case is this text again.
std::string resolved_config(const Case& c);

/// Same from text in memory (tests); `origin` names it in messages, and relative file paths in
/// the case (an excitation file) resolve against its directory.
Case read_case_text(const std::string& text, const std::string& origin,
                    const CaseOverrides& overrides = {});

}  // namespace raceway::config
