// JSON of Hertz contacts (contact_json.hpp).
#include "raceway/analysis/contact_json.hpp"

namespace raceway::analysis {

nlohmann::json contact_json(const contact::PointContact& c, const contact::PointContactState& s) {
  return {{"curvature_sum", c.curvature.sum},
          {"curvature_difference", c.curvature.difference},
          {"ellipticity", c.ellipse.ellipticity},
          {"a", s.a},
          {"b", s.b},
          {"approach", s.approach},
          {"max_pressure", s.max_pressure},
          {"stiffness_constant", c.stiffness_constant}};
}

nlohmann::json contact_json(const contact::LineContact& c, const contact::LineContactState& s) {
  return {{"curvature_sum", 1.0 / c.effective_radius},
          {"curvature_difference", 1.0},
          {"ellipticity", nullptr},
          {"a", 0.5 * c.length},
          {"b", s.half_width},
          {"approach", s.approach},
          {"max_pressure", s.max_pressure},
          {"stiffness_constant", c.stiffness_constant}};
}

}  // namespace raceway::analysis
