// `raceway analyze --sweep-response` on a linear SDOF on a shaker table (closed form):
// absolute transmissibility |T(r)| = √((1 + (2ζr)²)/((1 − r²)² + (2ζr)²)), r = f/f_n.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "cli_runner.hpp"
#include "raceway/analysis/report_data.hpp"
#include "raceway/io/results_file.hpp"

namespace raceway::test {
namespace {

namespace fs = std::filesystem;

// 1 kg on k = (2π·100 Hz)² N/m with c = 2ζ√(km), ζ = 0.05 (Q = 10), swept 60 ↔ 160 Hz.
std::string sdof_sweep_case(bool up, double octaves_per_minute) {
  const double duration = 60.0 * std::log2(160.0 / 60.0) / octaves_per_minute;
  return std::string(R"([simulation]
duration = )") +
         std::to_string(duration) + R"(
sample_rate = "2 kHz"
relative_tolerance = 1e-7

[[body]]
name = "table"
type = "base"

[[body]]
name = "mass"
dofs = ["z"]
mass = "1 kg"

[[connector]]
type = "spring_damper"
name = "mount"
between = ["mass", "table"]
dofs = ["z"]
stiffness = 394784.176
damping = 62.83185

[excitation]
type = "sweep"
direction = "z"
start_frequency = )" +
         (up ? "60" : "160") + R"(
stop_frequency = )" +
         (up ? "160" : "60") + R"(
octaves_per_minute = )" +
         std::to_string(octaves_per_minute) + R"(
amplitude = "1 g"
)";
}

double sdof_transmissibility(double f) {
  const double r = f / 100.0;
  const double z = 0.05;
  return std::sqrt((1 + 4 * z * z * r * r) / ((1 - r * r) * (1 - r * r) + 4 * z * z * r * r));
}

class SweepResponseCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("raceway_sweep_response_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  nlohmann::json analyse(bool up) {
    const fs::path c = dir_ / (up ? "up.toml" : "down.toml");
    std::ofstream(c) << sdof_sweep_case(up, 6.0);
    const std::string h5 = (dir_ / (up ? "up.h5" : "down.h5")).string();
    EXPECT_EQ(run_cli("run '" + c.string() + "' -o '" + h5 + "' --quiet").exit_code, 0);
    return json_of(
        run_cli("analyze '" + h5 + "' --signal mass.acceleration.z --sweep-response --json"));
  }
  fs::path dir_;
};

TEST_F(SweepResponseCli, LinearSdofAgainstClosedForm) {
  // Closed form: peak 10.062 at 99.752 Hz, half-power Q 9.951 (numerically from |T|).
  for (const bool up : {true, false}) {
    const auto j = analyse(up);
    ASSERT_TRUE(j.contains("resonances")) << up;
    EXPECT_EQ(j["sweep"], up ? "up" : "down");
    EXPECT_EQ(j["input"], "table.acceleration.z");
    ASSERT_EQ(j["resonances"].size(), 1u) << j["resonances"].dump();
    const auto& r = j["resonances"][0];
    // 6 oct/min: η = Q² ḟ/f_n² = 0.069; the peak lags in the sweep direction by < 1 %.
    EXPECT_NEAR(r["peak"].get<double>(), 10.062, 0.01 * 10.062);
    EXPECT_NEAR(r["frequency"].get<double>(), 99.752, 0.008 * 99.752);
    if (up) {
      EXPECT_GT(r["frequency"].get<double>(), 99.752);
    } else {
      EXPECT_LT(r["frequency"].get<double>(), 99.752);
    }
    EXPECT_NEAR(r["q"].get<double>(), 9.951, 0.025 * 9.951);
    // Away from the resonance the curve is the closed form within 1 %.
    const auto& f = j["frequency"];
    const auto& h = j["transmissibility"];
    ASSERT_EQ(f.size(), h.size());
    int checked = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
      const double fk = f[k].get<double>();
      if (std::abs(fk - 100.0) < 15.0) continue;
      EXPECT_NEAR(h[k].get<double>(), sdof_transmissibility(fk), 0.01 * sdof_transmissibility(fk))
          << fk;
      ++checked;
    }
    EXPECT_GT(checked, 30);
    EXPECT_TRUE(j["jumps"].empty()) << j["jumps"].dump();
  }
}

