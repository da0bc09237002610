// The JSON of one Hertz contact, as `raceway contact --json` and the Python `raceway.contact`
// print it (one layout for both).
#pragma once

#include <nlohmann/json.hpp>

#include "raceway/contact/hertz_point.hpp"
#include "raceway/contact/line_contact.hpp"

namespace raceway::analysis {

/// Point contact (ball on a race) at its state: curvature_sum, curvature_difference, ellipticity,
/// a, b, approach, max_pressure, stiffness_constant (SI).
nlohmann::json contact_json(const contact::PointContact& c, const contact::PointContactState& s);

/// Line contact (roller on a race) with the same keys: Σρ = 1/R, F(ρ) = 1, a = half the contact
/// length, b = the half-width; the ellipticity of a line contact is unbounded (null).
nlohmann::json contact_json(const contact::LineContact& c, const contact::LineContactState& s);

}  // namespace raceway::analysis
