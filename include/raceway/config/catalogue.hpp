// The shipped bearing catalogue, and how the CLI resolves "a catalogue name or a TOML file" to a
// validated bearing (docs/bearing.md). Implemented in src/config/bearing_config.cpp with the
// [bearing] table reader.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "raceway/geometry/bearing_geometry.hpp"

namespace raceway::config {

/// A list of named bearings (the shipped data/catalogue.toml, compiled into the library).
class Catalogue {
 public:
  explicit Catalogue(std::vector<geometry::BearingGeometry> entries);

  /// The catalogue shipped with Raceway.
  static const Catalogue& builtin();
  /// Parse a catalogue TOML text: an array of [[bearing]] tables, each with `name` and `source`.
  static Catalogue parse(std::string_view text, const std::string& origin);

  /// Case-insensitive lookup; nullptr when absent.
  const geometry::BearingGeometry* find(std::string_view name) const;
  /// The nearest name, for "did you mean" messages ("" when nothing is close).
  std::string suggest(std::string_view name) const;
  const std::vector<geometry::BearingGeometry>& entries() const { return entries_; }

 private:
  std::vector<geometry::BearingGeometry> entries_;
};

/// A catalogue name, or the path of a TOML file with a [bearing] table (ends in .toml or exists).
/// Throws InputError naming `option` (e.g. "BEARING") when neither.
geometry::BearingGeometry resolve_bearing(std::string_view name_or_path,
                                          const Catalogue& catalogue = Catalogue::builtin());

}  // namespace raceway::config
