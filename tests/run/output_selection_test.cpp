// Output selection ([output] signals, docs/case_file.md "Output") and the recorder's per-row
// work: a selected run records exactly the matching channels with the values of a full run;
// the bearing monitors of a row come from the contacts of that row's own evaluation and equal
// the reference path (the refined scan of the load zone) to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "raceway/config/case_config.hpp"
#include "raceway/core/error.hpp"
#include "raceway/run/run_case.hpp"
#include "support/test_paths.hpp"

namespace raceway::run {
namespace {

const std::string kSelectionCase = std::string(RACEWAY_SOURCE_DIR) + "/examples/thesis_5dof.toml";

std::string selection_case_text() {
  std::ifstream in(kSelectionCase);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The thesis case over 20 ms with an [output] table appended.
config::Case thesis_with_output(const std::string& output_table) {
  config::CaseOverrides shorter;
  shorter.duration = 0.02;
  return config::read_case_text(selection_case_text() + "\n[output]\n" + output_table,
                                kSelectionCase, shorter);
}

struct SelectedRun {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
};

SelectedRun run_selected(const config::Case& c) {
  CaseRun run(c);
  SelectedRun r;
  for (const auto& ch : run.channels()) r.names.push_back(ch.name);
  const auto outcome = run.integrate([&](double, std::span<const double> row) {
    r.rows.emplace_back(row.begin(), row.end());
    return true;
  });
  EXPECT_TRUE(outcome.complete) << outcome.message;
  return r;
}

std::size_t selected_column_of(const SelectedRun& r, const std::string& name) {
  for (std::size_t i = 0; i < r.names.size(); ++i) {
    if (r.names[i] == name) return i;
  }
  ADD_FAILURE() << "no channel " << name;
  return 0;
}

TEST(OutputSelection, GlobsSelectTheMatchingChannelsWithTheFullRunsValues) {
  config::CaseOverrides shorter;
  shorter.duration = 0.02;
  const SelectedRun full =
      run_selected(config::read_case_text(selection_case_text(), kSelectionCase, shorter));
  // Displacements and velocities only: no selected channel needs a right-hand side per row.
  for (const std::string& selection :
       {std::string(R"(signals = ["shaft.x", "shaft.velocity.?"])"),
        std::string(R"(signals = ["front.*", "shaft.acceleration.y"])"),
        std::string(R"(signals = ["rear.load_zone", "rear.max_pressure.*"])")}) {
    SCOPED_TRACE(selection);
    const SelectedRun part = run_selected(thesis_with_output(selection));
    ASSERT_FALSE(part.names.empty());
    ASSERT_EQ(part.rows.size(), full.rows.size());
    // In channel order, each once, and bit-identical to the full run's column.
    std::size_t previous = 0;
    for (std::size_t k = 0; k < part.names.size(); ++k) {
      const std::size_t column = selected_column_of(full, part.names[k]);
      if (k > 0) {
        EXPECT_GT(column, previous);
      }
      previous = column;
      for (std::size_t row = 0; row < full.rows.size(); ++row) {
        ASSERT_EQ(part.rows[row][k], full.rows[row][column]) << part.names[k] << " row " << row;
      }
    }
  }
  const SelectedRun front = run_selected(thesis_with_output(R"(signals = ["front.*"])"));
  EXPECT_EQ(front.names.size(), 11u);  // 5 loads, cage, max load, loaded, 2 pressures, zone
  const SelectedRun velocities =
      run_selected(thesis_with_output(R"(signals = ["shaft.velocity.?"])"));
  EXPECT_EQ(velocities.names,
            (std::vector<std::string>{"shaft.velocity.x", "shaft.velocity.y", "shaft.velocity.z"}));
}

TEST(OutputSelection, APatternThatMatchesNothingIsAnInputErrorBeforeAnyWork) {
  const config::Case c = thesis_with_output(R"(signals = ["shaft.x", "fornt.force.*"])");
  try {
    CaseRun run(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output.signals");
    EXPECT_EQ(e.value(), "\"fornt.force.*\"");
    EXPECT_GT(e.where().line, 0);
    EXPECT_NE(e.valid().find("front.force"), std::string::npos) << e.valid();
  }
  for (const std::string& bad :
       {std::string("signals = []"), std::string(R"(signals = [""])"),
        std::string(R"(precision = "float16")"), std::string("compression = 1")}) {
    EXPECT_THROW(thesis_with_output(bad), InputError) << bad;
  }
}

TEST(OutputSelection, ResolvedConfigKeepsTheSelection) {
  const config::Case c =
      thesis_with_output("signals = [\"shaft.*\"]\nprecision = \"float32\"\ncompression = true");
  const config::Case again = config::read_case_text(config::resolved_config(c), kSelectionCase);
  EXPECT_EQ(again.output.signals, (std::vector<std::string>{"shaft.*"}));
  EXPECT_TRUE(again.output.storage.float32);
  EXPECT_TRUE(again.output.storage.compress);
}

// The recorder's bearing channels are computed from the contacts of the row's own evaluation;
// the load zone in closed form. The reference per-row path: the same evaluation, the zone by the
// refined scan (bearing::ContactMonitor::load_zone_by_scan). Equal to 1e-12 relative on every
// row of a thesis run (closed form used on all of them).
TEST(RecorderRow, BearingMonitorsEqualThePerRowReferencePath) {
  config::CaseOverrides shorter;
  shorter.duration = 0.05;
  const config::Case c = config::read_case(kSelectionCase, shorter);
  CaseRun run(c);
  model::SystemData data = model::make_data(c.system);
  Recorder recorder = make_recorder(c.system);
  std::vector<double> y(static_cast<std::size_t>(c.system.state_size()), 0.0);
  std::copy(run.equilibrium().begin(), run.equilibrium().end(), y.begin());
  int rows = 0;
  double worst = 0.0;
  const auto outcome = solver::integrate(
      c.system, data, y, 0.0, c.simulation.duration, 1.0 / c.simulation.sample_rate,
      c.simulation.solver, [&](double t, const std::vector<double>& state) {
        fill_row(c.system, data, recorder, t, state);
        for (std::size_t b = 0; b < c.system.bearings.size(); ++b) {
          const double zone = recorder.row[recorder.load_zone_channel[b]];
          double closed = 0.0;
          EXPECT_TRUE(
              recorder.bearing_monitors[b].closed_form_load_zone(data.bearing_u[b], closed));
          const double scanned =
              recorder.bearing_monitors[b].load_zone_by_scan(data.bearing_u[b], 0.0);
          worst = std::max(worst, std::abs(zone - scanned) / scanned);
        }
        ++rows;
        return true;
      });
  ASSERT_TRUE(outcome.complete) << outcome.message;
  EXPECT_EQ(rows, 1001);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace raceway::run
