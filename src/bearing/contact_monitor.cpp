#include "raceway/bearing/contact_monitor.hpp"

#include "raceway/contact/hertz_point.hpp"
#include "raceway/contact/line_contact.hpp"

namespace raceway::bearing {

ContactMonitor::ContactMonitor(const BearingModel& model) : model_(&model) {
  if (model.law == ElementLaw::ball) {
    // Chebyshev nodes x_k in (−1, 1) ↔ c = (x + 1)/2 in (0, 1).
    std::array<std::array<double, kTerms>, 2> values{};
    for (int k = 0; k < kTerms; ++k) {
      const double x = std::cos(kPi * (k + 0.5) / kTerms);
      const double c = 0.5 * (x + 1.0);
      const auto contacts =
          contact::ball_race_contacts(model.geometry, std::acos(c), model.options.hertz_method);
      values[0][k] = coefficient(contacts.inner);
      values[1][k] = coefficient(contacts.outer);
    }
    for (int race = 0; race < 2; ++race) {
      for (int m = 0; m < kTerms; ++m) {
        double sum = 0.0;
        for (int k = 0; k < kTerms; ++k)
          sum += values[race][k] * std::cos(kPi * m * (k + 0.5) / kTerms);
        series_[race][m] = (m == 0 ? 1.0 : 2.0) * sum / kTerms;
      }
    }
  } else {
    const auto rollers = contact::roller_race_contacts(model.geometry);
    roller_[0] = 1.0 / std::sqrt(kPi * rollers.inner.effective_radius * rollers.inner.compliance *
                                 model.slice_width);
    roller_[1] = 1.0 / std::sqrt(kPi * rollers.outer.effective_radius * rollers.outer.compliance *
                                 model.slice_width);
  }
  for (int m = 0; m < kScan; ++m) {
    scan_cos_[m] = std::cos(2.0 * kPi * m / kScan);
    scan_sin_[m] = std::sin(2.0 * kPi * m / kScan);
  }
  for (int i = 0; i < kBisections; ++i) {
    const double h = 2.0 * kPi / kScan / static_cast<double>(1ull << i);
    half_cos_[i] = std::cos(h);
    half_sin_[i] = std::sin(h);
  }
}

double ContactMonitor::coefficient(const contact::PointContact& c) {
  const double x = 2.0 * c.curvature.sum / (3.0 * c.compliance);
  const double x_third = std::cbrt(x);
  return 3.0 / (2.0 * kPi * c.ellipse.a_star * c.ellipse.b_star) * x_third * x_third;
}

}  // namespace raceway::bearing
