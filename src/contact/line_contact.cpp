#include "raceway/contact/line_contact.hpp"

#include <cmath>
#include <numbers>

#include "raceway/contact/hertz_point.hpp"

namespace raceway::contact {
double palmgren_reference_compliance() {
  const geometry::Material steel{2.075e11, 0.3, 7810.0};
  return compliance(steel, steel);
}

LineContact make_line_contact(double effective_radius, double length, double compliance_value) {
  LineContact contact;
  contact.effective_radius = effective_radius;
  contact.length = length;
  contact.compliance = compliance_value;
  // Palmgren (Harris eq. 6.52) in mm and N: δ = 3.84e-5 Q^0.9 l^-0.8. In SI:
  // δ[m] = 3.84e-8 (1e3 l)^-0.8 Q^0.9  ⇒  Q = K δ^{10/9}, K = (3.84e-8 (1e3 l)^-0.8)^{-10/9}.
  const double compliance_si = 3.84e-8 * std::pow(1e3 * length, -0.8);
  contact.stiffness_constant = std::pow(compliance_si, -palmgren_exponent) *
                               (palmgren_reference_compliance() / compliance_value);
  return contact;
}

LineContactState evaluate(const LineContact& contact, double load) {
  LineContactState state;
  state.load = load;
  if (!(load > 0.0)) return state;
  const double q = load / contact.length;  // load per unit length [N/m]
  const double R = contact.effective_radius;
  state.half_width = std::sqrt(4.0 * q * R * contact.compliance / std::numbers::pi);
  state.max_pressure = std::sqrt(q / (std::numbers::pi * R * contact.compliance));
  state.approach = std::pow(load / contact.stiffness_constant, 1.0 / palmgren_exponent);
  return state;
}

RollerRaceContacts roller_race_contacts(const geometry::BearingGeometry& bearing) {
  RollerRaceContacts contacts;
  const double D = bearing.element_diameter;
  const double dm = bearing.pitch_diameter;
  const double eta = compliance(bearing.material, bearing.material);
  // Rolling-plane radii: roller D/2 against a convex inner race (d_m − D)/2 and a concave outer
  // race (d_m + D)/2.
  const double inner_radius = 1.0 / (2.0 / D + 2.0 / (dm - D));
  const double outer_radius = 1.0 / (2.0 / D - 2.0 / (dm + D));
  contacts.inner = make_line_contact(inner_radius, bearing.element_length, eta);
  contacts.outer = make_line_contact(outer_radius, bearing.element_length, eta);
  contacts.stiffness_constant_series = series_stiffness_constant(
      contacts.inner.stiffness_constant, contacts.outer.stiffness_constant, palmgren_exponent);
  return contacts;
}

}  // namespace raceway::contact
