// Named lines from a file's scalars; see include/raceway/analysis/stored_frequencies.hpp.
#include "raceway/analysis/stored_frequencies.hpp"

#include <fmt/core.h>

#include <string>

namespace raceway::analysis {

std::optional<double> shaft_speed_from_file(const io::SampledSignal& signal) {
  std::optional<double> found;
  for (const auto& [key, value] : signal.scalars) {
    if (key.size() >= 3 && key.ends_with("RPM")) {
      if (found) return std::nullopt;  // ambiguous
      found = value / 60.0;
    }
  }
  return found;
}

std::vector<signal::NamedFrequency> natural_frequencies_from_file(const io::SampledSignal& signal) {
  std::vector<signal::NamedFrequency> named;
  const auto count = signal.scalars.find("natural_frequency_count");
  if (count == signal.scalars.end() || !(count->second >= 1.0)) return named;
  for (int k = 1; k <= static_cast<int>(count->second); ++k) {
    const auto f = signal.scalars.find(fmt::format("natural_frequency_{}", k));
    if (f != signal.scalars.end()) {
      named.push_back({signal::natural_frequency_name(k), f->second, signal::LineFamily::natural});
    }
  }
  return named;
}

std::vector<signal::NamedFrequency> wave_passage_from_file(const io::SampledSignal& signal) {
  std::vector<signal::NamedFrequency> named;
  const std::string prefix = "wave_passage.";
  for (const auto& [key, value] : signal.scalars) {
    if (key.rfind(prefix, 0) != 0) continue;
    const auto last = key.rfind('.');
    const auto before = key.rfind('.', last - 1);
    if (last == std::string::npos || before == std::string::npos || before < prefix.size())
      continue;
    const std::string surface = key.substr(before + 1, last - before - 1);
    const char tag = surface == "outer_race" ? 'o' : surface == "inner_race" ? 'i' : 'e';
    const std::string name = fmt::format("WPF_{}(N={})", tag, key.substr(last + 1));
    bool seen = false;  // two bearings with the same waviness give one label
    for (const auto& n : named) seen = seen || (n.name == name && n.frequency == value);
    if (!seen) named.push_back({name, value, signal::LineFamily::wave_passage});
  }
  return named;
}

}  // namespace raceway::analysis
