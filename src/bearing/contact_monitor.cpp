#include "raceway/bearing/contact_monitor.hpp"

#include <cmath>

#include "raceway/contact/hertz_point.hpp"
#include "raceway/contact/line_contact.hpp"

namespace raceway::bearing {
namespace {

constexpr double kTwoPi = 2.0 * ContactMonitor::kPi;

// Rotate (c, s) = (cos x, sin x) by d: (cos(x + d), sin(x + d)); Taylor series to d^10 and
// d^11 for the corrections of a Newton step (remainders d^12/12! and d^13/13!: below 1e-24 for
// |d| < 0.05, exact to round-off), libm otherwise.
void rotate(double& c, double& s, double d) {
  double cd = 0.0, sd = 0.0;
  if (std::abs(d) < 0.05) {
    const double d2 = d * d;
    cd = 1.0 -
         d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0 * (1.0 - d2 / 56.0 * (1.0 - d2 / 90.0))));
    sd = d *
         (1.0 - d2 / 6.0 *
                    (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0 * (1.0 - d2 / 72.0 * (1.0 - d2 / 110.0)))));
  } else {
    cd = std::cos(d);
    sd = std::sin(d);
  }
  const double c_new = c * cd - s * sd;
  s = s * cd + c * sd;
  c = c_new;
}

// Measure of {ψ : r0 + R cos(ψ − centre) > 0} as an arc: its half-width in [0, π].
double positive_half_width(double r0, double amplitude) {
  if (r0 >= amplitude) return ContactMonitor::kPi;
  if (r0 <= -amplitude) return 0.0;
  // acos(−r0/R) through atan2: accurate near both ends.
  return std::atan2(std::sqrt((amplitude - r0) * (amplitude + r0)), -r0);
}

// Measure of the intersection of two arcs of the circle given by centre and half-width (each
// half-width in [0, π]): the overlaps on the line of [−w1, w1] with the second arc and its two
// images one turn away.
double arc_intersection(double centre1, double half1, double centre2, double half2) {
  const double d = std::remainder(centre2 - centre1, kTwoPi);
  double measure = 0.0;
  for (int k = -1; k <= 1; ++k) {
    const double lo = d + k * kTwoPi - half2, hi = d + k * kTwoPi + half2;
    measure += std::max(0.0, std::min(half1, hi) - std::max(-half1, lo));
  }
  return measure;
}

}  // namespace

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

