// run_local: a pool of worker threads that take the next pending case index from an atomic
// counter (dynamic hand-out: a slow case holds up only its own thread), and the calling thread,
// which alone writes the journal and the snapshot (HDF5 and the journal need no locking then).
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "raceway/sweep/case_runner.hpp"
#include "raceway/sweep/dataset_file.hpp"
#include "raceway/sweep/executor.hpp"
#include "raceway/sweep/progress.hpp"

namespace raceway::sweep {

SweepSummary run_local(const config::SweepPlan& plan, const std::string& output,
                       const SweepOptions& options) {
  DatasetStore store(plan, output, options.restart);
  const std::vector<std::size_t> pending = store.pending();
  Progress progress(plan.case_count, store.resumed(), options.quiet);
  SweepSummary summary;
  summary.case_count = plan.case_count;
  summary.cases_resumed = store.resumed();

  std::size_t jobs = options.jobs > 0 ? static_cast<std::size_t>(options.jobs)
                                      : std::max(1u, std::thread::hardware_concurrency());
  jobs = std::max<std::size_t>(1, std::min(jobs, pending.size()));

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<CaseResult> finished;
  std::exception_ptr worker_error;

  auto work = [&] {
    try {
      while (!stop.load()) {
        const std::size_t k = next.fetch_add(1);
        if (k >= pending.size()) break;
        CaseResult r = run_case(plan, pending[k]);
        const std::lock_guard<std::mutex> lock(mutex);
        finished.push_back(std::move(r));
        ready.notify_one();
      }
    } catch (...) {  // run_case catches case errors; this is e.g. out of memory
      const std::lock_guard<std::mutex> lock(mutex);
      if (!worker_error) worker_error = std::current_exception();
      stop = true;
      ready.notify_one();
    }
  };
  std::vector<std::thread> threads;
  if (!pending.empty()) {
    for (std::size_t t = 0; t < jobs; ++t) threads.emplace_back(work);
  }
  auto join = [&] {
    stop = true;
    for (auto& t : threads) {
      if (t.joinable()) t.join();
    }
  };

  try {
    std::size_t recorded = 0;
    while (recorded < pending.size()) {
      std::deque<CaseResult> batch;
      {
        std::unique_lock<std::mutex> lock(mutex);
        ready.wait_for(lock, std::chrono::milliseconds(250),
                       [&] { return !finished.empty() || worker_error; });
        if (worker_error) std::rethrow_exception(worker_error);
        batch.swap(finished);
      }
      for (CaseResult& r : batch) {
        store.record(std::move(r));
        ++recorded;
      }
      progress.update(store.done(), store.failed());
      if (options.poll) options.poll();
    }
  } catch (...) {
    join();  // the journal holds what finished; a rerun resumes from it
    throw;
  }
  join();
  store.finish();
  progress.finish(store.done(), store.failed());
  summary.cases_done = store.done();
  summary.cases_failed = store.failed();
  summary.cases_run = pending.size();
  summary.wall_seconds = progress.elapsed();
  return summary;
}

}  // namespace raceway::sweep
