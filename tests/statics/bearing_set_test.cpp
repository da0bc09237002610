// Statics of one bearing and of preloaded pairs: inverse problem, Stribeck, symmetry, gapping
// (2^{3/2} rule), soft-preload stiffness, transitions, stiffness matrix vs finite differences,
// robustness and plain failures.
#include "raceway/statics/bearing_set.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "raceway/bearing/element_results.hpp"
#include "raceway/bearing/reference_bearings.hpp"
#include "raceway/core/error.hpp"
#include "support/constants.hpp"

namespace raceway::statics {
namespace {

using ::raceway::test::constants::kPi;

BearingSetSpec pair_spec(const geometry::BearingGeometry& g, Arrangement arrangement,
                         PreloadMethod preload, double force) {
  BearingSetSpec spec;
  spec.bearings = {g, g};
  spec.arrangement = arrangement;
  spec.spacing = 40e-3;
  spec.preload = preload;
  spec.preload_force = force;
  return spec;
}

const Transition* find_transition(const AxialCurve& curve, const std::string& kind, int bearing) {
  for (const auto& t : curve.transitions) {
    if (t.kind == kind && t.bearing == bearing) return &t;
  }
  return nullptr;
}

// --- one bearing ------------------------------------------------------------------------------

TEST(SingleBearing, InverseThenForwardReturnsTheAppliedLoadsTo1e9) {
  struct Case {
    const char* name;
    geometry::BearingGeometry geometry;
    Vector5 load;
  };
  Vector5 acbb_load, dgbb_load, roller_load;
  acbb_load << 3000.0, -1000.0, 8000.0, 40.0, -25.0;
  dgbb_load << 2500.0, 800.0, 300.0, 5.0, -3.0;
  roller_load << 20000.0, -5000.0, 0.0, 150.0, -300.0;
  const Case cases[] = {
      {"angular contact 218, 5 components", bearing::reference::angular_contact_218(), acbb_load},
      {"deep groove 209 with clearance, 5 components", bearing::reference::deep_groove_209(),
       dgbb_load},
      {"cylindrical roller with clearance, radial + moments",
       bearing::reference::cylindrical_roller_rail(30e-6), roller_load},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto set = single_bearing_set(bearing::compile(c.geometry));
    LoadCase load_case;
    load_case.load = c.load;
    const SetEquilibrium e = solve(set, load_case);
    const SetEquilibrium forward = evaluate_at(set, e.displacement);
    Vector5 scale;
    scale << 1, 1, 1, set.length_scale, set.length_scale;
    const double error = ((forward.forces - c.load).cwiseQuotient(scale)).norm() /
                         c.load.cwiseQuotient(scale).norm();
    std::printf("[ measured ] %s: inverse-forward relative error %.2g, %d iterations\n", c.name,
                error, e.iterations);
    EXPECT_LT(error, 1e-9);
    EXPECT_LT(e.iterations, 60);
  }
}

TEST(SingleBearing, StribeckNumberApproaches437AsZGrows) {
  // Zero clearance, pure radial load: Q_max Z / F_r = Z / Σ_loaded cos^{5/2} ψ_j exactly
  // (δ_j = x cos ψ_j), → 2π / ∫_{−π/2}^{π/2} cos^{5/2} = 2π Γ(9/4) / (√π Γ(7/4)) = 4.3701…
  const double limit =
      2.0 * kPi * std::tgamma(9.0 / 4.0) / (std::sqrt(kPi) * std::tgamma(7.0 / 4.0));
  double previous_gap = 1e9;
  for (int Z : {8, 16, 32, 64, 128}) {
    auto geometry = bearing::reference::deep_groove_209(0.0);
    geometry.elements = Z;
    geometry.pitch_diameter = 65e-3 * std::max(1.0, Z / 12.0);  // room for Z balls
    const auto set = single_bearing_set(bearing::compile(geometry));
    LoadCase load_case;
    load_case.load[0] = 500.0;  // light: δ ≪ A keeps the geometry linear
    const SetEquilibrium e = solve(set, load_case);
    const auto& data = e.bearing_data[0];
    double q_max = 0.0, sum = 0.0;
    for (int j = 0; j < Z; ++j) {
      q_max = std::max(q_max, data.load[j]);
      const double c = std::cos(2.0 * kPi * j / Z);
      if (c > 0.0) sum += c * c * std::sqrt(c);
    }
    const double ratio = q_max * Z / load_case.load[0];
    std::printf(
        "[ measured ] Stribeck Z = %d: Q_max Z / F_r = %.6f (discrete exact %.6f, limit %.6f)\n", Z,
        ratio, Z / sum, limit);
    EXPECT_NEAR(ratio, Z / sum, 1e-9 * ratio);
    const double gap = std::abs(ratio - limit);
    EXPECT_LT(gap, previous_gap);
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-3);
  EXPECT_NEAR(limit, 4.37, 0.001);
}

TEST(SingleBearing, RadialLoadAlongXGivesNoOtherResponse) {
  for (const auto& geometry : {bearing::reference::deep_groove_209(15e-6),
                               bearing::reference::cylindrical_roller_rail(20e-6)}) {
    SCOPED_TRACE(geometry.name);
    const auto set = single_bearing_set(bearing::compile(geometry));
    LoadCase load_case;
    load_case.load[0] = 5000.0;
    const SetEquilibrium e = solve(set, load_case);
    const double x = e.displacement[0];
    EXPECT_GT(x, 0.0);
    EXPECT_LT(std::abs(e.displacement[1]), 1e-12 * x);
    EXPECT_LT(std::abs(e.displacement[2]), 1e-12 * x);
    EXPECT_LT(set.length_scale * std::abs(e.displacement[3]), 1e-12 * x);
    EXPECT_LT(set.length_scale * std::abs(e.displacement[4]), 1e-12 * x);
    EXPECT_LT(std::abs(e.forces[1]) + std::abs(e.forces[2]), 1e-9 * e.forces[0]);
  }
}

TEST(SingleBearing, ConvergesFromClearanceWithNoElementLoadedAtTheStart) {
  // 15 µm clearance, start at u = 0 (no ball touches, J = 0): light and heavy loads.
  const auto set = single_bearing_set(bearing::compile(bearing::reference::deep_groove_209(15e-6)));
  for (double load : {50.0, 500.0, 20000.0}) {
    LoadCase load_case;
    load_case.load << load, 0.3 * load, 0.0, 0.0, 0.0;
    const SetEquilibrium e = solve(set, load_case);
    std::printf(
        "[ measured ] 209 with 15 um clearance, radial %.0f N: %d iterations, residual %.2g N\n",
        load, e.iterations, e.residual);
    EXPECT_LT(e.residual, 1e-9 * load);
    EXPECT_GT(e.bearing_data[0].loaded_elements, 0);
  }
}

TEST(SingleBearing, ZeroClearanceZeroLoadIsTheReferenceState) {
  const auto set = single_bearing_set(bearing::compile(bearing::reference::deep_groove_209(0.0)));
  const SetEquilibrium e = solve(set, LoadCase{});
  EXPECT_EQ(e.displacement.norm(), 0.0);
  EXPECT_EQ(e.iterations, 0);
}

TEST(SingleBearing, LoadZoneHalfAngleWithClearanceIsArccosOfClearanceOverShift) {
  // α = 0 exactly under a pure radial shift: δ(ψ) = x cos ψ − P_d/2 → ψ_l = acos(P_d / (2x)).
  const double clearance = 15e-6;
  const auto set =
      single_bearing_set(bearing::compile(bearing::reference::deep_groove_209(clearance)));
  LoadCase load_case;
  load_case.load[0] = 4000.0;
  const SetEquilibrium e = solve(set, load_case);
  const double x = e.displacement[0];
  const double half_angle = bearing::load_zone_half_angle(set.bearings[0].model, e.displacement);
  EXPECT_NEAR(half_angle, std::acos(clearance / (2.0 * x)), 1e-10);
}

TEST(SingleBearing, HeldDisplacementGivesTheReaction) {
  // Axial held at 0 for an angular-contact bearing under radial load: the axial reaction is the
  // induced thrust Σ Q sin α.
  const auto set = single_bearing_set(bearing::compile(bearing::reference::angular_contact_218()));
  LoadCase load_case;
  load_case.fixed[2] = true;
  load_case.displacement[2] = 20e-6;
  load_case.load[0] = 5000.0;
  const SetEquilibrium e = solve(set, load_case);
  EXPECT_NEAR(e.forces[0], 5000.0, 1e-8);
  EXPECT_GT(e.forces[2], 0.0);
  EXPECT_EQ(e.displacement[2], 20e-6);
}

TEST(SingleBearing, AngularContactUnderPureRadialLoadFailsWithAPlainMessage) {
  const auto set = single_bearing_set(bearing::compile(bearing::reference::angular_contact_218()));
  LoadCase load_case;
  load_case.load[0] = 5000.0;
  try {
    solve(set, load_case);
    FAIL() << "expected ComputeError";
  } catch (const ComputeError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("axial load"), std::string::npos) << message;
    EXPECT_NE(message.find("angular-contact"), std::string::npos) << message;
  }
}

TEST(SingleBearing, RollerBearingRejectsAnAxialLoad) {
  const auto set =
      single_bearing_set(bearing::compile(bearing::reference::cylindrical_roller_rail()));
  LoadCase load_case;
  load_case.load[0] = 1000.0;
  load_case.load[2] = 100.0;
  EXPECT_THROW(solve(set, load_case), ComputeError);
}

TEST(SingleBearing, WarnsWhenTheDisplacementIsNotUnique) {
  // 15 µm clearance and a radial load so light that only the ball at ψ = 0 touches: y and θx
  // have no stiffness at all.
  const auto set = single_bearing_set(bearing::compile(bearing::reference::deep_groove_209(15e-6)));
  LoadCase load_case;
  load_case.load[0] = 1.0;
  const SetEquilibrium e = solve(set, load_case);
  EXPECT_EQ(e.bearing_data[0].loaded_elements, 1);
  EXPECT_FALSE(e.warnings.empty());
}

// --- pairs --------------------------------------------------------------------------------------

TEST(HardPair, GapsAtTwoToTheThreeHalvesTimesPreloadForAPureThreeHalvesLaw) {
  // Thrust geometry (α₀ = 90°): δ_j = δ_a exactly, F = c δ_a^{3/2}. Gapping when the unloaded
  // bearing has moved back by its preload deflection: F = c (2 δ_p)^{3/2} = 2^{3/2} F_pre.
  auto thrust = bearing::reference::angular_contact_218();
  thrust.contact_angle = kPi / 2.0;
  const double preload = 160.0;
  const auto set =
      compile_set(pair_spec(thrust, Arrangement::back_to_back, PreloadMethod::hard_force, preload));
  const AxialCurve curve = axial_curve(set, -1000.0, 1000.0, 41);
  const Transition* gap_second = find_transition(curve, "gapping", 1);
  const Transition* gap_first = find_transition(curve, "gapping", 0);
  ASSERT_NE(gap_second, nullptr);
  ASSERT_NE(gap_first, nullptr);
  std::printf(
      "[ measured ] hard pair, pure 3/2 law: gapping at %.12f and %.12f x F_pre (2^1.5 = %.12f)\n",
      gap_second->load / preload, gap_first->load / preload, std::pow(2.0, 1.5));
  EXPECT_NEAR(gap_second->load / preload, std::pow(2.0, 1.5), 1e-6);
  EXPECT_NEAR(gap_first->load / preload, -std::pow(2.0, 1.5), 1e-6);
  // Linearised stiffness at the preload point = twice one bearing's (ESA paper, hard preload).
  const AxialPreload single = axial_preload(set.bearings[0].model, preload);
  EXPECT_NEAR(curve.linearised_stiffness / (2.0 * single.axial_stiffness), 1.0, 1e-9);
}

TEST(HardPair, RealBearingGappingStateIsExact) {
  // Deep-groove pair (13° free angle, as estimated for the ESA units): the contact angle changes
  // with load, so the ratio differs from 2^{3/2}; the transition is where the unloaded bearing's
  // balls just touch.
  auto geometry = bearing::reference::deep_groove_209(0.0);
  geometry.contact_angle = 13.0 * kPi / 180.0;
  const double preload = 160.0;
  const auto set = compile_set(
      pair_spec(geometry, Arrangement::back_to_back, PreloadMethod::hard_force, preload));
  const AxialCurve curve = axial_curve(set, 0.0, 2000.0, 21);
  const Transition* gap = find_transition(curve, "gapping", 1);
  ASSERT_NE(gap, nullptr);
  std::printf("[ measured ] hard DB pair 209 @13 deg, 160 N: gapping at %.6f x F_pre\n",
              gap->load / preload);
  Vector5 at_gap = Vector5::Zero();
  at_gap[2] = gap->deflection;
  const SetEquilibrium e = evaluate_at(set, at_gap);
  for (double d : e.bearing_data[1].deflection) EXPECT_NEAR(d, 0.0, 1e-18);
  // All the load is on the first bearing: the single-bearing closed form at that load.
  const AxialPreload alone = axial_preload(set.bearings[0].model, gap->load);
  EXPECT_NEAR(e.bearing_displacement[0][2] / alone.axial_displacement, 1.0, 1e-9);
  // Exactly: the gapping load is the single-bearing load at twice the preload shift (the loaded
  // bearing has moved on by the unloaded one's preload shift). The contact angle grows with
  // load, so the curve is stiffer than a 3/2 law and the ratio exceeds 2^{3/2} (the ESA paper
  // fits an exponent of about 2.1 to its soft-preload units).
  const double preload_shift = axial_preload(set.bearings[0].model, preload).axial_shift;
  EXPECT_NEAR(alone.axial_shift / (2.0 * preload_shift), 1.0, 1e-9);
  EXPECT_GT(gap->load / preload, std::pow(2.0, 1.5));
}

TEST(HardPair, DeepGrooveBallsReachTheOtherSideOfTheGroove) {
  // A deep-groove pair with clearance: after gapping, the unloaded bearing's balls cross the
  // clearance and touch the other side of the groove (α < 0), where the bearing loads again.
  const auto geometry = bearing::reference::deep_groove_209(15e-6);
  const auto set =
      compile_set(pair_spec(geometry, Arrangement::back_to_back, PreloadMethod::hard_force, 500.0));
  const AxialCurve curve = axial_curve(set, 0.0, 60000.0, 5);
  const Transition* gap = find_transition(curve, "gapping", 1);
  const Transition* other = find_transition(curve, "opposite_contact", 1);
  ASSERT_NE(gap, nullptr);
  ASSERT_NE(other, nullptr);
  const double A = geometry::groove_centre_distance(geometry);
  const double alpha0 = set.bearings[1].model.free_contact_angle;
  // The shaft travels the whole axial clearance 2 A sin α₀ between the two events.
  EXPECT_NEAR(other->deflection - gap->deflection, 2.0 * A * std::sin(alpha0), 1e-15);
  Vector5 at = Vector5::Zero();
  at[2] = other->deflection;
  const SetEquilibrium e = evaluate_at(set, at);
  for (int j = 0; j < geometry.elements; ++j) {
    EXPECT_NEAR(e.bearing_data[1].deflection[j], 0.0, 1e-17);
    EXPECT_NEAR(e.bearing_data[1].contact_angle[j], -alpha0, 1e-9);
  }
  EXPECT_GT(other->load, gap->load);
}

TEST(HardPair, PreloadByOffsetReproducesThePreloadForce) {
  const auto geometry = bearing::reference::angular_contact_218();
  const auto by_force = compile_set(
      pair_spec(geometry, Arrangement::face_to_face, PreloadMethod::hard_force, 2000.0));
  auto spec = pair_spec(geometry, Arrangement::face_to_face, PreloadMethod::hard_offset, 0.0);
  spec.preload_offset = by_force.preload_offset;
  const auto by_offset = compile_set(spec);
  EXPECT_NEAR(by_offset.preload_force / 2000.0, 1.0, 1e-9);
}

TEST(HardPair, BackToBackHasTheHigherMomentStiffness) {
  // Same bearings, same spacing: DB spreads the pressure centres outwards (Harris ch. 1).
  const auto geometry = bearing::reference::angular_contact_218();
  const auto db = compile_set(
      pair_spec(geometry, Arrangement::back_to_back, PreloadMethod::hard_force, 2000.0));
  const auto df = compile_set(
      pair_spec(geometry, Arrangement::face_to_face, PreloadMethod::hard_force, 2000.0));
  const SetEquilibrium e_db = solve(db, LoadCase{});
  const SetEquilibrium e_df = solve(df, LoadCase{});
  EXPECT_GT(e_db.stiffness(3, 3), 1.5 * e_df.stiffness(3, 3));
  EXPECT_NEAR(e_db.stiffness(0, 0) / e_df.stiffness(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(e_db.stiffness(2, 2) / e_df.stiffness(2, 2), 1.0, 1e-9);
}

TEST(HardPair, StiffnessMatrixEqualsFiniteDifferenceOfTheSetForces) {
  const auto geometry = bearing::reference::angular_contact_218();
  const auto set = compile_set(
      pair_spec(geometry, Arrangement::back_to_back, PreloadMethod::hard_force, 2000.0));
  LoadCase load_case;
  load_case.load << 3000.0, 1000.0, 1500.0, 80.0, -40.0;
  const SetEquilibrium e = solve(set, load_case);
  Vector5 scale;
  scale << 1, 1, 1, set.length_scale, set.length_scale;
  Matrix5 fd;
  const double h = 1e-10;
  for (int j = 0; j < 5; ++j) {
    Vector5 plus = e.displacement, minus = e.displacement;
    plus[j] += h / scale[j];
    minus[j] -= h / scale[j];
    fd.col(j) =
        (evaluate_at(set, plus).forces - evaluate_at(set, minus).forces) / (2.0 * h / scale[j]);
  }
  const Matrix5 s = (scale * scale.transpose()).cwiseInverse();
  const double error = (e.stiffness - fd).cwiseProduct(s).cwiseAbs().maxCoeff() /
                       e.stiffness.cwiseProduct(s).cwiseAbs().maxCoeff();
  std::printf("[ measured ] DB pair stiffness vs finite difference: %.2g relative\n", error);
  EXPECT_LT(error, 1e-6);
}

TEST(HardPair, NearGappingConverges) {
  auto geometry = bearing::reference::deep_groove_209(0.0);
  geometry.contact_angle = 13.0 * kPi / 180.0;
  const auto set =
      compile_set(pair_spec(geometry, Arrangement::back_to_back, PreloadMethod::hard_force, 160.0));
  const AxialCurve curve = axial_curve(set, 0.0, 1000.0, 2);
  const Transition* gap = find_transition(curve, "gapping", 1);
  ASSERT_NE(gap, nullptr);
  for (double factor : {1.0 - 1e-9, 1.0, 1.0 + 1e-9}) {
    LoadCase load_case;
    load_case.fixed = {true, true, false, true, true};
    load_case.load[2] = factor * gap->load;
    const SetEquilibrium e = solve(set, load_case);
    EXPECT_LT(e.residual, 1e-9 * gap->load);
    // z − z_gap = (F − F_gap)/k to first order; exact at the gapping load itself.
    const double expected = gap->deflection + (factor - 1.0) * gap->load / e.stiffness(2, 2);
    EXPECT_NEAR(e.displacement[2], expected, 1e-12 * gap->deflection) << factor;
  }
}

TEST(HardPair, TandemCannotBeHardPreloaded) {
  const auto geometry = bearing::reference::angular_contact_218();
  EXPECT_THROW(
      compile_set(pair_spec(geometry, Arrangement::tandem, PreloadMethod::hard_force, 100.0)),
      ComputeError);
}

TEST(SoftPair, TangentStiffnessAtPreloadIsFixedBearingPlusSlidingBearingInSeriesWithSpring) {
  // k = k_b + k_b k_s / (k_b + k_s): the fixed bearing in parallel with (sliding bearing in
  // series with the spring), every bearing at F_pre (ESA paper: ≈ single-bearing stiffness).
  auto geometry = bearing::reference::deep_groove_209(0.0);
  geometry.contact_angle = 13.0 * kPi / 180.0;
  for (double spring : {250e3, 900e3}) {
    auto spec = pair_spec(geometry, Arrangement::back_to_back, PreloadMethod::soft, 20.0);
    spec.spring_stiffness = spring;
    const auto set = compile_set(spec);
    const AxialCurve curve = axial_curve(set, -60.0, 60.0, 121);
    const double k_b = axial_preload(set.bearings[0].model, 20.0).axial_stiffness;
    const double expected = k_b + k_b * spring / (k_b + spring);
    std::printf("[ measured ] soft pair k_s = %.0f N/mm: tangent %.9g N/m, formula %.9g N/m\n",
                spring * 1e-3, curve.linearised_stiffness, expected);
    EXPECT_NEAR(curve.linearised_stiffness / expected, 1.0, 1e-9);
    // The curve's own slope around 0 agrees (central difference of neighbouring points).
    const auto& p = curve.points;
    const double slope = (p[61].load - p[59].load) / (p[61].deflection - p[59].deflection);
    EXPECT_NEAR(slope / expected, 1.0, 1e-3);
  }
}

TEST(SoftPair, GapsNearThePreloadThenFollowsTheSpringThenHitsTheSnubber) {
  auto geometry = bearing::reference::deep_groove_209(0.0);
  geometry.contact_angle = 13.0 * kPi / 180.0;
  auto spec = pair_spec(geometry, Arrangement::back_to_back, PreloadMethod::soft, 20.0);
  spec.spring_stiffness = 250e3;
  spec.snubber = SnubberSpec{0.2e-3, 20e6, +1};
  const auto set = compile_set(spec);
  const AxialCurve curve = axial_curve(set, -200.0, 200.0, 401);
  // The second bearing (σ = −1) is the one that carries −z thrust: +z load unloads it.
  const Transition* gap = find_transition(curve, "gapping", 1);
  const Transition* snub = find_transition(curve, "snubber_contact", -1);
  ASSERT_NE(gap, nullptr);
  ASSERT_NE(snub, nullptr);
  std::printf(
      "[ measured ] soft pair 20 N, 250 N/mm: gapping at %.6f N (%.6f x F_pre), snubber at %.6f "
      "N\n",
      gap->load, gap->load / 20.0, snub->load);
  // At gapping the shaft load equals the spring force, which has grown by k_s × the travel of
  // the shaft relative to the sliding ring.
  Vector5 at_gap = Vector5::Zero();
  at_gap[2] = gap->deflection;
  LoadCase held;
  held.fixed = {true, true, true, true, true};
  held.displacement = at_gap;
  const SetEquilibrium e = solve(set, held);
  EXPECT_NEAR(e.forces[2], e.spring_force, 1e-9 * e.spring_force);
  EXPECT_GT(gap->load, 20.0);
  EXPECT_LT(gap->load, 21.0);
  // Beyond gapping, before the snubber: the sliding bearing (carrying the whole load F) in series
  // with the spring, k = k_b(F) k_s / (k_b(F) + k_s).
  int checked = 0;
  for (const auto& p : curve.points) {
    if (p.load > gap->load + 1.0 && p.load < snub->load - 1.0) {
      const double k_b = axial_preload(set.bearings[0].model, p.load).axial_stiffness;
      EXPECT_NEAR(p.stiffness / (k_b * 250e3 / (k_b + 250e3)), 1.0, 1e-9) << p.load;
      ++checked;
    }
    if (p.load > snub->load + 1.0) {
      EXPECT_GT(p.stiffness, 20e6);
    }
  }
  EXPECT_GT(checked, 20);
  EXPECT_NEAR(snub->deflection, 0.2e-3, 1e-18);
  // Monotone curve.
  for (size_t i = 1; i < curve.points.size(); ++i) {
    EXPECT_GT(curve.points[i].deflection, curve.points[i - 1].deflection);
  }
}

TEST(SoftPair, TandemWithASpringToTheHousing) {
  const auto geometry = bearing::reference::angular_contact_218();
  auto spec = pair_spec(geometry, Arrangement::tandem, PreloadMethod::soft, 500.0);
  spec.spring_stiffness = 1e6;
  const auto set = compile_set(spec);
  const AxialCurve curve = axial_curve(set, -1500.0, 500.0, 41);
  const Transition* gap0 = find_transition(curve, "gapping", 0);
  ASSERT_NE(gap0, nullptr);
  // Both bearings unload together, when the load cancels the spring: F = −F_s(z*).
  const Transition* gap1 = find_transition(curve, "gapping", 1);
  ASSERT_NE(gap1, nullptr);
  EXPECT_NEAR(gap0->load, gap1->load, 1e-9 * std::abs(gap0->load));
  EXPECT_NEAR(gap0->load, -(1000.0 - 1e6 * gap0->deflection), 1e-6);
}

}  // namespace
}  // namespace raceway::statics