namespace raceway::bearing {

// Closed-form load zone (the definition in contact_monitor.hpp).
//
// Balls: the margin g(ψ) = p² + q² − A² with p, q first harmonics of ψ is a trigonometric
// polynomial of degree 2,
//   g = a0 + a1 cos ψ + b1 sin ψ + a2 cos 2ψ + b2 sin 2ψ = h(ψ) + e(ψ),
//   h = a0 + R cos(ψ − φ), |e| ≤ S, |e'| ≤ 2S  (R = |(a1, b1)|, S = |(a2, b2)|).
// The second harmonic comes from products of the ring displacements (µm²) and is small next to
// the first (groove-centre distance × µm). If a0 − S > R, every azimuth is loaded; if
// a0 + S < −R, none is. If |a0| + S < R, the roots of g lie where |h| ≤ S, two disjoint arcs on
// which |h'| ≥ m = √(R² − (|a0| + S)²); when m > 2S, g is strictly monotone on each, so it has
// exactly two roots, one per arc, and the zone is the arc between them through φ. They are
// found by Newton from the roots φ ± acos(−a0/R) of h. Anything else (a large second harmonic,
// a one-sided groove whose axial margin p changes sign) is left to the scan.
//
// Rollers: f = r0 + rc cos ψ + rs sin ψ + |τ| (l − w)/2 with τ = tc cos ψ + ts sin ψ is one
// first harmonic on each half-circle of fixed sign of τ; the zone is the sum of the two
// intersections of the arc where that harmonic is positive with its half-circle. Exact always.
bool ContactMonitor::closed_form_zone(const Predicate& t, double& measure) const {
  if (!t.ball) {
    const double tilt = std::sqrt(t.tc * t.tc + t.ts * t.ts);
    if (!(tilt * t.end > 0.0)) {
      const double amplitude = std::sqrt(t.rc * t.rc + t.rs * t.rs);
      measure = 2.0 * positive_half_width(t.r0, amplitude);
      return std::isfinite(measure);
    }
    const double tilt_centre = std::atan2(t.ts, t.tc);
    measure = 0.0;
    for (const double sign : {1.0, -1.0}) {
      const double fc = t.rc + sign * t.end * t.tc, fs = t.rs + sign * t.end * t.ts;
      const double amplitude = std::sqrt(fc * fc + fs * fs);
      const double centre = amplitude > 0.0 ? std::atan2(fs, fc) : 0.0;
      measure += arc_intersection(centre, positive_half_width(t.r0, amplitude),
                                  sign > 0.0 ? tilt_centre : tilt_centre + kPi, 0.5 * kPi);
    }
    return std::isfinite(measure);
  }

  if (t.one_sided) {  // p > 0 must hold everywhere (or nowhere) for g alone to decide
    const double p_amplitude = std::sqrt(t.pc * t.pc + t.ps * t.ps);
    if (t.p0 + p_amplitude <= 0.0) {
      measure = 0.0;
      return true;
    }
    if (!(t.p0 - p_amplitude > 0.0)) return false;
  }
  const double a0 = t.p0 * t.p0 + t.q0 * t.q0 - t.a2 +
                    0.5 * (t.pc * t.pc + t.ps * t.ps + t.qc * t.qc + t.qs * t.qs);
  const double a1 = 2.0 * (t.p0 * t.pc + t.q0 * t.qc);
  const double b1 = 2.0 * (t.p0 * t.ps + t.q0 * t.qs);
  const double a2 = 0.5 * (t.pc * t.pc - t.ps * t.ps + t.qc * t.qc - t.qs * t.qs);
  const double b2 = t.pc * t.ps + t.qc * t.qs;
  // Plain square roots: displacements of metres at most, so the squares neither overflow nor
  // underflow (hypot's guards cost more than the rest of this function's set-up).
  const double amplitude = std::sqrt(a1 * a1 + b1 * b1), second = std::sqrt(a2 * a2 + b2 * b2);
  if (!std::isfinite(a0 + amplitude + second)) return false;
  if (a0 - second > amplitude) {
    measure = kTwoPi;
    return true;
  }
  if (a0 + second < -amplitude) {
    measure = 0.0;
    return true;
  }
  const double reach = std::abs(a0) + second;
  if (!(reach < amplitude)) return false;
  // Monotone on both root arcs, with a margin for rounding.
  if (!((amplitude - reach) * (amplitude + reach) > 4.0 * second * second * (1.0 + 1e-6))) {
    return false;
  }
  const double cos_phi = a1 / amplitude, sin_phi = b1 / amplitude;
  const double cos_half = -a0 / amplitude;
  const double sin_half = std::sqrt((amplitude - a0) * (amplitude + a0)) / amplitude;
  const double half = std::atan2(sin_half, cos_half);  // roots of h at φ ± half
  double offsets[2] = {0.0, 0.0};  // Newton corrections to φ + half, φ − half
  for (int r = 0; r < 2; ++r) {
    const double side = r == 0 ? 1.0 : -1.0;
    double c = cos_phi * cos_half - side * sin_phi * sin_half;  // cos(φ ± half)
    double s = sin_phi * cos_half + side * cos_phi * sin_half;  // sin(φ ± half)
    // Quadratic convergence: once a correction is below 1e-12 rad, one more reaches the
    // rounding noise of g (a fixed threshold near 1e-16 could wait on noise forever).
    bool converged = false, close = false;
    for (int iteration = 0; iteration < 12 && !converged; ++iteration) {
      const double cos2 = c * c - s * s, sin2 = 2.0 * s * c;
      const double g = a0 + a1 * c + b1 * s + a2 * cos2 + b2 * sin2;
      const double slope = -a1 * s + b1 * c - 2.0 * a2 * sin2 + 2.0 * b2 * cos2;
      if (!(std::abs(slope) > 0.0)) return false;
      const double step = -g / slope;
      if (!(std::abs(step) < kPi)) return false;
      offsets[r] += step;
      rotate(c, s, step);
      converged = close;
      close = std::abs(step) < 1e-12;
    }
    // The root must lie on its own arc: sin(ψ − φ) has the sign of `side` there.
    if (!converged || !((s * cos_phi - c * sin_phi) * side > 0.0)) return false;
  }
  measure = 2.0 * half + offsets[0] - offsets[1];
  return measure > 0.0 && measure < kTwoPi;
}

}  // namespace raceway::bearing
