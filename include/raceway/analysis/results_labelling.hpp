// Which bearing and shaft speed label the peaks of a Raceway results file: from the run's own
// configuration (stored in the file) and its recorded speed channels. Used by `raceway report`
// and by `raceway analyze` when no --bearing is given.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "raceway/geometry/bearing_geometry.hpp"
#include "raceway/io/results_file.hpp"
#include "raceway/kinematics/frequencies.hpp"

namespace raceway::app {

struct Labelling {
  geometry::BearingGeometry bearing;
  std::string connector;
  kinematics::DefectFrequencies frequencies;
  double shaft_hz = 0.0;
  bool speed_varies = false;
};

/// Mean of the first n values.
double channel_mean(const std::vector<double>& v, std::size_t n);

/// The first bearing connector of the stored configuration whose inner (else outer) body has a
/// recorded `<body>.speed` channel; the ring speed is that channel's median over the first n
/// samples (a short run-up is labelled at the steady speed; speed_varies says it varied). nullopt
/// with the reason in why_not when no label is possible.
std::optional<Labelling> find_labelling(const io::ResultsData& data, std::size_t n,
                                        std::string& why_not);

}  // namespace raceway::app
