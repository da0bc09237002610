// Cost of the contact-mechanics and kinematics building blocks.
//
// The exact ellipticity solve is what a bearing model pays when it recomputes K at a new contact
// angle (thesis: K for every new contact angle); the dynamics layer is expected to tabulate it,
// so its cost decides how fine such a table can be at start-up.
#include <benchmark/benchmark.h>

#include "raceway/config/catalogue.hpp"
#include "raceway/contact/hertz_point.hpp"
#include "raceway/contact/line_contact.hpp"
#include "raceway/kinematics/frequencies.hpp"

namespace {

using namespace raceway;

void BM_EllipseExact(benchmark::State& state) {
  double F = 0.90;
  for (auto _ : state) {
    benchmark::DoNotOptimize(contact::ellipse_coefficients(F, contact::HertzMethod::exact));
    F = F < 0.95 ? F + 1e-6 : 0.90;  // defeat caching, stay in the ball-bearing range
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EllipseExact);

void BM_EllipseHamrockBrewe(benchmark::State& state) {
  double F = 0.90;
  for (auto _ : state) {
    benchmark::DoNotOptimize(contact::ellipse_coefficients(F, contact::HertzMethod::hamrock_brewe));
    F = F < 0.95 ? F + 1e-6 : 0.90;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EllipseHamrockBrewe);

void BM_BallRaceContactsAtAngle(benchmark::State& state) {
  const auto& bearing = *config::Catalogue::builtin().find("Harris 218 angular contact");
  double angle = 0.6;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        contact::ball_race_contacts(bearing, angle, contact::HertzMethod::exact));
    angle = angle < 0.8 ? angle + 1e-6 : 0.6;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BallRaceContactsAtAngle);

void BM_PointContactEvaluate(benchmark::State& state) {
  const auto& bearing = *config::Catalogue::builtin().find("Harris 218 angular contact");
  const auto contacts = contact::ball_race_contacts(bearing, 0.7, contact::HertzMethod::exact);
  double load = 100.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(contact::evaluate(contacts.inner, load));
    load = load < 5000.0 ? load + 0.5 : 100.0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PointContactEvaluate);

void BM_DefectFrequencies(benchmark::State& state) {
  const auto& bearing = *config::Catalogue::builtin().find("SKF 6205-2RS JEM");
  double speed = 30.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kinematics::defect_frequencies(bearing, speed));
    speed += 1e-3;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DefectFrequencies);

}  // namespace
