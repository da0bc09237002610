// The elastomer connector (model::ViscoelasticElement, thesis ch. 7): the standard linear solid
// K*(ω) = K0 (K1 + iωc1)/(K0 + K1 + iωc1) realised with an internal state per DOF, checked
// against its closed forms: the steady harmonic force (magnitude and phase) and the energy its
// dashpot dissipates per cycle, π K″ x₀²; the roots of a mass on such a support (the cubic);
// several branches in parallel (Prony) with a Kelvin–Voigt part; the relaxed statics.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "raceway/model/equilibrium.hpp"
#include "raceway/model/modes.hpp"
#include "raceway/model/system.hpp"
#include "raceway/solver/integrator.hpp"
#include "support/constants.hpp"

namespace raceway::model {
namespace {

using ::raceway::test::constants::kTwoPi;

// The thesis' Viton 90 O-ring fit (Fig. 7.10): K0 = 7.0e7 N/m, K1 = 3.425e7 N/m, c1 = 14 300
// N s/m; τ = c1/(K0 + K1) = 0.137 ms, so 1 Hz–10 kHz spans the relaxed and glassy ends.
constexpr double kViton90K0 = 7.0e7, kViton90K1 = 3.425e7, kViton90C1 = 14300.0;

solver::Options elastomer_tight() {
  solver::Options o;
  o.relative_tolerance = 1e-12;
  o.absolute_tolerance = 1e-22;
  o.velocity_scale = 1.0;
  return o;
}

Body elastomer_fixed_body(const char* name, BodyKind kind = BodyKind::ground) {
  Body b;
  b.name = name;
  b.kind = kind;
  return b;
}

StandardSolidBranch sls_branch(int dof, double k0, double k1, double c1) {
  StandardSolidBranch br;
  br.series_stiffness[dof] = k0;
  br.parallel_stiffness[dof] = k1;
  br.damping[dof] = c1;
  return br;
}

ViscoelasticElement elastomer_between(int a, int b, int dof,
                                      std::vector<StandardSolidBranch> branches) {
  ViscoelasticElement e;
  e.name = "damper";
  e.body_a = a;
  e.body_b = b;
  e.active[dof] = true;
  e.branches = std::move(branches);
  return e;
}

struct HarmonicResult {
  std::complex<double> stiffness;  ///< fitted K′ + iK″ of the steady force
  double dissipated = 0.0;         ///< ∮ Σ c1 u̇² dt over one period [J]
};

// The shaker table (body A) moves the element's end as Δ = x₀ sin ωt against ground (body B),
// from rest and relaxed states. After the transient (e^{−t/τ} < 1e-11) the force is projected on
// sin and cos over whole periods (exact for a periodic signal sampled uniformly):
// f = K′ x₀ sin ωt + K″ x₀ cos ωt.
HarmonicResult harmonic_response(const ViscoelasticElement& element, double frequency, double x0) {
  const double omega = kTwoPi * frequency;
  System system;
  system.bodies = {elastomer_fixed_body("ground"), elastomer_fixed_body("table", BodyKind::base)};
  system.viscoelastic = {element};
  system.excitation = BaseExcitation::sine(frequency, -x0 * omega * omega);  // d = x₀ sin ωt
  system.excited = true;
  system.excitation_axis = 0;
  finalise(system);
  SystemData data = make_data(system);
  double tau = 0.0;
  for (const auto& br : element.branches)
    tau = std::max(tau, br.damping[0] / (br.series_stiffness[0] + br.parallel_stiffness[0]));
  const double period = 1.0 / frequency;
  const int settle = static_cast<int>(std::ceil(26.0 * tau / period));  // e^{−26} ≈ 5e-12
  constexpr int kSamples = 512;                                         // per period
  const int first = settle * kSamples, last = (settle + 1) * kSamples;  // one steady period
  double s = 0.0, c = 0.0, dissipated = 0.0;
  int index = 0;
  std::vector<double> ydot(static_cast<std::size_t>(system.state_size()));
  const auto outcome = solver::integrate(
      system, data, std::vector<double>(element.branches.size(), 0.0), 0.0, (settle + 1) * period,
      period / kSamples, elastomer_tight(), [&](double t, const std::vector<double>& y) {
        if (index >= first && index < last) {
          rhs(system, data, t, y.data(), ydot.data());
          const double f = data.viscoelastic_force[0][0];
          s += f * std::sin(omega * t);
          c += f * std::cos(omega * t);
          for (std::size_t j = 0; j < element.branches.size(); ++j)
            dissipated += element.branches[j].damping[0] * ydot[j] * ydot[j];
        }
        ++index;
        return true;
      });
  EXPECT_TRUE(outcome.complete) << outcome.message;
  HarmonicResult r;
  r.stiffness = {2.0 * s / (kSamples * x0), 2.0 * c / (kSamples * x0)};
  r.dissipated = dissipated * period / kSamples;
  return r;
}

TEST(Elastomer, ClosedFormOfTheStandardLinearSolid) {
  const ViscoelasticElement e =
      elastomer_between(1, 0, 0, {sls_branch(0, kViton90K0, kViton90K1, kViton90C1)});
  // Limits: relaxed K0 K1/(K0 + K1), glassy K0.
  EXPECT_NEAR(relaxed_stiffness(e, 0), kViton90K0 * kViton90K1 / (kViton90K0 + kViton90K1), 1e-6);
  EXPECT_NEAR(complex_stiffness(e, 0, 1e12).real(), kViton90K0, 1e-3 * kViton90K0);
  const double omega = 1234.0;
  const std::complex<double> iwc(0.0, omega * kViton90C1);
  const std::complex<double> expected =
      kViton90K0 * (kViton90K1 + iwc) / (kViton90K0 + kViton90K1 + iwc);
  EXPECT_LT(std::abs(complex_stiffness(e, 0, omega) - expected), 1e-12 * std::abs(expected));
}

// Thesis ch. 7 eq. for the single Voigt-in-series element, 1 Hz–10 kHz: the internal state
// gives K* to 1e-6 in magnitude and phase, and the dashpot dissipates π K″ x₀² per cycle.
TEST(Elastomer, InternalStateReproducesTheComplexStiffnessOneHertzToTenKilohertz) {
  const ViscoelasticElement e =
      elastomer_between(1, 0, 0, {sls_branch(0, kViton90K0, kViton90K1, kViton90C1)});
  const double x0 = 1e-5;
  for (double frequency : {1.0, 10.0, 100.0, 1000.0, 10000.0}) {
    const HarmonicResult r = harmonic_response(e, frequency, x0);
    const std::complex<double> expected = complex_stiffness(e, 0, kTwoPi * frequency);
    EXPECT_NEAR(std::abs(r.stiffness) / std::abs(expected), 1.0, 1e-6) << frequency << " Hz";
    EXPECT_NEAR(std::arg(r.stiffness), std::arg(expected), 1e-6) << frequency << " Hz";
    const double per_cycle = std::numbers::pi * expected.imag() * x0 * x0;
    EXPECT_NEAR(r.dissipated / per_cycle, 1.0, 1e-6) << frequency << " Hz";
  }
}

// Two branches (a Prony series, the thesis' suggestion for a better loss-factor fit) and a
// Kelvin–Voigt part: K* = k_e + iωc_e + Σ branches, energy per cycle π K″ x₀² from all dashpots.
TEST(Elastomer, PronyBranchesAndKelvinVoigtAddUp) {
  ViscoelasticElement e =
      elastomer_between(1, 0, 0, {sls_branch(0, 4e7, 1e7, 2e4), sls_branch(0, 2e7, 5e6, 800.0)});
  e.stiffness[0] = 3e6;
  e.damping[0] = 0.0;  // first without the KV dashpot: all the loss is in the branches
  const double x0 = 2e-6;
  for (double frequency : {30.0, 500.0, 4000.0}) {
    const HarmonicResult r = harmonic_response(e, frequency, x0);
    const std::complex<double> expected = complex_stiffness(e, 0, kTwoPi * frequency);
    EXPECT_LT(std::abs(r.stiffness - expected) / std::abs(expected), 1e-6) << frequency << " Hz";
    EXPECT_NEAR(r.dissipated / (std::numbers::pi * expected.imag() * x0 * x0), 1.0, 1e-6);
  }
  e.damping[0] = 50.0;
  const HarmonicResult r = harmonic_response(e, 500.0, x0);
  const std::complex<double> expected = complex_stiffness(e, 0, kTwoPi * 500.0);
  EXPECT_LT(std::abs(r.stiffness - expected) / std::abs(expected), 1e-6);
}

// A mass m on an SLS support to ground: m s² + K*(s) = 0 with K*(s) = K0 (K1 + c1 s)/(K0 + K1 +
// c1 s), i.e. the cubic m c1 s³ + m (K0 + K1) s² + K0 c1 s + K0 K1 = 0: one real root (the
// relaxation) and one complex pair, which `modes` must give from the augmented system.
TEST(Elastomer, ModesOfAMassOnAStandardLinearSolidSolveTheCubic) {
  const double mass = 0.8, k0 = kViton90K0, k1 = kViton90K1, c1 = kViton90C1;
  System system;
  Body body;
  body.name = "ring";
  body.mass = mass;
  body.state_index[0] = 0;
  system.bodies = {elastomer_fixed_body("ground"), body};
  system.viscoelastic = {elastomer_between(1, 0, 0, {sls_branch(0, k0, k1, c1)})};
  finalise(system);
  ASSERT_EQ(system.first_order_count, 1);
  EXPECT_EQ(state_label(system, 2), "damper.node.x");
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  const ModalAnalysis modal = modal_analysis(system, data, eq.displacement);
  ASSERT_EQ(modal.damped.size(), 1u);
  ASSERT_EQ(modal.real_roots.size(), 1u);
  const auto cubic = [&](std::complex<double> s) {
    return mass * c1 * s * s * s + mass * (k0 + k1) * s * s + k0 * c1 * s + k0 * k1;
  };
  const std::complex<double> pair = modal.damped[0].eigenvalue;
  const double scale = std::abs(mass * c1 * pair * pair * pair);
  EXPECT_LT(std::abs(cubic(pair)), 1e-7 * scale);
  EXPECT_LT(std::abs(cubic(modal.real_roots[0])), 1e-7 * scale);
  // Relaxed (undamped table): K0 K1/(K0 + K1).
  ASSERT_EQ(modal.modes.size(), 1u);
  const double relaxed = k0 * k1 / (k0 + k1);
  EXPECT_NEAR(modal.modes[0].frequency, std::sqrt(relaxed / mass) / kTwoPi,
              1e-6 * std::sqrt(relaxed / mass));
}

// Statics: under a weight and a preload the branches are relaxed (u = K0 Δ/(K0 + K1)), the
// element carries m g + p with its relaxed stiffness, and a run started there stays at rest.
TEST(Elastomer, StaticsSeeTheRelaxedStiffnessAndThePreload) {
  const double mass = 2.0, k0 = 1e6, k1 = 4e5, c1 = 200.0, ke = 1e5, preload = 30.0;
  System system;
  Body body;
  body.name = "ring";
  body.mass = mass;
  body.state_index[0] = 0;
  system.bodies = {elastomer_fixed_body("ground"), body};
  ViscoelasticElement e = elastomer_between(1, 0, 0, {sls_branch(0, k0, k1, c1)});
  e.stiffness[0] = ke;
  e.preload_force[0] = preload;
  system.viscoelastic = {e};
  system.gravity = {-9.81, 0.0, 0.0};
  finalise(system);
  SystemData data = make_data(system);
  const auto eq = static_equilibrium(system, data);
  // The element pushes the ring (body A) with −(K_r x + p); with gravity along −x the balance
  // is K_r x + p = −m g.
  const double relaxed = ke + k0 * k1 / (k0 + k1);
  const double x = (-mass * 9.81 - preload) / relaxed;
  ASSERT_EQ(eq.displacement.size(), 1u);
  EXPECT_NEAR(eq.displacement[0], x, 1e-9 * std::abs(x));
  EXPECT_NEAR(eq.first_order[0], k0 * x / (k0 + k1), 1e-9 * std::abs(x));
  std::vector<double> y = {eq.displacement[0], 0.0, eq.first_order[0]};
  std::vector<double> ydot(3);
  ASSERT_TRUE(rhs(system, data, 0.0, y.data(), ydot.data()));
  EXPECT_NEAR(ydot[1], 0.0, 1e-8);
  EXPECT_NEAR(ydot[2], 0.0, 1e-8 * std::abs(x) * k0 / c1);
}

TEST(Elastomer, BranchNeedsPositiveK0AndC1) {
  System system;
  Body body;
  body.name = "ring";
  body.mass = 1.0;
  body.state_index[0] = 0;
  system.bodies = {elastomer_fixed_body("ground"), body};
  system.viscoelastic = {elastomer_between(1, 0, 0, {sls_branch(0, 1e6, 1e5, 0.0)})};
  EXPECT_THROW(finalise(system), std::invalid_argument);
  system.viscoelastic = {elastomer_between(1, 0, 0, {sls_branch(0, 1e6, -1.0, 10.0)})};
  EXPECT_THROW(finalise(system), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::model
