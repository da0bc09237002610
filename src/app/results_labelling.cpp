#include "results_labelling.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>

#include "raceway/config/bearing_config.hpp"

namespace raceway::app {
namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
}  // namespace

double channel_mean(const std::vector<double>& v, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += v[i];
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

std::optional<Labelling> find_labelling(const io::ResultsData& data, std::size_t n,
                                        std::string& why_not) {
  const auto text = data.text_attributes.find("config_text");
  if (text == data.text_attributes.end() || text->second.empty()) {
    why_not = "the file holds no configuration (config_text)";
    return std::nullopt;
  }
  const auto path_it = data.text_attributes.find("config_path");
  const std::string origin = path_it != data.text_attributes.end() ? path_it->second : data.path;
  toml::table root;
  try {
    root = toml::parse(text->second, origin);
  } catch (const toml::parse_error& error) {
    why_not = fmt::format("the stored configuration does not parse: {}", error.description());
    return std::nullopt;
  }
  const auto find_channel = [&](const std::string& name) -> const std::vector<double>* {
    for (std::size_t c = 0; c < data.channels.size(); ++c) {
      if (data.channels[c].name == name) return &data.values[c];
    }
    return nullptr;
  };
  const toml::array* connectors = root["connector"].as_array();
  if (connectors == nullptr) {
    why_not = "the configuration has no [[connector]]";
    return std::nullopt;
  }
  std::string reason = "no bearing connector with a spinning body";
  for (const auto& node : *connectors) {
    const toml::table* c = node.as_table();
    if (c == nullptr || c->get_as<std::string>("type") == nullptr ||
        **c->get_as<std::string>("type") != "bearing") {
      continue;
    }
    const toml::table* bearing_table = c->get_as<toml::table>("bearing");
    const toml::array* between = c->get_as<toml::array>("between");
    if (bearing_table == nullptr || between == nullptr || between->size() != 2) continue;
    const auto inner = between->get_as<std::string>(0);
    const auto outer = between->get_as<std::string>(1);
    if (inner == nullptr || outer == nullptr) continue;
    const auto* inner_speed = find_channel(**inner + ".speed");
    const auto* outer_speed = find_channel(**outer + ".speed");
    if (inner_speed == nullptr && outer_speed == nullptr) continue;
    Labelling l;
    try {
      config::TableReader reader(*bearing_table, origin, "connector.bearing");
      std::optional<config::TableReader> material;
      if (const toml::table* m = root.get_as<toml::table>("material")) {
        material.emplace(*m, origin, "material");
      }
      l.bearing = config::read_bearing(reader, config::Catalogue::builtin(),
                                       material ? &*material : nullptr);
    } catch (const std::exception& error) {
      reason =
          fmt::format("the bearing of the stored configuration cannot be read: {}", error.what());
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
    const auto [lo, hi] = std::minmax_element(speed->begin(), speed->begin() + n);
    l.speed_varies = (*hi - *lo) > 1e-3 * std::abs(hz * kTwoPi);
    if (const auto* name = c->get_as<std::string>("name")) l.connector = **name;
    l.shaft_hz = std::abs(hz);
    l.frequencies = inner_speed != nullptr ? kinematics::defect_frequencies(l.bearing, hz)
                                           : kinematics::defect_frequencies(l.bearing, 0.0, hz);
    return l;
  }
  why_not = reason;
  return std::nullopt;
}

}  // namespace raceway::app
