// Sweep throughput (issue 7): cases per second of a small thesis speed sweep — 16 cases of the
// 2-DOF thesis shaft (examples/thesis_2dof.toml), 0.1 s simulated each at 20 kHz, speeds
// 1000–16 000 rpm, peak-to-peak and BPF amplitude of x per case — run with run_local on 1 and 2
// worker threads, journal and HDF5 snapshot included. items_per_second = cases per second; the
// parallel efficiency is (cases/s with N workers) / (N × cases/s with 1), reported as the
// counter `efficiency` of the 2-worker run against the 1-worker run of the same process.
// Files go to $TMPDIR (default /tmp).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "raceway/sweep/executor.hpp"
#include "raceway/sweep/sweep_plan.hpp"

namespace {

const raceway::config::SweepPlan& bench_plan() {
  static const raceway::config::SweepPlan plan = raceway::sweep::read_sweep_text(
      std::string("[sweep]\nbase = \"") + RACEWAY_SOURCE_DIR + R"(/examples/thesis_2dof.toml"
[[sweep.axis]]
key = "simulation.duration"
values = ["0.1 s"]
[[sweep.axis]]
key = "body[0].speed.speed"
linspace = ["1000 rpm", "16000 rpm", 16]
[[sweep.output]]
type = "peak_to_peak"
signal = "shaft.x"
skip = "0.05 s"
[[sweep.output]]
type = "amplitude"
signal = "shaft.x"
frequency = "bpf"
bearing = "front"
skip = "0.05 s"
)",
      (std::filesystem::temp_directory_path() / "raceway_sweep_bench.toml").string());
  return plan;
}

double single_worker_rate = 0.0;  // cases/s of the 1-worker run, for the efficiency

void BM_SweepThesisSpeed(benchmark::State& state) {
  const auto& plan = bench_plan();
  const std::string out =
      (std::filesystem::temp_directory_path() / "raceway_sweep_bench.h5").string();
  raceway::sweep::SweepOptions options;
  options.jobs = static_cast<int>(state.range(0));
  options.quiet = true;
  options.restart = true;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto summary = raceway::sweep::run_local(plan, out, options);
    seconds += summary.wall_seconds;
    benchmark::DoNotOptimize(summary.cases_done);
  }
  const double cases = double(state.iterations()) * double(plan.case_count);
  state.SetItemsProcessed(static_cast<int64_t>(cases));
  const double rate = cases / seconds;
  state.counters["cases_per_s"] = rate;
  if (options.jobs == 1) single_worker_rate = rate;
  if (options.jobs > 1 && single_worker_rate > 0.0) {
    state.counters["efficiency"] = rate / (options.jobs * single_worker_rate);
  }
  std::filesystem::remove(out);
}
BENCHMARK(BM_SweepThesisSpeed)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
