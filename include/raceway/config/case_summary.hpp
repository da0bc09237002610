// What a case text says about its parts, read without building the System: the labeller of a
// results file needs the bearing connectors of the configuration stored in the file, and the
// files that configuration names (an excitation table, a measured signal) may not exist where
// the results are analysed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "raceway/geometry/bearing_geometry.hpp"

namespace raceway::config {

/// One `[[connector]]` of `type = "bearing"`, in the case's order.
struct BearingConnectorSummary {
  std::string name;        ///< as the run names it: `name`, else "bearing_<k>" (k-th bearing)
  std::string inner_body;  ///< between[0], "" when `between` is not two body names
  std::string outer_body;  ///< between[1]
  /// The [connector.bearing] table read as a run reads it (catalogue names work); nullopt when
  /// it cannot be read.
  std::optional<geometry::BearingGeometry> bearing;
  std::string error;  ///< why `bearing` or the bodies are absent ("" when both are there)
};

/// The bearing connectors of a case text (e.g. the `config_text` a results file stores); `origin`
/// names the text in messages. A connector whose bearing cannot be read is listed with the
/// InputError message in `error`, so that one bad connector does not hide the others. Throws
/// InputError when the text is not TOML or `connector` is not an array of tables.
std::vector<BearingConnectorSummary> bearing_connectors(const std::string& case_text,
                                                        const std::string& origin);

}  // namespace raceway::config
