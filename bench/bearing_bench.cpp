// Bearing layer hot loop (DESIGN.md §5: a few ns per rolling element per right-hand side):
// bearing::evaluate for a ball and a roller bearing, forces only and with the 5×5 Jacobian.
// Counters: elements/s (rolling elements evaluated per second) and, for rollers, slices/s.
#include <benchmark/benchmark.h>

#include "raceway/bearing/bearing_model.hpp"
#include "raceway/bearing/reference_bearings.hpp"

namespace {

using raceway::bearing::BearingModel;
using raceway::bearing::Vector5;

void run(benchmark::State& state, const BearingModel& model, const Vector5& u, unsigned outputs) {
  auto data = raceway::bearing::make_data(model);
  double shift = 0.0;
  for (auto _ : state) {
    // A changing cage angle, as in a dynamics run (one sincos per call).
    shift += 1e-3;
    raceway::bearing::evaluate(model, u, {}, data, outputs, shift);
    benchmark::DoNotOptimize(data.force.data());
    benchmark::DoNotOptimize(data.stiffness.data());
    benchmark::ClobberMemory();
  }
  const double elements = static_cast<double>(state.iterations()) * model.element_count;
  state.counters["elements/s"] = benchmark::Counter(elements, benchmark::Counter::kIsRate);
  if (model.law == raceway::bearing::ElementLaw::roller) {
    state.counters["slices/s"] =
        benchmark::Counter(elements * model.slice_count, benchmark::Counter::kIsRate);
  }
}

// Angular-contact 218 (16 balls), combined load, K at each element's actual contact angle.
void BM_BallForces(benchmark::State& state) {
  static const BearingModel model =
      raceway::bearing::compile(raceway::bearing::reference::angular_contact_218());
  Vector5 u;
  u << 30e-6, 10e-6, 25e-6, 2e-5, 4e-5;
  run(state, model, u, raceway::bearing::output_forces);
}
void BM_BallForcesJacobian(benchmark::State& state) {
  static const BearingModel model =
      raceway::bearing::compile(raceway::bearing::reference::angular_contact_218());
  Vector5 u;
  u << 30e-6, 10e-6, 25e-6, 2e-5, 4e-5;
  run(state, model, u, raceway::bearing::output_jacobian);
}
void BM_BallForcesJacobianFreeK(benchmark::State& state) {
  raceway::bearing::ModelOptions options;
  options.stiffness_angle = raceway::bearing::StiffnessAngle::free;
  static const BearingModel model =
      raceway::bearing::compile(raceway::bearing::reference::angular_contact_218(), options);
  Vector5 u;
  u << 30e-6, 10e-6, 25e-6, 2e-5, 4e-5;
  run(state, model, u, raceway::bearing::output_jacobian);
}

// Rail axle cylindrical roller bearing (12 rollers × 20 slices), radial load and tilt.
void BM_RollerForces(benchmark::State& state) {
  static const BearingModel model =
      raceway::bearing::compile(raceway::bearing::reference::cylindrical_roller_rail(20e-6));
  Vector5 u;
  u << 40e-6, 5e-6, 0.0, 1e-4, 2e-4;
  run(state, model, u, raceway::bearing::output_forces);
}
void BM_RollerForcesJacobian(benchmark::State& state) {
  static const BearingModel model =
      raceway::bearing::compile(raceway::bearing::reference::cylindrical_roller_rail(20e-6));
  Vector5 u;
  u << 40e-6, 5e-6, 0.0, 1e-4, 2e-4;
  run(state, model, u, raceway::bearing::output_jacobian);
}

// The same bearing with ball speed effects at 10 000 rpm (bearing/high_speed.hpp): one warm-
// started Newton solve per ball per call.
void BM_BallForcesSpeedEffects(benchmark::State& state) {
  raceway::bearing::ModelOptions options;
  options.speed_effects = true;
  options.ring_speed = 10000.0 * 3.14159265358979323846 / 30.0;
  static const BearingModel model =
      raceway::bearing::compile(raceway::bearing::reference::angular_contact_218(), options);
  Vector5 u;
  u << 30e-6, 10e-6, 25e-6, 2e-5, 4e-5;
  run(state, model, u, raceway::bearing::output_forces);
}

BENCHMARK(BM_BallForces);
BENCHMARK(BM_BallForcesSpeedEffects);
BENCHMARK(BM_BallForcesJacobian);
BENCHMARK(BM_BallForcesJacobianFreeK);
BENCHMARK(BM_RollerForces);
BENCHMARK(BM_RollerForcesJacobian);

}  // namespace
