// How accurate a run is (docs/case_file.md "Accuracy", issue 12): the error metric of a run
// against a tighter one, and the check that every displacement signal's vibration is resolved
// by the tolerance in force.
//
// Error metric (used by `raceway run --check-accuracy` and bench/end_to_end.py): for each
// displacement signal (a body DOF, or its motion relative to the base), over the second half of
// the run, the largest pointwise difference from the reference divided by the reference's
// peak-to-peak there.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "raceway/io/results_file.hpp"
#include "raceway/model/system.hpp"
#include "raceway/solver/integrator.hpp"

namespace raceway::run {

/// Indices of the displacement channels (absolute, and relative to the base) of a recorder.
std::vector<std::size_t> displacement_channels(const std::vector<io::Channel>& channels);

/// The columns of some channels over the second half [t_half, end] of a run.
class SecondHalf {
 public:
  SecondHalf(std::vector<std::size_t> columns, double duration);
  /// Keep row at time t when t ≥ duration / 2.
  void add(double t, std::span<const double> row);
  const std::vector<std::size_t>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& values() const { return values_; }

 private:
  std::vector<std::size_t> columns_;
  double start_;
  std::vector<std::vector<double>> values_;
};

struct SignalError {
  std::string signal;
  std::string unit;
  double peak_to_peak = 0.0;    ///< of the reference over the second half
  double max_difference = 0.0;  ///< largest |run − reference| there
  double relative = 0.0;        ///< max_difference / peak_to_peak (0 when both are constant)
};

/// Error of `run` against `reference` (same columns and samples; throws std::invalid_argument
/// otherwise), one entry per column, in order.
std::vector<SignalError> compare(const std::vector<io::Channel>& channels, const SecondHalf& run,
                                 const SecondHalf& reference);

/// For runs whose trajectories do not converge pointwise (gapping, random input, pits): per
/// column, the largest relative difference of the RMS about the mean and of the amplitudes of the
/// reference's three strongest spectrum lines (Hann window, compared at the same bin ±1) over the
/// second half. `relative` holds that largest difference, `max_difference` the RMS difference.
std::vector<SignalError> compare_statistics(const std::vector<io::Channel>& channels,
                                            const SecondHalf& run, const SecondHalf& reference,
                                            double sample_rate);

/// False for the cases whose trajectories do not converge pointwise as the tolerance shrinks
/// (gaps, random or measured base input, pits): their accuracy is read from statistics.
bool converges_pointwise(const model::System& system);

/// The same solver options with every tolerance `factor` times tighter (RK4: the step, default
/// output_interval / 20, shorter by factor^{1/4}, i.e. a factor smaller error of a 4th-order
/// method).
solver::Options tightened(const solver::Options& options, double output_interval,
                          double factor = 100.0);

/// One message per displacement signal whose vibration (peak-to-peak over the second half) is
/// not zero but below 100 × the absolute tolerance in force (the floor of vibration control):
/// the integrator cannot resolve it.
std::vector<std::string> dynamic_range_warnings(const std::vector<io::Channel>& channels,
                                                const SecondHalf& record,
                                                const solver::Options& options);

}  // namespace raceway::run
