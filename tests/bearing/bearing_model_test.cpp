// Bearing layer: element deflection law, K(α) table, analytic Jacobian vs central finite
// differences, roller slicing, azimuth shift, surface clearance, one-sided grooves.
#include "raceway/bearing/bearing_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "raceway/bearing/reference_bearings.hpp"
#include "raceway/contact/hertz_point.hpp"
#include "raceway/contact/line_contact.hpp"
#include "support/bearing_jacobian.hpp"
#include "support/constants.hpp"

namespace raceway::bearing {
namespace {

using ::raceway::test::finite_difference_jacobian;
using ::raceway::test::relative_difference;
using ::raceway::test::constants::kPi;
constexpr double kDeg = kPi / 180.0;

// Smallest |δ| over elements (and slices): central differences need every contact to stay on
// one side of δ = 0 within the step.
double closest_to_contact_onset(const BearingModel& model, const Vector5& u) {
  BearingData data = make_data(model);
  evaluate(model, u, {}, data);
  double closest = 1e300;
  const auto& values = model.law == ElementLaw::roller ? data.slice_deflection : data.deflection;
  for (double d : values) closest = std::min(closest, std::abs(d));
  return closest;
}

struct JacobianCase {
  const char* name;
  geometry::BearingGeometry geometry;
  StiffnessAngle stiffness_angle;
  Vector5 u;
  bool expect_some_unloaded;
};

std::vector<JacobianCase> jacobian_cases() {
  Vector5 axial_tilted, combined_partly, dgbb_partly, roller_tilted, acbb_combined;
  axial_tilted << 2e-6, -1e-6, 30e-6, 1e-5, -2e-5;
  combined_partly << 40e-6, 10e-6, 12e-6, 2e-5, 5e-5;
  dgbb_partly << 25e-6, -8e-6, 6e-6, -3e-5, 1e-5;
  roller_tilted << 30e-6, 5e-6, 0.0, 2e-4, -4e-4;
  acbb_combined << 30e-6, 0.0, 21e-6, 0.0, 1e-4;
  return {
      {"acbb_all_loaded_actual_K", reference::angular_contact_218(), StiffnessAngle::actual,
       axial_tilted, false},
      {"acbb_partly_loaded_actual_K", reference::angular_contact_218(), StiffnessAngle::actual,
       combined_partly, true},
      {"acbb_partly_loaded_free_K", reference::angular_contact_218(), StiffnessAngle::free,
       acbb_combined, true},
      {"dgbb_clearance_partly_loaded", reference::deep_groove_209(), StiffnessAngle::actual,
       dgbb_partly, true},
      {"roller_tilted_partly_loaded", reference::cylindrical_roller_rail(10e-6),
       StiffnessAngle::actual, roller_tilted, true},
  };
}

TEST(BearingJacobian, EqualsCentralFiniteDifferenceTo1e6Relative) {
  for (const auto& c : jacobian_cases()) {
    SCOPED_TRACE(c.name);
    ModelOptions options;
    options.stiffness_angle = c.stiffness_angle;
    const BearingModel model = compile(c.geometry, options);
    BearingData data = make_data(model);
    evaluate(model, c.u, {}, data);
    const int Z = model.element_count;
    if (c.expect_some_unloaded) {
      EXPECT_GT(data.loaded_elements, 0);
      EXPECT_LT(data.loaded_elements, Z) << "case meant to be partly unloaded";
    } else {
      EXPECT_EQ(data.loaded_elements, Z);
    }
    const double h = 1e-10;
    // Finite differences are only meaningful if no contact crosses δ = 0 within the step.
    ASSERT_GT(closest_to_contact_onset(model, c.u), 1e3 * h);
    const Matrix5 fd = finite_difference_jacobian(model, c.u, h);
    const double error = relative_difference(data.stiffness, fd, model.length_scale);
    std::printf("[ measured ] %s: Jacobian vs finite difference %.3g relative, %d of %d loaded\n",
                c.name, error, data.loaded_elements, Z);
    EXPECT_LT(error, 1e-6) << "analytic\n" << data.stiffness << "\nfinite difference\n" << fd;
  }
}

TEST(BearingJacobian, SymmetricWhenKIsConstant) {
  // With K held at α₀ the forces derive from the strain energy: ∂F/∂u is a Hessian.
  ModelOptions options;
  options.stiffness_angle = StiffnessAngle::free;
  const BearingModel model = compile(reference::angular_contact_218(), options);
  BearingData data = make_data(model);
  Vector5 u;
  u << 30e-6, -10e-6, 25e-6, 4e-5, 6e-5;
  evaluate(model, u, {}, data);
  const Matrix5& J = data.stiffness;
  EXPECT_LT(relative_difference(J, J.transpose(), model.length_scale), 1e-13);
}

TEST(BearingEnergy, ForcesAreTheGradientOfTheStrainEnergyForConstantK) {
  ModelOptions options;
  options.stiffness_angle = StiffnessAngle::free;
  const BearingModel model = compile(reference::deep_groove_209(0.0), options);
  BearingData data = make_data(model);
  Vector5 u;
  u << 20e-6, 5e-6, 8e-6, 1e-5, -2e-5;
  evaluate(model, u, {}, data);
  const Vector5 force = data.force;
  const double h = 1e-11;
  for (int j = 0; j < 5; ++j) {
    const double step = j >= 3 ? h / model.length_scale : h;
    Vector5 plus = u, minus = u;
    plus[j] += step;
    minus[j] -= step;
    evaluate(model, plus, {}, data, output_forces);
    const double e_plus = data.energy;
    evaluate(model, minus, {}, data, output_forces);
    const double gradient = (e_plus - data.energy) / (2.0 * step);
    const double scale = j >= 3 ? model.length_scale : 1.0;
    EXPECT_NEAR(gradient / scale, force[j] / scale, 1e-6 * force.head<3>().norm()) << "dof " << j;
  }
}

TEST(StiffnessTable, AgreesWithTheContactLayerAtAnyAngle) {
  // The hot loop interpolates K(cos α); the contact layer solves the elliptic integrals exactly.
  const auto geometry = reference::angular_contact_218();
  const BearingModel model = compile(geometry);
  double worst = 0.0;
  for (double degrees = 0.0; degrees <= 89.5; degrees += 0.37) {
    const double alpha = degrees * kDeg;
    const double direct = contact::ball_race_contacts(geometry, alpha, contact::HertzMethod::exact)
                              .stiffness_constant_series;
    const double table = ball_stiffness_constant(model, std::cos(alpha));
    worst = std::max(worst, std::abs(table / direct - 1.0));
  }
  EXPECT_LT(worst, 1e-12);  // measured 1.1e-14
  EXPECT_NEAR(
      ball_stiffness_constant(model, std::cos(geometry.contact_angle)) / model.stiffness_constant,
      1.0, 1e-12);
}

TEST(StiffnessTable, SlopeMatchesFiniteDifference) {
  const BearingModel model = compile(reference::deep_groove_209());
  for (double c : {0.2, 0.5, 0.8, 0.95}) {
    double slope = 0.0;
    ball_stiffness_constant(model, c, &slope);
    const double h = 1e-6;
    const double fd =
        (ball_stiffness_constant(model, c + h) - ball_stiffness_constant(model, c - h)) / (2.0 * h);
    EXPECT_NEAR(slope, fd, 1e-6 * std::abs(fd)) << "c = " << c;
  }
}

TEST(BallDeflection, ZeroClearanceRadialShiftGivesXCosPsiExactly) {
  // s = √(0² + (A + x cos ψ)²) = A + x cos ψ: δ_j = x cos ψ_j, α_j = 0 (DESIGN.md §2).
  const BearingModel model = compile(reference::deep_groove_209(0.0));
  BearingData data = make_data(model);
  Vector5 u = Vector5::Zero();
  u[0] = 17e-6;
  evaluate(model, u, {}, data);
  for (int j = 0; j < model.element_count; ++j) {
    const double expected = u[0] * model.cos_azimuth[j];
    EXPECT_NEAR(data.deflection[j], expected, 1e-18);
    EXPECT_EQ(data.contact_angle[j], 0.0);
    const double positive = std::max(expected, 0.0);
    EXPECT_NEAR(data.load[j], model.stiffness_constant * std::pow(positive, 1.5),
                1e-12 * model.stiffness_constant * std::pow(u[0], 1.5));
  }
}

TEST(BallDeflection, ClearanceIsTakenUpBeforeLoad) {
  const double clearance = 15e-6;
  const BearingModel model = compile(reference::deep_groove_209(clearance));
  BearingData data = make_data(model);
  Vector5 u = Vector5::Zero();
  u[0] = 0.999 * clearance / 2.0;
  evaluate(model, u, {}, data);
  EXPECT_EQ(data.loaded_elements, 0);
  EXPECT_EQ(data.force.norm(), 0.0);
  u[0] = clearance / 2.0 + 1e-6;  // only the ball at ψ = 0 touches
  evaluate(model, u, {}, data);
  EXPECT_EQ(data.loaded_elements, 1);
  EXPECT_NEAR(data.deflection[0], 1e-6, 1e-15);
}

TEST(BallDeflection, FreeContactAngleFromClearanceAfterAxialShift) {
  // Deep groove with P_d: a pure axial shift u_z = A sin α₀ closes every contact at α₀ with
  // cos α₀ = 1 − P_d/(2A) (Harris eq. 2.9).
  const auto geometry = reference::deep_groove_209(15e-6);
  const BearingModel model = compile(geometry);
  const double A = geometry::groove_centre_distance(geometry);
  const double alpha0 = std::acos(1.0 - geometry.diametral_clearance / (2.0 * A));
  EXPECT_NEAR(model.free_contact_angle, alpha0, 1e-15);
  EXPECT_NEAR(axial_contact_onset(model, +1), A * std::sin(alpha0), 1e-18);
  EXPECT_NEAR(axial_contact_onset(model, -1), -A * std::sin(alpha0), 1e-18);
  BearingData data = make_data(model);
  Vector5 u = Vector5::Zero();
  u[2] = axial_contact_onset(model, +1);
  evaluate(model, u, {}, data);
  for (int j = 0; j < model.element_count; ++j) {
    EXPECT_NEAR(data.deflection[j], 0.0, 1e-18);
    EXPECT_NEAR(data.contact_angle[j], alpha0, 1e-12);
  }
}

TEST(BallDeflection, AngularContactGrooveHasOneShoulder) {
  // Pushing the inner ring far to −z would put the balls against a shoulder that an
  // angular-contact bearing does not have: no load, whatever δ says.
  const BearingModel model = compile(reference::angular_contact_218());
  BearingData data = make_data(model);
  Vector5 u = Vector5::Zero();
  u[2] = -2.0 * model.groove_centre_axial - 20e-6;
  evaluate(model, u, {}, data);
  EXPECT_GT(data.deflection[0], 0.0);  // the full-groove geometry would overlap
  EXPECT_EQ(data.loaded_elements, 0);
  EXPECT_EQ(data.force.norm(), 0.0);
}

TEST(BallDeflection, ExtraClearanceReducesTheDeflectionOfThatElement) {
  const BearingModel model = compile(reference::deep_groove_209(0.0));
  BearingData data = make_data(model);
  Vector5 u = Vector5::Zero();
  u[0] = 20e-6;
  std::vector<double> extra(static_cast<size_t>(model.element_count), 0.0);
  extra[0] = 3e-6;  // e.g. an undersized ball
  evaluate(model, u, extra, data);
  EXPECT_NEAR(data.deflection[0], 17e-6, 1e-17);
  EXPECT_NEAR(data.deflection[1], u[0] * model.cos_azimuth[1], 1e-17);
  std::vector<double> wrong_size(3, 0.0);
  EXPECT_THROW(evaluate(model, u, wrong_size, data), std::invalid_argument);
}

TEST(BallDeflection, AzimuthShiftOfOnePitchRelabelsTheElements) {
  const BearingModel model = compile(reference::angular_contact_218());
  BearingData a = make_data(model), b = make_data(model);
  Vector5 u;
  u << 25e-6, 7e-6, 20e-6, 1e-5, 3e-5;
  evaluate(model, u, {}, a);
  evaluate(model, u, {}, b, output_all, 2.0 * kPi / model.element_count);
  EXPECT_LT((a.force - b.force).norm(), 1e-9 * a.force.norm());
  for (int j = 0; j + 1 < model.element_count; ++j) {
    EXPECT_NEAR(b.load[j], a.load[j + 1], 1e-9 * a.load[j + 1] + 1e-12);
  }
}

TEST(RollerSlices, UniformDeflectionGivesTheWholeRollerPalmgrenLaw) {
  const auto geometry = reference::cylindrical_roller_rail(0.0);
  const BearingModel model = compile(geometry);
  BearingData data = make_data(model);
  Vector5 u = Vector5::Zero();
  u[0] = 30e-6;
  evaluate(model, u, {}, data);
  const double K = contact::roller_race_contacts(geometry).stiffness_constant_series;
  const double delta = u[0];  // roller at ψ = 0
  EXPECT_NEAR(data.load[0] / (K * std::pow(delta, 10.0 / 9.0)), 1.0, 1e-13);
  EXPECT_EQ(data.force[2], 0.0);  // a roller carries no axial force
  EXPECT_EQ(data.stiffness.row(2).norm() + data.stiffness.col(2).norm(), 0.0);
}

TEST(RollerSlices, TiltLoadsTheRollerUnevenly) {
  const BearingModel model = compile(reference::cylindrical_roller_rail(0.0));
  BearingData data = make_data(model);
  Vector5 u = Vector5::Zero();
  u[0] = 20e-6;
  u[4] = 5e-4;  // θy: the roller at ψ = 0 is pressed more at +z (δ_k = x + z_k θy)
  evaluate(model, u, {}, data);
  const int n = model.slice_count;
  for (int k = 1; k < n; ++k) EXPECT_GT(data.slice_load[k], data.slice_load[k - 1]);
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(data.slice_deflection[k], u[0] + model.slice_position[k] * u[4], 1e-18);
  }
  // The moment My = Σ q z_k cos ψ of that uneven load (ψ = 0 roller only loaded here? no: check
  // the bearing total against the sum over all slices).
  double my = 0.0;
  for (int j = 0; j < model.element_count; ++j) {
    for (int k = 0; k < n; ++k) {
      my += data.slice_load[j * n + k] * model.slice_position[k] * model.cos_azimuth[j];
    }
  }
  EXPECT_NEAR(data.force[4], my, 1e-12 * std::abs(my));
  EXPECT_GT(data.force[4], 0.0);
}

TEST(BearingModel, RejectsGeometriesItCannotRepresent) {
  auto roller = reference::cylindrical_roller_rail();
  ModelOptions options;
  options.roller_slices = 0;
  EXPECT_THROW(compile(roller, options), std::invalid_argument);
  auto ball = reference::deep_groove_209();
  ball.diametral_clearance = 2.0 * geometry::groove_centre_distance(ball);
  EXPECT_THROW(compile(ball), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::bearing