TEST_F(SweepResponseCli, ReportFigureOfASweepRun) {
  const fs::path c = dir_ / "report.toml";
  std::ofstream(c) << sdof_sweep_case(true, 12.0);
  const std::string h5 = (dir_ / "report.h5").string();
  ASSERT_EQ(run_cli("run '" + c.string() + "' -o '" + h5 + "' --quiet").exit_code, 0);
  // The figure's data (what `raceway report` draws; the drawing itself is tested by ReportCli).
  const io::ResultsData data = io::read_results(h5);
  analysis::ReportDataOptions options;
  options.signal = "mass.acceleration.z";
  const auto record = analysis::report_record(data, options);
  const auto figure = analysis::sweep_response_figure(record);
  ASSERT_TRUE(figure.has_value());
  EXPECT_EQ((*figure)["type"], "sweep_response");
  EXPECT_EQ((*figure)["input"], "table.acceleration.z");
  const auto& curve = (*figure)["curves"][0];
  EXPECT_EQ(curve["sweep"], "up");
  ASSERT_EQ(curve["resonances"].size(), 1u);
  // 12 oct/min: the peak lags upward by ~1 % (η = 0.14).
  EXPECT_NEAR(curve["resonances"][0]["frequency"].get<double>(), 99.752, 0.015 * 99.752);
}

TEST_F(SweepResponseCli, MilesSigmaFromTheRunsFirstMode) {
  // The SDOF under flat random 0.01 g²/Hz over 20–400 Hz: the defaults are the run's mode
  // (f_n = 100 Hz, Q = 10) and Miles' σ = √(π/2 · 100 · 10 · 0.01) g = 3.963 g.
  std::string text = sdof_sweep_case(true, 6.0);
  text = text.substr(0, text.find("[excitation]")) +
         "[excitation]\ntype = \"random\"\ndirection = \"z\"\npsd_frequency = [20, 400]\n"
         "psd = [\"0.01 g^2/Hz\", \"0.01 g^2/Hz\"]\n";
  const fs::path c = dir_ / "random.toml";
  std::ofstream(c) << text;
  const std::string h5 = (dir_ / "random.h5").string();
  ASSERT_EQ(run_cli("run '" + c.string() + "' -o '" + h5 + "' --duration 20 --quiet").exit_code, 0);
  const auto j =
      json_of(run_cli("analyze '" + h5 + "' --signal mass.acceleration.z --stats --miles --json"));
  ASSERT_TRUE(j.contains("miles"));
  const auto& m = j["miles"];
  const double g = 9.80665;
  EXPECT_NEAR(m["natural_frequency"].get<double>(), 100.0, 1e-4 * 100.0);
  EXPECT_NEAR(m["q"].get<double>(), 10.0, 1e-4 * 10.0);
  EXPECT_EQ(m["mode_dof"], "mass.z");
  const double miles = std::sqrt(std::numbers::pi / 2.0 * 100.0 * 10.0 * 0.01) * g;
  EXPECT_NEAR(m["sigma"].get<double>(), miles, 1e-4 * miles);
  // The sample σ of 20 s: Miles' value within the record's statistical error (bandwidth
  // π f_n/(2Q) = 15.7 Hz → relative standard error 1/√(2 · 15.7 Hz · 20 s) = 4 %; 3 of them).
  EXPECT_NEAR(j["statistics"]["standard_deviation"].get<double>(), miles, 0.12 * miles);
  // The same for a force (m·a: 1 kg) and a displacement (σ_a/ω_n²).
  const auto force =
      json_of(run_cli("analyze '" + h5 + "' --signal mount.force.z --stats --miles --json"));
  EXPECT_NEAR(force["miles"]["sigma"].get<double>(), 1.0 * miles, 1e-4 * miles);
  const auto relative = json_of(run_cli("analyze '" + h5 +
                                        "' --signal mass.relative.z --stats --miles --json "
                                        "--natural-frequency '50 Hz' --q 5"));
  const double omega = 2.0 * std::numbers::pi * 50.0;
  EXPECT_NEAR(relative["miles"]["sigma"].get<double>(),
              std::sqrt(std::numbers::pi / 2.0 * 50.0 * 5.0 * 0.01) * g / (omega * omega),
              1e-6 * miles / (omega * omega));
}

TEST_F(SweepResponseCli, NotASweepRunIsExit2NamingTheExcitation) {
  const fs::path c = dir_ / "sine.toml";
  std::string text = sdof_sweep_case(true, 6.0);
  text = text.substr(0, text.find("[excitation]")) +
         "[excitation]\ntype = \"sine\"\ndirection = \"z\"\nfrequency = 90\namplitude = 1\n";
  std::ofstream(c) << text;
  const std::string h5 = (dir_ / "sine.h5").string();
  ASSERT_EQ(run_cli("run '" + c.string() + "' -o '" + h5 + "' --duration 0.2 --quiet").exit_code,
            0);
  const auto r = run_cli("analyze '" + h5 + "' --signal mass.acceleration.z --sweep-response");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sweep"), std::string::npos) << r.err;
  const auto bad = run_cli("analyze '" + h5 + "' --signal mass.acceleration.z --stats --miles");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("random"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace raceway::test
