// Labelling from a results file; see include/raceway/analysis/results_labelling.hpp.
#include "raceway/analysis/results_labelling.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "raceway/config/case_summary.hpp"
#include "raceway/core/error.hpp"

namespace raceway::analysis {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

const std::vector<double>* find_channel(const io::ResultsData& data, const std::string& name) {
  for (std::size_t c = 0; c < data.channels.size(); ++c) {
    if (data.channels[c].name == name) return &data.values[c];
  }
  return nullptr;
}

}  // namespace

std::optional<Labelling> find_labelling(const io::ResultsData& data, std::size_t n,
                                        std::string& why_not) {
  const auto text = data.text_attributes.find("config_text");
  if (text == data.text_attributes.end() || text->second.empty()) {
    why_not = "the file holds no configuration (config_text)";
    return std::nullopt;
  }
  const auto path_it = data.text_attributes.find("config_path");
  const std::string origin = path_it != data.text_attributes.end() ? path_it->second : data.path;
  std::vector<config::BearingConnectorSummary> connectors;
  try {
    connectors = config::bearing_connectors(text->second, origin);
  } catch (const InputError& error) {
    why_not = fmt::format("the stored configuration cannot be read: {}", error.what());
    return std::nullopt;
  }
  if (connectors.empty()) {
    why_not = "the configuration has no [[connector]] of type \"bearing\"";
    return std::nullopt;
  }
  std::string reason = "no bearing connector with a spinning body";
  for (const auto& c : connectors) {
    const auto* inner_speed =
        c.inner_body.empty() ? nullptr : find_channel(data, c.inner_body + ".speed");
    const auto* outer_speed =
        c.outer_body.empty() ? nullptr : find_channel(data, c.outer_body + ".speed");
    if (inner_speed == nullptr && outer_speed == nullptr) {
      // With an [output] selection a spinning ring's speed may simply not have been recorded.
      const auto resolved = data.text_attributes.find("resolved_config");
      const auto output = resolved == data.text_attributes.end()
                              ? std::string::npos
                              : resolved->second.find("[output]");
      if (output != std::string::npos &&
          resolved->second.find("signals", output) != std::string::npos) {
        std::string bodies;
        for (const std::string& body : {c.inner_body, c.outer_body}) {
          if (body.empty() || body == "ground") continue;
          bodies += fmt::format("{}\"{}.speed\"", bodies.empty() ? "" : " or ", body);
        }
        reason = fmt::format(
            "the file does not record {} (the case's [output] signals leave it out); add it to "
            "label the fault families of bearing '{}'",
            bodies, c.name);
      }
      continue;
    }
    if (!c.bearing) {
      reason = fmt::format("the bearing of the stored configuration cannot be read: {}", c.error);
      continue;
    }
    const auto* speed = inner_speed != nullptr ? inner_speed : outer_speed;
    // The median speed: a short run-up to a steady speed is labelled at the steady speed (the
    // mean would sit between, and put the lines off by the ramp's share of the record).
    std::vector<double> sorted(speed->begin(), speed->begin() + static_cast<long>(n));
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(n / 2), sorted.end());
    const double hz = n > 0 ? sorted[n / 2] / kTwoPi : 0.0;
    if (!(std::abs(hz) > 0.0)) {
      reason = "the bearing's rings do not turn";
      continue;
    }
    Labelling l;
    l.bearing = *c.bearing;
    const auto [lo, hi] = std::minmax_element(speed->begin(), speed->begin() + n);
    l.speed_varies = (*hi - *lo) > 1e-3 * std::abs(hz * kTwoPi);
    l.connector = c.name;
    l.shaft_hz = std::abs(hz);
    l.frequencies = inner_speed != nullptr ? kinematics::defect_frequencies(l.bearing, hz)
                                           : kinematics::defect_frequencies(l.bearing, 0.0, hz);
    return l;
  }
  why_not = reason;
  return std::nullopt;
}

}  // namespace raceway::analysis
