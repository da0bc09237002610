// The shipped rail pit example end to end: `raceway run` then `raceway analyze --envelope`
// labels the strongest envelope line BPFO (issue 6, simulated data), and the amplitude spectrum
// of the housing acceleration has BPFO and 2xBPFO 30 times the healthy axle's (66 and 370 times
// measured).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "../support/scratch_directory.hpp"
#include "cli_runner.hpp"

namespace raceway {
namespace {

double line_at(const nlohmann::json& peaks, const std::string& label) {
  for (const auto& p : peaks) {
    if (p["label"] == label) return p["amplitude"].get<double>();
  }
  return 0.0;
}

TEST(CliDefects, RailPitRunIsLabelledBpfo) {
  test::ScratchDirectory dir;
  const std::string pitted = dir.file("pit.h5"), healthy = dir.file("healthy.h5");
  auto r = test::run_cli("run examples/rail_axle_pit.toml -o '" + pitted + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_cli("run examples/rail_axle.toml --duration '1 s' -o '" + healthy + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const std::string labels =
      " --signal housing.acceleration.x --bearing F-803419.ZL"
      " --speed '94.2 rad/s' --json";
  r = test::run_cli("analyze '" + pitted + "' --envelope" + labels);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto envelope = nlohmann::json::parse(r.out);
  ASSERT_FALSE(envelope["peaks"].empty());
  EXPECT_EQ(envelope["peaks"][0]["label"], "BPFO") << envelope["peaks"][0].dump();
  EXPECT_EQ(envelope["peaks"][0]["family"], "outer") << envelope["peaks"][0].dump();
  // The label's line: within the 1 % tolerance of the outer family's fundamental.
  const double bpfo = envelope["fault_frequencies"]["outer"].get<double>();
  EXPECT_NEAR(envelope["peaks"][0]["frequency"].get<double>(), bpfo, 0.01 * bpfo);
  EXPECT_NEAR(envelope["peaks"][0]["frequency"].get<double>(), 80.54, 1.0);

  // Without --bearing the file's own configuration and speed label it the same (the median of
  // the speed channel: the 0.02 s run-up does not shift the lines).
  r = test::run_cli("analyze '" + pitted + "' --envelope --signal housing.acceleration.x --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["peaks"][0]["label"], "BPFO") << r.out;

  const std::string spectrum = " --spectrum --window flattop --max-frequency 400 --peaks 20";
  r = test::run_cli("analyze '" + pitted + "'" + spectrum + labels);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto with_pit = nlohmann::json::parse(r.out)["peaks"];
  r = test::run_cli("analyze '" + healthy + "'" + spectrum + labels);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto without = nlohmann::json::parse(r.out)["peaks"];
  for (const char* label : {"BPFO", "2xBPFO"}) {
    EXPECT_GT(line_at(with_pit, label), 0.1) << label << " [m/s^2]";
    EXPECT_GT(line_at(with_pit, label), 30 * line_at(without, label)) << label;
  }
}

// A run stores its bearings' wave passage frequencies; analyze reads them back as labels.
TEST(CliDefects, RunStoresWavePassageFrequenciesForTheLabels) {
  test::ScratchDirectory dir;
  const std::string out = dir.file("defects.h5");
  auto r = test::run_cli("run examples/thesis_5dof_defects.toml --duration '0.05 s' -o '" + out +
                         "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_cli("analyze '" + out + "' --signal shaft.x --spectrum --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  // Front outer race, N = 9: 9·f_c with f_c = ½ f_shaft (1 − γ) = 35.000 Hz at 5000 rpm.
  const double gamma = 7.9375 * std::cos(25 * M_PI / 180) / 44.96;
  ASSERT_TRUE(json["wave_passage_frequencies"].contains("WPF_o(N=9)")) << json.dump();
  EXPECT_NEAR(json["wave_passage_frequencies"]["WPF_o(N=9)"].get<double>(),
              9 * 0.5 * (5000.0 / 60) * (1 - gamma), 1e-9);
  EXPECT_TRUE(json["wave_passage_frequencies"].contains("WPF_i(N=2)"));  // random, rear inner
}

}  // namespace
}  // namespace raceway
