// Which bearing and shaft speed label the peaks of a Raceway results file: from the run's own
// configuration (stored in the file) and its recorded speed channels. Used by `raceway report`
// and by `raceway analyze` when no --bearing is given.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "raceway/geometry/bearing_geometry.hpp"
#include "raceway/io/results_file.hpp"
#include "raceway/kinematics/frequencies.hpp"

namespace raceway::analysis {

struct Labelling {
  geometry::BearingGeometry bearing;
  std::string connector;  ///< the bearing connector's name in the run
  kinematics::DefectFrequencies frequencies;
  double shaft_hz = 0.0;      ///< |ring speed| [Hz] of the spinning ring
  bool speed_varies = false;  ///< the speed channel varied by more than 0.1 % over the samples
};

/// The first bearing connector of the stored configuration (config_text, read with
/// config::bearing_connectors: the files it names need not exist here) whose inner (else outer)
/// body has a recorded `<body>.speed` channel; the ring speed is that channel's median over the
/// first n samples (a short run-up is labelled at the steady speed; speed_varies says it varied).
/// nullopt with the reason in why_not when no label is possible.
std::optional<Labelling> find_labelling(const io::ResultsData& data, std::size_t n,
                                        std::string& why_not);

}  // namespace raceway::analysis
