// Time integration of a model::System (DESIGN.md §1 layer 9): SUNDIALS wrapped once, here.
//
// Methods: ARKODE ERKStep adaptive explicit Runge–Kutta (default), ARKODE ARKStep implicit
// (DIRK, dense Newton) and CVODE BDF for stiff systems (the rail case's 1e8 N s/m wheel–rail
// damper), and fixed-step classic RK4 to reproduce the thesis' method. Results are taken at a
// fixed output rate from the integrator's dense output (ARK_NORMAL / CV_NORMAL), independent
// of its internal steps. Every SUNDIALS return code is checked; the right-hand side returns a
// positive (recoverable) code on a non-finite value so the integrator can cut the step, and the
// run stops with a clear message on NaN, step-size collapse or runaway displacement.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "raceway/model/system.hpp"

namespace raceway::solver {

enum class Method { arkode_explicit, arkode_implicit, cvode_bdf, rk4 };

/// Config spelling: "arkode", "arkode_implicit", "cvode", "rk4".
const char* method_name(Method method);

struct Options {
  Method method = Method::arkode_explicit;
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-10;  ///< on displacements [m] (rotations [rad] alike)
  /// Velocities get absolute_tolerance × velocity_scale [1/s] as their absolute tolerance.
  double velocity_scale = 1e3;
  double fixed_step = 0.0;  ///< RK4 step [s]; 0 = output interval / 20
  long max_steps = 100000000;
  /// A displacement beyond this is a runaway (e.g. the shaft left its bearings) [m].
  double runaway_displacement = 0.1;
};

struct Statistics {
  long steps = 0;
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  double last_step = 0.0;  ///< [s]
};

struct Outcome {
  bool complete = false;  ///< reached the end time
  std::string message;    ///< why it stopped early ("" when complete)
  double end_time = 0.0;  ///< last output time written [s]
  Statistics statistics;
};

/// Called at t0 and at every output time with the state y (2n + m). Return false to stop.
using Observer = std::function<bool(double t, const std::vector<double>& y)>;

/// Integrate from (t0, y0) over `duration`, calling `observe` every `output_interval`.
/// Never throws for a diverging run: the Outcome says what happened.
Outcome integrate(const model::System& system, model::SystemData& data, std::vector<double> y0,
                  double t0, double duration, double output_interval, const Options& options,
                  const Observer& observe);

}  // namespace raceway::solver
