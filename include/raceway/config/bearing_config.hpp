// The [bearing] table of a case file (config-internal: it reads through TableReader, which exposes
// toml++; outside config/ use catalogue.hpp).
//
// Keys (issue #2, docs/bearing.md): type, elements, element_diameter, pitch_diameter,
// contact_angle, inner_groove_curvature, outer_groove_curvature, element_length,
// diametral_clearance, bore, outside_diameter, width, catalogue, name, source, and a material
// sub-table (youngs_modulus, poissons_ratio, density). With `catalogue = "NAME"` the entry is
// the starting point and every other key overrides it.
#pragma once

#include "raceway/config/catalogue.hpp"
#include "raceway/config/table_reader.hpp"
#include "raceway/geometry/bearing_geometry.hpp"
#include "raceway/surface/surface_model.hpp"

namespace raceway::config {

/// Read and validate one bearing table. `root_material` is a top-level [material] table of the
/// same file, used when the bearing has no material of its own (nullptr when absent). With
/// `defects`, the table may also hold `load_line` and a `[[...defect]]` list (statics cases;
/// config/defect_config.hpp), read into *defects after the geometry has been checked.
geometry::BearingGeometry read_bearing(TableReader& bearing, const Catalogue& catalogue,
                                       TableReader* root_material = nullptr,
                                       surface::DefectSet* defects = nullptr);

/// InputError at `table` when the bearing is kinematics-only (no groove curvatures / roller
/// length): `static`, `run` and `contact` need the contact geometry, and the message says which
/// keys to add.
void require_contact_geometry(const geometry::BearingGeometry& bearing, const TableReader& table);

/// Read the [bearing] table (and [material]) of a case file's root table. Keys of the root
/// other than bearing/material are left for the caller (it calls root.finish()).
geometry::BearingGeometry read_bearing_from_case(TableReader& root, const Catalogue& catalogue,
                                                 surface::DefectSet* defects = nullptr);

}  // namespace raceway::config
