// The sweep dataset: threaded runs give the serial result bit for bit, a journal resumes an
// interrupted sweep without running a case twice, a torn last journal line is dropped, a journal
// of another sweep is refused, and the layout is the documented one.
#include "raceway/sweep/dataset_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "raceway/core/error.hpp"
#include "raceway/sweep/executor.hpp"
#include "raceway/sweep/sweep_plan.hpp"
#include "support/same_bits.hpp"
#include "support/scratch_directory.hpp"
#include "support/test_paths.hpp"

namespace raceway::test {
namespace {

const std::string kSourceTree = RACEWAY_SOURCE_DIR;

// Six short thesis cases (0.03 s each), three of which diverge: the shaft is
// released at 100 km/s and leaves its bearings (the runaway limit).
std::string sweep_text() {
  return "[sweep]\nbase = \"" + kSourceTree + R"(/examples/thesis_2dof.toml"
[[sweep.axis]]
key = "simulation.duration"
values = ["0.03 s"]
[[sweep.axis]]
key = "body[0].initial"
values = [{x = "0 m"}, {velocity_x = "1e5 m/s"}]
labels = ["at rest", "kicked"]
label = "start"
[[sweep.axis]]
key = "body[0].speed.speed"
linspace = ["2000 rpm", "6000 rpm", 3]
[[sweep.output]]
name = "x_rms"
type = "rms"
signal = "shaft.x"
skip = "0.01 s"
[[sweep.output]]
type = "max_element_load"
bearing = "front"
[sweep.record]
signals = ["shaft.y"]
)";
}

sweep::SweepOptions options(int jobs) {
  sweep::SweepOptions o;
  o.jobs = jobs;
  o.quiet = true;
  return o;
}

TEST(SweepDataset, ThreadsGiveTheSerialResultBitForBitWithTheDocumentedLayout) {
  ScratchDirectory dir;
  const auto plan = sweep::read_sweep_text(sweep_text(), dir.file("s.toml"));
  ASSERT_EQ(plan.case_count, 6u);
  const auto serial = sweep::run_local(plan, dir.file("serial.h5"), options(1));
  const auto threaded = sweep::run_local(plan, dir.file("threaded.h5"), options(2));
  EXPECT_EQ(serial.cases_run, 6u);
  EXPECT_EQ(serial.cases_failed, 3u);
  EXPECT_EQ(threaded.cases_failed, 3u);
  EXPECT_FALSE(std::filesystem::exists(dir.file("serial.h5.journal")));  // removed when complete
  const auto a = sweep::read_dataset(dir.file("serial.h5"));
  const auto b = sweep::read_dataset(dir.file("threaded.h5"));
  ASSERT_EQ(a.outputs.size(), 2u);
  for (const auto& [name, values] : a.outputs) {
    EXPECT_TRUE(same_bits(values, b.outputs.at(name))) << name;
  }
  EXPECT_TRUE(same_bits(a.signals.at("shaft.y")[0], b.signals.at("shaft.y")[0]));
  // Layout.
  EXPECT_EQ(a.numeric_attributes.at("complete"), 1.0);
  EXPECT_EQ(a.numeric_attributes.at("case_count"), 6.0);
  EXPECT_EQ(a.numeric_attributes.at("cases_done"), 6.0);
  EXPECT_EQ(a.numeric_attributes.at("cases_failed"), 3.0);
  EXPECT_EQ(a.text_attributes.at("combination"), "grid");
  EXPECT_EQ(a.text_attributes.at("sweep_text"), plan.text);
  EXPECT_EQ(a.text_attributes.at("base_case_text"), plan.base_text);
  EXPECT_EQ(a.parameters.at("body[0].speed.speed"),
            (std::vector<double>{2000, 4000, 6000, 2000, 4000, 6000}));
  EXPECT_EQ(a.parameter_units.at("body[0].speed.speed"), "rpm");
  EXPECT_EQ(a.parameter_texts.at("body[0].initial").size(), 6u);
  EXPECT_EQ(a.labels.at("start")[3], "kicked");
  EXPECT_EQ(a.output_units.at("x_rms"), "m");
  EXPECT_EQ(a.output_units.at("front.max_element_load"), "N");
  EXPECT_EQ(a.status, (std::vector<int>{1, 1, 1, 2, 2, 2}));
  for (int i = 3; i < 6; ++i) {
    EXPECT_TRUE(std::isnan(a.outputs.at("x_rms")[i]));
    EXPECT_NE(a.message[i].find("stopped at t ="), std::string::npos) << a.message[i];
    EXPECT_TRUE(std::isnan(a.signals.at("shaft.y")[i].back()));  // NaN after the divergence
  }
  EXPECT_EQ(a.signals.at("shaft.y")[0].size(), plan.record_samples);
  EXPECT_EQ(a.case_text[4], plan.case_text(4));
}

TEST(SweepDataset, ResumeSkipsJournaledCasesAndDropsATornLine) {
  ScratchDirectory dir;
  const auto plan = sweep::read_sweep_text(sweep_text(), dir.file("s.toml"));
  const std::string out = dir.file("resumed.h5");
  // An interrupted sweep: cases 1 and 4 journaled, case 2 torn mid-line by a kill.
  std::vector<sweep::CaseResult> first = {sweep::run_case(plan, 1), sweep::run_case(plan, 4)};
  {
    sweep::DatasetStore store(plan, out, false);
    for (const auto& r : first) store.record(r);
  }
  {
    std::ofstream journal(out + ".journal", std::ios::app | std::ios::binary);
    const std::string line = sweep::encode(sweep::run_case(plan, 2));
    journal << line.substr(0, line.size() / 2);
  }
  const auto snapshot = sweep::read_dataset(out);  // the interrupted file is readable
  EXPECT_EQ(snapshot.numeric_attributes.at("complete"), 0.0);
  const auto summary = sweep::run_local(plan, out, options(2));
  EXPECT_EQ(summary.cases_resumed, 2u);
  EXPECT_EQ(summary.cases_run, 4u);  // 0, 2, 3, 5: the torn case 2 runs again, 1 and 4 do not
  const auto resumed = sweep::read_dataset(out);
  // Cases 1 and 4 keep the wall time of their first run: they were not run again.
  EXPECT_EQ(resumed.wall_seconds[1], first[0].wall_seconds);
  EXPECT_EQ(resumed.wall_seconds[4], first[1].wall_seconds);
  sweep::run_local(plan, dir.file("straight.h5"), options(1));
  const auto straight = sweep::read_dataset(dir.file("straight.h5"));
  for (const auto& [name, values] : straight.outputs) {
    EXPECT_TRUE(same_bits(values, resumed.outputs.at(name))) << name;
  }
  EXPECT_EQ(straight.status, resumed.status);
  EXPECT_EQ(resumed.numeric_attributes.at("complete"), 1.0);
}

TEST(SweepDataset, JournalOfAnotherSweepIsRefusedUnlessRestart) {
  ScratchDirectory dir;
  const auto plan = sweep::read_sweep_text(sweep_text(), dir.file("s.toml"));
  const std::string out = dir.file("other.h5");
  { sweep::DatasetStore store(plan, out, false); }
  std::string changed = sweep_text();
  changed.replace(changed.find("6000 rpm"), 8, "7000 rpm");
  const auto other = sweep::read_sweep_text(changed, dir.file("s.toml"));
  try {
    sweep::DatasetStore store(other, out, false);
    FAIL() << "a journal of another sweep was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("other.h5.journal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--restart"), std::string::npos) << e.what();
  }
  sweep::DatasetStore restarted(other, out, true);
  EXPECT_EQ(restarted.pending().size(), 6u);
  // While one store holds the journal, a second writer of the same output is refused.
  EXPECT_THROW(sweep::DatasetStore(other, out, false), InputError);
}

}  // namespace
}  // namespace raceway::test
