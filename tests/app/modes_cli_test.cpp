// `raceway modes`, the natural frequencies `raceway run` stores, and the f_n labels of
// `raceway analyze` on a Raceway results file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "app/cli_runner.hpp"
#include "raceway/io/results_file.hpp"
#include "support/shell_command.hpp"

namespace raceway::test {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("raceway_modes_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// Thesis 2-DOF case: the example's comment gives 483 Hz for the radial natural frequency; the
// external damping c = 300 N s/m gives ζ = c/(2 m ω_n) for each (uncoupled, 2-DOF) mode, and
// f_d = f_n √(1 − ζ²).
TEST(ModesCli, ThesisTwoDofFrequenciesAndDamping) {
  const auto r = run_cli("modes examples/thesis_2dof.toml --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["modes"].size(), 2u);
  const double f1 = j["modes"][0]["frequency"].get<double>();
  EXPECT_NEAR(f1, 483.0, 0.5);
  EXPECT_EQ(j["modes"][0]["name"], "f_n1");
  EXPECT_EQ(j["modes"][0]["dominant_dof"], "shaft.x");
  EXPECT_GT(j["modes"][0]["dominant_share"].get<double>(), 0.99);
  EXPECT_EQ(j["modes"][1]["dominant_dof"], "shaft.y");
  EXPECT_LT(j["stiffness_asymmetry"].get<double>(), 1e-9);
  ASSERT_EQ(j["damped_modes"].size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const double fn = j["modes"][k]["frequency"].get<double>();
    const double zeta = 300.0 / (2.0 * 5.5 * 2.0 * std::numbers::pi * fn);
    const auto& d = j["damped_modes"][k];
    EXPECT_NEAR(d["damping_ratio"].get<double>() / zeta, 1.0, 1e-6) << k;
    EXPECT_NEAR(d["frequency"].get<double>() / (fn * std::sqrt(1.0 - zeta * zeta)), 1.0, 1e-6);
  }
  // Text output names the modes and their DOFs.
  const auto text = run_cli("modes examples/thesis_2dof.toml");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("f_n1"), std::string::npos);
  EXPECT_NE(text.out.find("shaft.x"), std::string::npos);
}

TEST(ModesCli, MissingCaseIsAnInputError) {
  const auto r = run_cli("modes tests/app/data/no_such_case.toml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no_such_case.toml"), std::string::npos) << r.err;
}

// `raceway run` stores the undamped natural frequencies at the static equilibrium (the same
// numbers as `raceway modes`), and `raceway analyze` labels the run's spectral peak near the
// first one f_n1: the free vibration from the equilibrium start (unbalance-free, but the ball
// passage shakes the shaft) shows a line at the damped frequency, within 1 % of f_n1.
TEST(ModesCli, RunStoresNaturalFrequenciesAndAnalyzeLabelsThem) {
  const auto modes = run_cli("modes examples/thesis_2dof.toml --json");
  ASSERT_EQ(modes.exit_code, 0) << modes.err;
  const auto m = nlohmann::json::parse(modes.out);
  const std::string out = temp_path("2dof.h5");
  const auto r = run_cli("run examples/thesis_2dof.toml -o " + quoted(out) + " --quiet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto results = io::read_results(out);
  ASSERT_EQ(results.numeric_attributes.at("natural_frequency_count"), 2.0);
  for (int k = 1; k <= 2; ++k) {
    EXPECT_NEAR(results.numeric_attributes.at("natural_frequency_" + std::to_string(k)) /
                    m["modes"][k - 1]["frequency"].get<double>(),
                1.0, 1e-12);
  }
  EXPECT_EQ(results.text_attributes.at("natural_frequency_1_dof"), "shaft.x");
  EXPECT_EQ(results.text_attributes.at("natural_frequency_status"), "at the static equilibrium");

  const auto a =
      run_cli("analyze " + quoted(out) + " --signal shaft.x --spectrum --peaks 12 --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_NEAR(j["natural_frequencies"]["f_n1"].get<double>(),
              results.numeric_attributes.at("natural_frequency_1"), 1e-9);
  int labelled = 0;
  for (const auto& p : j["peaks"]) {
    const std::string label = p["label"];
    if (label == "f_n1") {
      ++labelled;
      EXPECT_NEAR(p["frequency"].get<double>() / j["natural_frequencies"]["f_n1"].get<double>(),
                  1.0, 0.01);
    }
    // The ball passage line (280 Hz) is no natural frequency: it is labelled from the run's
    // own bearing (analyze reads it from the file without --bearing), fault families first.
    if (std::abs(p["frequency"].get<double>() - 280.0) < 5.0) {
      EXPECT_EQ(label, "BPFO");
    }
  }
  EXPECT_EQ(labelled, 1) << a.out;
  // The envelope spectrum holds modulation frequencies: no f_n labels there.
  const auto e = run_cli("analyze " + quoted(out) + " --signal shaft.x --envelope --json");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto envelope = nlohmann::json::parse(e.out);  // named: the loop below reads into it
  for (const auto& p : envelope["peaks"]) {
    EXPECT_EQ(p["label"].get<std::string>().rfind("f_n", 0), std::string::npos);
  }
  std::error_code ignored;
  fs::remove(out, ignored);
}

}  // namespace
}  // namespace raceway::test
