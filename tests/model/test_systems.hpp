// Small systems built in code for the dynamics tests (shared by tests/model and tests/solver).
#pragma once

#include <initializer_list>

#include "raceway/config/catalogue.hpp"
#include "raceway/model/system.hpp"

namespace raceway::test {

/// One rigid body ("shaft", free in `dofs`) on one bearing to ground.
inline model::System shaft_on_bearing(
    const geometry::BearingGeometry& geometry, double mass, std::initializer_list<int> dofs,
    bearing::StiffnessAngle angle = bearing::StiffnessAngle::free) {
  model::System system;
  model::Body ground;
  ground.name = "ground";
  ground.kind = model::BodyKind::ground;
  model::Body shaft;
  shaft.name = "shaft";
  shaft.mass = mass;
  shaft.diametral_inertia = 1e-3;
  for (int k : dofs) shaft.state_index[k] = 0;
  system.bodies = {ground, shaft};
  model::BearingConnector c;
  c.name = "bearing";
  c.inner_body = 1;
  c.outer_body = 0;
  bearing::ModelOptions options;
  options.stiffness_angle = angle;
  c.model = bearing::compile(geometry, options);
  c.cage_gamma = geometry::gamma(geometry, c.model.free_contact_angle);
  system.bearings.push_back(c);
  model::finalise(system);
  return system;
}

inline geometry::BearingGeometry catalogue_bearing(const char* name) {
  return *config::Catalogue::builtin().find(name);
}

}  // namespace raceway::test
