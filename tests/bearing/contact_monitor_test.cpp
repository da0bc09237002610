// Load zone of the contact monitor (bearing/contact_monitor.hpp): the closed form against the
// refined 120-point scan it replaces, and against Stribeck's and the clearance formula.
#include "raceway/bearing/contact_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raceway/bearing/reference_bearings.hpp"
#include "support/constants.hpp"

namespace raceway::bearing {
namespace {

using ::raceway::test::constants::kPi;

// Random ring displacements of a bearing in service: radial up to `radial` [m] in any
// direction, axial up to `axial` [m] (either sign), tilts up to `tilt` [rad].
Vector5 random_displacement(std::mt19937_64& rng, double radial, double axial, double tilt) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Vector5 u;
  u << radial * unit(rng), radial * unit(rng), axial * unit(rng), tilt * unit(rng),
      tilt * unit(rng);
  return u;
}

// The definition itself, by brute force: the measure of the azimuths at which an element of
// the bearing would be loaded, from bearing::evaluate at `shifts` cage positions per element
// pitch (Z × shifts azimuths in all). Each edge of the zone is then known to 2π/(Z × shifts).
double zone_by_elements(const BearingModel& model, const Vector5& u, int shifts) {
  BearingData data = make_data(model);
  const double pitch = 2.0 * kPi / model.element_count;
  int loaded = 0;
  for (int k = 0; k < shifts; ++k) {
    evaluate(model, u, {}, data, output_forces, pitch * (k + 0.5) / shifts);
    for (double q : data.load) loaded += q > 0.0;
  }
  return 2.0 * kPi * loaded / (model.element_count * shifts);
}

struct Agreement {
  int cases = 0;
  int closed_form = 0;            // cases the closed form took
  int scan_disagrees = 0;         // closed-form cases where the scan differs by more than 1e-12 rad
  double worst_definition = 0.0;  // largest |closed form − brute force| over edge resolution
};

// The scan refines its edges to ≈ 2e-13 rad (38 bisections of 3°, or Newton from 6e-6 rad), so
// the two agree to 1e-12 rad wherever the scan finds the right edges; every 20th case is also
// checked against the definition by brute force; load_zone() is the closed form where it applies.
Agreement compare(const BearingModel& model, double radial, double axial, double tilt,
                  std::uint64_t seed) {
  const ContactMonitor monitor(model);
  std::mt19937_64 rng(seed);
  constexpr int kShifts = 2048;
  const double resolution = 2.0 * kPi / (model.element_count * kShifts);
  Agreement a;
  for (int k = 0; k < 4000; ++k) {
    const Vector5 u = random_displacement(rng, radial, axial, tilt);
    const double seed_azimuth = std::atan2(u[1], u[0]) + kPi;  // the most deflected side
    double closed = -1.0;
    ++a.cases;
    if (!monitor.closed_form_load_zone(u, closed)) continue;
    ++a.closed_form;
    EXPECT_EQ(monitor.load_zone(u, seed_azimuth), closed);
    const bool scan_agrees = std::abs(closed - monitor.load_zone_by_scan(u, seed_azimuth)) < 1e-12;
    a.scan_disagrees += !scan_agrees;
    if (k % 20 == 0 || !scan_agrees) {
      const double reference = zone_by_elements(model, u, kShifts);
      a.worst_definition = std::max(a.worst_definition, std::abs(closed - reference) / resolution);
    }
  }
  return a;
}

TEST(ContactMonitorLoadZone, ClosedFormMatchesScanForPreloadedAngularContact) {
  // Harris 218 at 40°: axial preload displacement of a few µm with radial and tilt vibration
  // around it: partial zones, full zones and unloaded rings all occur.
  const BearingModel model = compile(reference::angular_contact_218());
  const Agreement a = compare(model, 20e-6, 20e-6, 2e-4, 11);
  EXPECT_EQ(a.scan_disagrees, 0);
  EXPECT_LE(a.worst_definition, 4.0);        // ≤ 2 edges × 2 sides of resolution
  EXPECT_GT(a.closed_form, 0.95 * a.cases);  // the scan is the exception
}

TEST(ContactMonitorLoadZone, ClosedFormMatchesScanForDeepGrooveWithClearance) {
  const BearingModel model = compile(reference::deep_groove_209(15e-6));
  const Agreement a = compare(model, 40e-6, 10e-6, 5e-4, 12);
  EXPECT_EQ(a.scan_disagrees, 0);
  EXPECT_LE(a.worst_definition, 4.0);
  EXPECT_GT(a.closed_form, 0.95 * a.cases);
}

TEST(ContactMonitorLoadZone, ClosedFormMatchesTheDefinitionForTiltedRollers) {
  // Rollers are always in closed form. The |tilt| term puts a kink into the margin where the
  // tilt changes sign, and next to an edge that can make a second loaded arc narrower than the
  // scan's 3° step, which the scan misses (as its documentation says): in those few cases the
  // closed form is right and the scan is not (brute force decides).
  const BearingModel model = compile(reference::cylindrical_roller_rail(40e-6));
  const Agreement a = compare(model, 60e-6, 0.0, 1e-3, 13);
  EXPECT_EQ(a.closed_form, a.cases);
  EXPECT_LT(a.scan_disagrees, a.cases / 100);
  EXPECT_LE(a.worst_definition, 4.0);
}

TEST(ContactMonitorLoadZone, RollersFollowTheClearanceFormula) {
  // A rigid roller ring with radial clearance c = P_d/2 displaced radially by δ > c is loaded
  // where δ cos ψ > c: the zone is 2 acos(c/δ) (Harris & Kotzalas ch. 7); δ ≤ c loads nothing.
  const BearingModel model = compile(reference::cylindrical_roller_rail(40e-6));
  const ContactMonitor monitor(model);
  const double c = model.radial_clearance;
  for (double delta : {25e-6, 30e-6, 60e-6, 200e-6}) {
    Vector5 u = Vector5::Zero();
    u[0] = delta * std::cos(0.7);
    u[1] = delta * std::sin(0.7);
    const double expected = delta > c ? 2.0 * std::acos(c / delta) : 0.0;
    EXPECT_NEAR(monitor.load_zone(u, 0.7), expected, 1e-13) << delta;
  }
}

TEST(ContactMonitorLoadZone, ZeroClearanceRadialLoadGivesStribecksHalfCircle) {
  // Deep groove ball bearing without clearance, pure radial displacement: loaded over ±90°.
  const BearingModel model = compile(reference::deep_groove_209(0.0));
  const ContactMonitor monitor(model);
  Vector5 u = Vector5::Zero();
  u[0] = 10e-6;
  double closed = 0.0;
  ASSERT_TRUE(monitor.closed_form_load_zone(u, closed));
  // δ(ψ) > 0 ⇔ |groove centres| > A: radial δr cos ψ and the second-order term δr² sin²ψ/(2A)
  // move the edges by O(δr/A) ≈ 1e-4 rad beyond ±90°; the scan agrees exactly.
  EXPECT_NEAR(closed, kPi, 1e-3);
  EXPECT_NEAR(closed, monitor.load_zone_by_scan(u, 0.0), 1e-12);
}

}  // namespace
}  // namespace raceway::bearing
