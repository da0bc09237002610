// Issue 13 on the shipped rail pit example (1 s run): the amplitude spectrum of the housing
// acceleration labels the BPFO comb up to its highest listed line (1127 and 1047 Hz are 14x and
// 13x BPFO; 483 Hz is 6xBPFO, not 5xBPFI-f_shaft), reports the comb as one series, and
// `raceway diagnose` on the run (bearing and speed from its configuration) gives `outer` with the
// cage family unresolved (FTF = 6.7 Hz: 6.7 periods in 1 s).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/scratch_directory.hpp"
#include "cli_runner.hpp"

namespace raceway {
namespace {

TEST(CliRailSeries, BpfoCombLabelledToItsHighestLineAndDiagnosedOuter) {
  test::ScratchDirectory dir;
  const std::string pitted = dir.file("pit.h5");
  auto r = test::run_cli("run examples/rail_axle_pit.toml -o '" + pitted + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  r = test::run_cli("analyze '" + pitted +
                    "' --signal housing.acceleration.x --spectrum --peaks 20 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double bpfo = j["fault_frequencies"]["outer"].get<double>();
  ASSERT_FALSE(j["series"].empty());
  EXPECT_EQ(j["series"][0]["family"], "outer");
  const double fitted = j["series"][0]["fundamental"].get<double>();
  EXPECT_NEAR(fitted, bpfo, 0.01 * bpfo);
  // Every listed peak within 1.5 bins of k·BPFO (fitted) carries "kxBPFO", family outer; the
  // strongest two lines are 14x and 13x.
  const double bin = j["resolution"].get<double>();
  int comb_lines = 0;
  for (const auto& p : j["peaks"]) {
    const double f = p["frequency"].get<double>();
    const long k = std::lround(f / fitted);
    if (std::abs(f - k * fitted) > 1.5 * bin) continue;
    ++comb_lines;
    const std::string expected = k == 1 ? "BPFO" : std::to_string(k) + "xBPFO";
    EXPECT_EQ(p["label"], expected) << p.dump();
    EXPECT_EQ(p["family"], "outer") << p.dump();
  }
  EXPECT_GE(comb_lines, 15);
  EXPECT_EQ(j["peaks"][0]["label"], "14xBPFO") << j["peaks"][0].dump();
  EXPECT_EQ(j["peaks"][1]["label"], "13xBPFO") << j["peaks"][1].dump();

  // The envelope: 483 Hz is the 6th BPFO harmonic (a plain harmonic over a BPFI sideband).
  r = test::run_cli("analyze '" + pitted + "' --signal housing.acceleration.x --envelope --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  bool six = false;
  const auto envelope = nlohmann::json::parse(r.out);
  for (const auto& p : envelope["peaks"]) {
    if (std::abs(p["frequency"].get<double>() - 6 * fitted) < 1.5) {
      six = true;
      EXPECT_EQ(p["label"], "6xBPFO") << p.dump();
    }
  }
  EXPECT_TRUE(six);

  r = test::run_cli("diagnose '" + pitted + "' --signal housing.acceleration.x --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto d = nlohmann::json::parse(r.out);
  EXPECT_EQ(d["verdict"], "outer") << d["reason"];
  bool cage_unresolved = false;
  for (const auto& f : d["families"]) {
    if (f["family"] == "cage") cage_unresolved = !f["resolved"].get<bool>();
  }
  EXPECT_TRUE(cage_unresolved);
}

}  // namespace
}  // namespace raceway
