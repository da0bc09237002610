// `raceway run`: golden runs of the shipped examples, read back from the results file.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "raceway/config/case_config.hpp"
#include "raceway/io/results_file.hpp"

namespace raceway::test {
namespace {

std::string run_temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("raceway_run_test_" + name)).string();
}

// Amplitude spectrum line (single-sided) of x at frequency f by direct DFT over the window.
double line_amplitude(const std::vector<double>& x, double sample_rate, double f) {
  std::complex<double> sum = 0.0;
  const double mean = [&] {
    double m = 0.0;
    for (double v : x) m += v;
    return m / x.size();
  }();
  for (size_t i = 0; i < x.size(); ++i) {
    sum += (x[i] - mean) * std::polar(1.0, -2 * M_PI * f * i / sample_rate);
  }
  return 2.0 * std::abs(sum) / x.size();
}

TEST(CliRun, ShortRunWritesCompleteResultsWithUnits) {
  const std::string out = run_temp_path("2dof.h5");
  std::filesystem::remove(out);
  const auto r =
      run_cli("run examples/thesis_2dof.toml -o '" + out + "' --duration '20 ms' --quiet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_EQ(j["samples"].get<int>(), 401);  // 0..20 ms at 20 kHz
  const auto results = io::read_results(out);
  EXPECT_EQ(results.time.size(), 401u);
  EXPECT_EQ(results.numeric_attributes.at("complete"), 1.0);
  EXPECT_NE(results.text_attributes.at("config_text").find("[simulation]"), std::string::npos);
  // The resolved configuration is a case in SI with the preload offsets and geometry written out:
  // it reads back as the case that ran.
  const config::Case resolved =
      config::read_case_text(results.text_attributes.at("resolved_config"), "resolved_config");
  EXPECT_EQ(resolved.system.bodies[1].name, "shaft");
  EXPECT_NEAR(resolved.system.bodies[1].mass, 5.5, 1e-12);
  EXPECT_NEAR(resolved.system.bearings[0].model.geometry.element_diameter, 7.9375e-3, 1e-12);
  EXPECT_GT(resolved.system.bearings[0].axial_offset, 0.0);
  EXPECT_EQ(resolved.simulation.duration, 0.02);
  bool found = false;
  for (const auto& c : results.channels) {
    if (c.name == "shaft.x") {
      found = true;
      EXPECT_EQ(c.unit, "m");
    }
  }
  EXPECT_TRUE(found);
  // Starts at static equilibrium: the shaft sits down (+x, gravity) by a few micrometres.
  const auto& x = results.signal("shaft.x");
  EXPECT_GT(x.front(), 0.0);
  EXPECT_LT(x.front(), 50e-6);
  std::filesystem::remove(out);
}

// Steady run of the 5-DOF thesis case: the strongest line of the x spectrum after the
// transient is the ball passage frequency Z·f_c (thesis Fig. 6.14: 280 Hz at 5000 rpm), within
// one frequency bin.
TEST(CliRun, ThesisFiveDofBallPassageLine) {
  const std::string out = run_temp_path("5dof.h5");
  const auto r = run_cli("run examples/thesis_5dof.toml -o '" + out + "' --quiet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto results = io::read_results(out);
  const auto& x = results.signal("shaft.x");
  const double rate = 20000.0;
  const size_t skip = static_cast<size_t>(0.1 * rate);  // transient
  const std::vector<double> window(x.begin() + skip, x.end());
  const double bin = rate / window.size();
  double best_f = 0.0, best = 0.0;
  for (double f = 20.0; f <= 1500.0; f += bin) {
    const double a = line_amplitude(window, rate, f);
    if (a > best) {
      best = a;
      best_f = f;
    }
  }
  const double shaft_hz = 5000.0 / 60.0;
  const double gamma = 7.9375 * std::cos(25 * M_PI / 180) / 44.96;
  const double bpf = 8 * 0.5 * shaft_hz * (1 - gamma);
  EXPECT_NEAR(best_f, bpf, bin) << "strongest line " << best_f << " Hz, BPF " << bpf << " Hz";
  std::filesystem::remove(out);
}

TEST(CliRun, BadCaseWritesNothing) {
  const std::string out = run_temp_path("bad.h5");
  std::filesystem::remove(out);
  const auto r = run_cli("run tests/app/data/bad_groove.toml -o '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
}

TEST(CliRun, DivergingRunKeepsWhatWasRecorded) {
  const std::string out = run_temp_path("runaway.h5");
  const auto r = run_cli("run tests/app/data/runaway.toml -o '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("runaway"), std::string::npos) << r.err;
  const auto results = io::read_results(out);
  EXPECT_EQ(results.numeric_attributes.at("complete"), 0.0);
  EXPECT_GT(results.time.size(), 10u);
  EXPECT_LT(results.time.back(), 1.0);
  std::filesystem::remove(out);
}

TEST(CliRun, HelpAndCsv) {
  const auto help = run_cli("run --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--sample-rate"), std::string::npos);
  const std::string out = run_temp_path("2dof.csv");
  const auto r =
      run_cli("run examples/thesis_2dof.toml -o '" + out + "' --csv --duration '5 ms' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(io::read_results(out).time.size(), 101u);
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace raceway::test
