// Frequencies a signal file states about itself, as named lines for the peak labels: the shaft
// speed of a measured record (CWRU: the scalar X105RPM), and the natural and wave-passage
// frequencies a `raceway run` stores as root attributes (docs/results.md).
#pragma once

#include <optional>
#include <vector>

#include "raceway/io/signal_input.hpp"
#include "raceway/signal/peaks.hpp"

namespace raceway::analysis {

/// The shaft speed [Hz] from the file's one scalar whose name ends in "RPM"; nullopt when there
/// is none or more than one (ambiguous).
std::optional<double> shaft_speed_from_file(const io::SampledSignal& signal);

/// The natural frequencies a run stored (natural_frequency_count, natural_frequency_<k> [Hz]) as
/// f_n1, f_n2, … of family `natural`; empty for other files.
std::vector<signal::NamedFrequency> natural_frequencies_from_file(const io::SampledSignal& signal);

/// The wave passage frequencies a run stored for waviness (wave_passage.<bearing>.<surface>.<N>
/// [Hz]) as "WPF_o(N=9)", "WPF_i(N=7)", "WPF_e(N=4)" (outer race, inner race, element) of family
/// `wave_passage`; the same line of two bearings is listed once.
std::vector<signal::NamedFrequency> wave_passage_from_file(const io::SampledSignal& signal);

}  // namespace raceway::analysis
