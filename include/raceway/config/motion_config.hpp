// Prescribed motions of a case file: a body's [body.speed] table and the [excitation] table
// (base/shaker motion). Schema, units and defaults: docs/excitation.md. Config-internal (reads
// through TableReader, which exposes toml++).
//
// [body.speed]  type = "constant" | "ramp" | "table"
//   constant: speed
//   ramp:     start_speed (default 0), end_speed, ramp_time (> 0), start_time (default 0)
//   table:    time = [...], speed = [...] (≥ 2 points, time ≥ 0 strictly increasing)
// [excitation]  type = "sine" | "sweep" | "random" | "file", direction = "x" | "y" | "z"
//   sine:   frequency, amplitude, phase (default 0)
//   sweep:  start_frequency, stop_frequency, octaves_per_minute, amplitude,
//           sweep = "up" | "down" (default: from the order of start and stop; must agree)
//   random: psd_frequency = [...] (Hz), psd = [...] ((m/s^2)^2/Hz or "g^2/Hz"), seed (default 1),
//           rms (optional: scale the table to this RMS acceleration)
//   every type: fade_in (time ≥ 0, ≤ the run's duration; default 3/f_min): the C² start window
//           on the base displacement (model/base_excitation.hpp), "0 s" = steady motion from t = 0
//   file:   path (CSV, relative to the case file's directory), column (optional). Header
//           "time [s],acceleration [g]": units in brackets, SI when absent. The record is played
//           from t = 0 (its first sample time is subtracted) and must last ≥ the run duration.
//           Any other signal file (.mat, WAV/FLAC, UFF 58, headerless text) is read through
//           io::read_signal_file: column = the variable/field path or name (digits: a 1-based
//           column, channel or record; default the first), sample_rate and unit when the file
//           gives none (docs/measured_data.md).
//
// Every value is validated before any work; each error is an InputError naming the file, the
// line, the key, the value and what would be valid. Unknown keys and keys that do not apply to
// the chosen type are errors.
#pragma once

#include "raceway/config/case_config.hpp"
#include "raceway/config/table_reader.hpp"
#include "raceway/model/base_excitation.hpp"
#include "raceway/model/speed_profile.hpp"

namespace raceway::config {

/// Read a [body.speed] table (calls table.finish()); `input` (if given) receives it as read.
model::SpeedProfile read_speed_profile(TableReader& table, SpeedInput* input = nullptr);

/// A base excitation, the axis it acts along, and the table as read.
struct ExcitationSpec {
  model::BaseExcitation excitation;
  int axis;  ///< 0 = x, 1 = y, 2 = z
  ExcitationInput input;
};

/// Read an [excitation] table (calls table.finish()). `duration` [s] and `sample_rate` [Hz] of
/// the run (both > 0) are needed to synthesise random excitation and to check that a file covers
/// the run.
ExcitationSpec read_excitation(TableReader& table, double duration, double sample_rate);

}  // namespace raceway::config
