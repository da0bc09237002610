// Elastomer dampers: the shipped table of the thesis' fits, the reader of an elastomer's
// viscoelastic constants (connector and damper file), and `raceway damper` files.
#include "raceway/config/damper_config.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "elastomer_constants.hpp"
#include "raceway/config/closest_match.hpp"
#include "raceway/core/error.hpp"

namespace raceway::config {

extern const std::string_view elastomers_text;

namespace {

using units::Dimension;

// "Viton 90", "viton-90" and "VITON_90" are one name.
std::string damper_key(std::string_view s) {
  std::string key;
  for (char c : s) {
    if (c == ' ' || c == '-' || c == '_') continue;
    key.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return key;
}

std::vector<DamperMaterial> parse_materials() {
  const toml::table root = parse_toml_text(elastomers_text, "<elastomers>");
  TableReader reader(root, "<elastomers>", "");
  std::vector<DamperMaterial> materials;
  for (TableReader& t : reader.table_list("damper")) {
    DamperMaterial m;
    m.name = t.string("name");
    m.source = t.string("source");
    m.damper = t.string("damper");
    m.k0 = t.quantity("k0", Dimension::stiffness);
    m.k1 = t.quantity("k1", Dimension::stiffness);
    m.c1 = t.quantity("c1", Dimension::damping);
    m.data_from = t.quantity("data_from", Dimension::frequency);
    m.data_to = t.quantity("data_to", Dimension::frequency);
    t.finish();
    materials.push_back(std::move(m));
  }
  reader.finish();
  return materials;
}

// One standard-linear-solid branch (thesis ch. 7): k0 (K0 > 0, the series spring), k1 (K1 ≥ 0,
// parallel to the dashpot), c1 (> 0), applied to every DOF of the element.
model::StandardSolidBranch read_standard_solid(TableReader& t, const std::vector<int>& dofs) {
  const char* valid =
      "the standard linear solid K*(w) = K0 (K1 + i w c1)/(K0 + K1 + i w c1) of thesis ch. 7 needs "
      "k0 > 0 (the series spring), k1 >= 0 (parallel to the dashpot) and c1 > 0";
  for (const char* key : {"k0", "c1"}) {
    if (!t.has(key)) t.fail(key, "required key is missing", valid);
  }
  const double k0 = t.quantity("k0", Dimension::stiffness);
  if (!(k0 > 0.0)) t.fail("k0", "must be positive", valid);
  const double k1 = t.quantity_or("k1", Dimension::stiffness, 0.0);
  if (!(k1 >= 0.0)) t.fail("k1", "must not be negative", valid);
  const double c1 = t.quantity("c1", Dimension::damping);
  if (!(c1 > 0.0)) {
    t.fail("c1", c1 < 0.0 ? "must not be negative" : "c1 = 0 has no relaxation (a plain spring)",
           std::string(valid) + "; without a dashpot use stiffness = K0 K1/(K0 + K1)");
  }
  model::StandardSolidBranch br;
  for (int dof : dofs) {
    br.series_stiffness[dof] = k0;
    br.parallel_stiffness[dof] = k1;
    br.damping[dof] = c1;
  }
  return br;
}

double non_negative(TableReader& t, std::string_view key, Dimension d) {
  const double v = t.quantity_or(key, d, 0.0);
  if (!(v >= 0.0)) {
    t.fail(key, "must not be negative",
           std::string("a ") + std::string(units::dimension_name(d)) + " >= 0");
  }
  return v;
}

}  // namespace

const std::vector<DamperMaterial>& damper_materials() {
  static const std::vector<DamperMaterial> materials = parse_materials();
  return materials;
}

const DamperMaterial* find_damper_material(std::string_view name) {
  const std::string key = damper_key(name);
  for (const DamperMaterial& m : damper_materials()) {
    if (damper_key(m.name) == key) return &m;
  }
  return nullptr;
}

void read_elastomer_constants(TableReader& t, const std::vector<int>& dofs,
                              model::ViscoelasticElement& e) {
  const double k = non_negative(t, "stiffness", Dimension::stiffness);
  const double c = non_negative(t, "damping", Dimension::damping);
  const double p = t.quantity_or("preload", Dimension::force, 0.0);
  if (const auto material = t.optional_string("material")) {
    for (const char* key : {"k0", "k1", "c1"}) {
      if (t.has(key)) {
        t.fail(key, "given together with material = \"" + *material + "\"",
               "either a material of the table (its fitted k0, k1, c1) or k0, k1, c1, not both");
      }
    }
    const DamperMaterial* m = find_damper_material(*material);
    if (m == nullptr) {
      std::set<std::string> names;
      std::string list;
      for (const DamperMaterial& entry : damper_materials()) {
        names.insert(entry.name);
        list += (list.empty() ? "" : ", ") + ("\"" + entry.name + "\"");
      }
      const std::string suggestion = closest_match(*material, names);
      t.fail("material",
             "no damper \"" + *material + "\" in the elastomer table (data/elastomers.toml)" +
                 (suggestion.empty() ? "" : "; did you mean \"" + suggestion + "\"?"),
             "one of " + list + ", or k0, k1, c1");
    }
    model::StandardSolidBranch br;
    for (int dof : dofs) {
      br.series_stiffness[dof] = m->k0;
      br.parallel_stiffness[dof] = m->k1;
      br.damping[dof] = m->c1;
    }
    e.branches.push_back(br);
  } else if (t.has("k0") || t.has("k1") || t.has("c1")) {
    e.branches.push_back(read_standard_solid(t, dofs));
  }
  for (TableReader& b : t.table_list("branch")) {
    e.branches.push_back(read_standard_solid(b, dofs));
    b.finish();
  }
  if (e.branches.empty() && k == 0.0 && c == 0.0) {
    t.fail("k0", "an elastomer with no standard-solid branch and no Kelvin–Voigt part does nothing",
           "material = a table entry, k0, k1, c1 (one branch), [[...branch]] tables (several), "
           "and/or stiffness and damping (Kelvin–Voigt)");
  }
  for (int dof : dofs) {
    e.active[dof] = true;
    e.stiffness[dof] = k;
    e.damping[dof] = c;
    e.preload_force[dof] = p;
  }
}

DamperFile read_damper_file(const std::string& path) {
  const toml::table root = parse_toml_file(path);
  TableReader reader(root, path, "");
  DamperFile file;
  auto damper = reader.table("damper");
  if (!damper) {
    throw InputError(
        {path, 0}, "damper", "", "the file has no [damper] table",
        "a [damper] table with material = \"viton_90\" or k0, k1, c1 (docs/dampers.md)");
  }
  file.material = damper->optional_string("material").value_or("");
  file.element.name = damper->optional_string("name").value_or(
      file.material.empty() ? std::string("damper") : file.material);
  read_elastomer_constants(*damper, {0}, file.element);
  damper->finish({"name"});
  if (auto f = reader.table("frequency")) {
    file.from = f->quantity_or("from", Dimension::frequency, file.from);
    file.to = f->quantity_or("to", Dimension::frequency, file.to);
    if (!(file.from > 0.0)) f->fail("from", "must be positive", "a frequency > 0");
    if (!(file.to > file.from)) f->fail("to", "must be above from", "a frequency > from");
    if (const auto n = f->optional_integer("points")) {
      if (*n < 2 || *n > 10000) f->fail("points", "out of range", "an integer 2 to 10000");
      file.points = static_cast<int>(*n);
    }
    f->finish();
  }
  reader.finish();
  model::System check;  // validates the element as finalise would (positive constants)
  check.bodies.resize(2);
  check.bodies[0].kind = model::BodyKind::ground;
  check.bodies[1].kind = model::BodyKind::ground;
  file.element.body_a = 1;
  file.element.body_b = 0;
  check.viscoelastic = {file.element};
  model::finalise(check);
  return file;
}

}  // namespace raceway::config
