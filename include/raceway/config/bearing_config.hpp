// The [bearing] table of a case file, the shipped bearing catalogue, and how the CLI resolves
// "a catalogue name or a TOML file" to a validated bearing.
//
// Keys (issue #2, docs/bearing.md): type, elements, element_diameter, pitch_diameter,
// contact_angle, inner_groove_curvature, outer_groove_curvature, element_length,
// diametral_clearance, bore, outside_diameter, width, catalogue, name, source, and a material
// sub-table (youngs_modulus, poissons_ratio, density). With `catalogue = "NAME"` the entry is
// the starting point and every other key overrides it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "raceway/config/table_reader.hpp"
#include "raceway/geometry/bearing_geometry.hpp"
#include "raceway/surface/surface_model.hpp"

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

/// Read and validate one bearing table. `root_material` is a top-level [material] table of the
/// same file, used when the bearing has no material of its own (nullptr when absent). With
/// `defects`, the table may also hold `load_line` and a `[[...defect]]` list (statics cases;
/// config/defect_config.hpp), read into *defects after the geometry has been checked.
geometry::BearingGeometry read_bearing(TableReader& bearing, const Catalogue& catalogue,
                                       TableReader* root_material = nullptr,
                                       surface::DefectSet* defects = nullptr);

/// Read the [bearing] table (and [material]) of a case file's root table. Keys of the root
/// other than bearing/material are left for the caller (it calls root.finish()).
geometry::BearingGeometry read_bearing_from_case(TableReader& root, const Catalogue& catalogue,
                                                 surface::DefectSet* defects = nullptr);

/// A catalogue name, or the path of a TOML file with a [bearing] table (ends in .toml or exists).
/// Throws InputError naming `option` (e.g. "BEARING") when neither.
geometry::BearingGeometry resolve_bearing(std::string_view name_or_path,
                                          const Catalogue& catalogue = Catalogue::builtin());

}  // namespace raceway::config
