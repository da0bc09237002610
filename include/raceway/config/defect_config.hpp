// Reading a bearing's defects from a case file: an array of tables `[[connector.defect]]`
// (dynamics) or `[[bearing.defect]]` (statics), each with a `type`:
//   waviness         surface, orders, amplitudes, phases?, elements?
//   random_waviness  surface, min_order, max_order, spectrum_orders, spectrum_amplitudes, seed,
//                    elements?   (amplitudes log-log interpolated over the orders, phases random)
//   off_sized        elements, diameter_deviation | diameter_deviations
//   misalignment     ring ("inner" | "outer"), angle, axis?
//   pit              surface, shape, width, depth, wall_angle?, profile_positions?,
//                    profile_depths?, location, element?, axial_position?, axial_extent?
// Schema with units and defaults: docs/defects.md. Everything is checked here, before any work,
// with the file, line, key, value and what is valid. Config-internal (exposes toml++ types).
#pragma once

#include <toml++/toml.h>

#include "raceway/config/table_reader.hpp"
#include "raceway/geometry/bearing_geometry.hpp"
#include "raceway/surface/surface_model.hpp"

namespace raceway::config {

/// The `defect` list of `owner` (absent = no defects). `load_line` [rad] is the azimuth outer
/// race pit locations are measured from (the owner's `load_line` key, read by the caller).
surface::DefectSet read_defects(TableReader& owner, const geometry::BearingGeometry& geometry,
                                double load_line);

/// The defects as a TOML array of tables in SI, random waviness written out as explicit orders
/// and phases and pit locations as absolute azimuths (load_line 0), so that reading it back gives
/// the same DefectSet. For the resolved configuration stored in results.
toml::array defects_to_toml(const surface::DefectSet& defects);

}  // namespace raceway::config
