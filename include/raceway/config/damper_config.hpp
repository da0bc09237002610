// Elastomer dampers (thesis ch. 5 and 7; docs/dampers.md): the shipped table of the thesis'
// single-Voigt fits (data/elastomers.toml, compiled into the library), the reader of the
// viscoelastic constants shared by the `elastomer` connector and `raceway damper` files, and the
// damper file itself.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "raceway/model/system.hpp"

namespace raceway::config {

/// One entry of data/elastomers.toml: a standard-linear-solid fit of a damper.
struct DamperMaterial {
  std::string name;
  std::string source;      ///< where the numbers come from (figure, how read)
  std::string damper;      ///< what was fitted (geometry)
  double k0 = 0.0;         ///< [N/m]
  double k1 = 0.0;         ///< [N/m]
  double c1 = 0.0;         ///< [N s/m]
  double data_from = 0.0;  ///< frequency range of the fitted data [Hz]
  double data_to = 0.0;
};

/// The shipped table.
const std::vector<DamperMaterial>& damper_materials();

/// Lookup ignoring case, spaces, '-' and '_'; nullptr when absent.
const DamperMaterial* find_damper_material(std::string_view name);

/// `raceway damper DAMPER.toml`: a [damper] table with the keys of read_elastomer_constants
/// (one DOF), and an optional [frequency] table: from, to (default 10 Hz, 10 kHz), points
/// (default 31, log-spaced).
struct DamperFile {
  model::ViscoelasticElement element;  ///< along x (DOF 0)
  std::string material;                ///< table entry used, "" for explicit constants
  double from = 10.0;                  ///< [Hz]
  double to = 10000.0;                 ///< [Hz]
  int points = 31;
};

DamperFile read_damper_file(const std::string& path);

}  // namespace raceway::config
