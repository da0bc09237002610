// Reading a statics case file (`raceway static`, `raceway curve`): the bearing or bearing set, the
// [load] / [displacement] conditions and [analysis] options, all validated before any
// computation. Keys, units and defaults: docs/statics.md.
#pragma once

#include <string>

#include "raceway/statics/bearing_set.hpp"

namespace raceway::config {

struct StaticCase {
  std::string file;
  statics::BearingSetSpec spec;   ///< single bearing or pair, with model options
  statics::LoadCase load_case;    ///< from [load] and [displacement]
  bool has_load = false;          ///< a [load] table was given
  bool has_displacement = false;  ///< a [displacement] table was given
  bool all_held = false;          ///< every DOF given in [displacement]: a forward evaluation
};

/// Read and validate a case. `need_conditions`: the case must give [load] or [displacement]
/// (static); curve does not need them. Throws InputError naming file, line, key, value, valid.
StaticCase read_static_case(const std::string& path, bool need_conditions);

/// Compile the set, turning a physically impossible request into an InputError / ComputeError.
statics::BearingSetModel compile_static_case(const StaticCase& c);

}  // namespace raceway::config
