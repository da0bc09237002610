// Golden runs of `raceway analyze`: numbers read back from --json against closed forms and the
// CWRU records (skipped when ../shared/data/cwru is absent), and the errors users meet.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "app/cli_runner.hpp"
#include "support/test_paths.hpp"

namespace raceway::test {
namespace {

namespace fs = std::filesystem;

// A plain CSV "t,accel [g]" at 2 kHz, 1 s: 1.2 g at 50.5 Hz + 0.4 g at 310.25 Hz (off-bin).
class AnalyzeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::temp_directory_path() /
            ("raceway_analyze_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()) + ".csv");
    std::ofstream out(path_);
    out << "t,accel [g]\n";
    for (int i = 0; i < 2000; ++i) {
      const double t = i / 2000.0;
      const double x = 1.2 * std::sin(2.0 * std::numbers::pi * 50.5 * t) +
                       0.4 * std::cos(2.0 * std::numbers::pi * 310.25 * t);
      out << t << "," << x << "\n";
    }
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove(path_, ignored);
    fs::remove(csv_out(), ignored);
  }
  // Shell-quoted path (built by append: GCC 12's -Wrestrict misfires on "'" + std::string).
  std::string file() const {
    std::string quoted(1, '\'');
    quoted.append(path_.string()).push_back('\'');
    return quoted;
  }
  std::string csv_out() const { return path_.string() + ".out.csv"; }

  fs::path path_;
};

// Flat-top amplitude spectrum: amplitudes within 0.5 %, frequencies within one bin (1 Hz).
TEST_F(AnalyzeCli, SpectrumPeaksStrongestFirst) {
  const auto j = json_of(run_cli("analyze " + file() + " --signal accel --spectrum --json"));
  EXPECT_EQ(j["analysis"], "spectrum");
  EXPECT_EQ(j["window"], "flattop");
  EXPECT_NEAR(j["sample_rate"].get<double>(), 2000.0, 1e-6);
  ASSERT_GE(j["peaks"].size(), 2u);
  EXPECT_NEAR(j["peaks"][0]["frequency"].get<double>(), 50.5, 1.0);
  EXPECT_NEAR(j["peaks"][0]["amplitude"].get<double>(), 1.2, 0.005 * 1.2);
  EXPECT_NEAR(j["peaks"][1]["frequency"].get<double>(), 310.25, 1.0);
  EXPECT_NEAR(j["peaks"][1]["amplitude"].get<double>(), 0.4, 0.005 * 0.4);
  EXPECT_EQ(j["peaks"][0]["label"], "");  // no bearing: no labels
  EXPECT_EQ(j["peaks"][0]["family"], "");
}

// PSD integrates to the mean square 1.2²/2 + 0.4²/2 = 0.8 within 1 %; -o writes the CSV.
TEST_F(AnalyzeCli, PsdIntegratesToMeanSquareAndWritesCsv) {
  const auto j =
      json_of(run_cli("analyze " + file() +
                      " --signal accel --psd --segment-length 500 --json -o '" + csv_out() + "'"));
  EXPECT_EQ(j["segment_length"], 500);
  std::ifstream in(csv_out());
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "frequency [Hz],psd [(g)^2/Hz]");
  double f = 0.0, p = 0.0, sum = 0.0;
  char comma = 0;
  int rows = 0;
  while (in >> f >> comma >> p) {
    sum += p * j["resolution"].get<double>();
    ++rows;
  }
  EXPECT_EQ(rows, 251);
  EXPECT_NEAR(sum, 0.8, 0.008);
}

// Statistics of the two-sine record: rms √0.8; kurtosis of a two-tone sum with amplitudes a, b:
// 3/2·(a⁴ + b⁴ + 4a²b²)/(a² + b²)² = 1.6875 (independent phases over whole periods: 0.2 %).
TEST_F(AnalyzeCli, StatisticsAgainstClosedForms) {
  const auto j = json_of(run_cli("analyze " + file() + " --signal accel --stats --json"));
  const auto& s = j["statistics"];
  EXPECT_NEAR(s["rms"].get<double>(), std::sqrt(0.8), 1e-3 * std::sqrt(0.8));
  const double a2 = 1.44, b2 = 0.16;
  EXPECT_NEAR(s["kurtosis"].get<double>(),
              1.5 * (a2 * a2 + b2 * b2 + 4 * a2 * b2) / ((a2 + b2) * (a2 + b2)), 0.002 * 1.6875);
  EXPECT_EQ(s["count"], 2000);
  EXPECT_EQ(j["histogram"]["counts"].size(), 50u);
  // Like every analysis, the JSON lists peaks (of the flat-top amplitude spectrum).
  ASSERT_EQ(j["analysis"], "stats");
  ASSERT_GE(j["peaks"].size(), 2u);
  EXPECT_NEAR(j["peaks"][0]["frequency"].get<double>(), 50.5, 1.0);
  EXPECT_NEAR(j["peaks"][0]["amplitude"].get<double>(), 1.2, 0.005 * 1.2);
  EXPECT_NEAR(j["peaks"][1]["frequency"].get<double>(), 310.25, 1.0);
}

TEST_F(AnalyzeCli, ErrorsNameTheOptionAndWhatIsValid) {
  auto r = run_cli("analyze " + file() + " --signal accl");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("accl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("accel"), std::string::npos) << r.err;
  r = run_cli("analyze " + file() + " --signal accel --envelope --band '300 Hz' '2 kHz'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--band"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1000 Hz"), std::string::npos) << r.err;
  r = run_cli("analyze " + file() + " --signal accel --sample-rate '12 kg'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--sample-rate"), std::string::npos) << r.err;
  r = run_cli("analyze " + file() + " --signal accel --speed '1797 rpm'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bearing"), std::string::npos) << r.err;
  r = run_cli("analyze " + file() + " --signal accel --window hamming");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--window"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("flattop"), std::string::npos) << r.err;
  r = run_cli("analyze " + file() + " --signal accel --psd --segment-length 5000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--segment-length"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2000"), std::string::npos) << r.err;
  r = run_cli("analyze " + file() + " --signal accel --spectrum --psd");
  EXPECT_NE(r.exit_code, 0);
  r = run_cli("analyze /nonexistent/rec.csv --signal accel");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/rec.csv"), std::string::npos) << r.err;
}

std::string cwru_directory() {
  for (const std::string& dir : {std::string(RACEWAY_SOURCE_DIR) + "/../shared/data/cwru",
                                 std::string("/work/shared/data/cwru")}) {
    if (fs::exists(dir + "/IR007_0.mat")) return dir;
  }
  return {};
}

// The "done": a .mat recording → labelled envelope spectrum, automatic band, speed
// from the file's X105RPM. Strongest line within 1 % of BPFI = 5.4152 f_shaft.
TEST(AnalyzeCliCwru, InnerRaceEnvelopeLabelledBpfi) {
  const std::string dir = cwru_directory();
  if (dir.empty())
    GTEST_SKIP() << "CWRU data not found at " << RACEWAY_SOURCE_DIR << "/../shared/data/cwru";
  const auto j = json_of(run_cli("analyze '" + dir +
                                 "/IR007_0.mat' --signal X105_DE_time "
                                 "--sample-rate '12 kHz' --envelope --bearing 'SKF 6205-2RS JEM' "
                                 "--json"));
  EXPECT_NEAR(j["shaft_hz"].get<double>(), 1797.0 / 60.0, 1e-9);
  EXPECT_TRUE(j["band"]["automatic"].get<bool>());
  EXPECT_LT(j["band"]["low"].get<double>(), j["band"]["high"].get<double>());
  ASSERT_FALSE(j["peaks"].empty());
  const double bpfi = 5.4152 * 1797.0 / 60.0;
  EXPECT_NEAR(j["peaks"][0]["frequency"].get<double>(), bpfi, 0.01 * bpfi);
  EXPECT_EQ(j["peaks"][0]["label"], "BPFI");
  EXPECT_EQ(j["peaks"][0]["family"], "inner");
  EXPECT_NEAR(j["fault_frequencies"]["inner"].get<double>(), bpfi, 1e-4 * 1797.0 / 60.0);
  // Explicit speed and band reproduce the line (band 2–4 kHz, the kurtogram's choice here).
  const auto given = json_of(run_cli("analyze '" + dir +
                                     "/IR007_0.mat' --signal X105_DE_time "
                                     "--sample-rate '12 kHz' --envelope --band '2 kHz' '4 kHz' "
                                     "--bearing 'SKF 6205-2RS JEM' --speed '1797 rpm' --json"));
  EXPECT_FALSE(given["band"]["automatic"].get<bool>());
  ASSERT_FALSE(given["peaks"].empty());
  EXPECT_EQ(given["peaks"][0]["label"], "BPFI");
}

}  // namespace
}  // namespace raceway::test

namespace raceway::test {
namespace {

// Spectrogram of the two-sine record: the ridge sits on the 1.2 g line at 50.5 Hz in every frame
// (frame 256 samples → Δf = 7.8 Hz: within one bin), and -o writes frames × bins rows.
TEST_F(AnalyzeCli, SpectrogramRidgeOnStrongestLine) {
  const auto j = json_of(run_cli("analyze " + file() +
                                 " --signal accel --spectrogram --segment-length 256 --json -o '" +
                                 csv_out() + "'"));
  EXPECT_EQ(j["frames"], 14);  // (2000 − 256)/128 + 1
  const double resolution = j["resolution"].get<double>();
  EXPECT_NEAR(resolution, 2000.0 / 256.0, 1e-9);
  for (const auto& frame : j["ridge"]) {
    EXPECT_NEAR(frame["frequency"].get<double>(), 50.5, resolution);
  }
  std::ifstream in(csv_out());
  std::string line;
  std::size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 1u + 14u * 129u);
}

}  // namespace
}  // namespace raceway::test

namespace raceway::test {
namespace {

// Run-up CSV (600 → 3000 rpm in 2 s, speed column in rpm): --orders with --speed-signal puts the
// shaft-locked order-6 line (0.7 g) at order 6 within one order bin, amplitude within 0.5 %.
TEST(AnalyzeCliOrders, RunUpWithSpeedSignal) {
  const fs::path path =
      fs::temp_directory_path() / ("raceway_analyze_orders_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(path);
    out << "time [s],accel [g],speed [rpm]\n";
    out.precision(12);
    for (int i = 0; i < 16000; ++i) {
      const double t = i / 8000.0;
      const double revolutions = 10.0 * t + 10.0 * t * t;
      out << t << "," << 0.7 * std::cos(2.0 * std::numbers::pi * 6.0 * revolutions) << ","
          << 60.0 * (10.0 + 20.0 * t) << "\n";
    }
  }
  std::string quoted(1, '\'');
  quoted.append(path.string()).push_back('\'');
  const auto j =
      json_of(run_cli("analyze " + quoted +
                      " --signal accel --orders --speed-signal speed --samples-per-rev 64"
                      " --json"));
  std::error_code ignored;
  fs::remove(path, ignored);
  EXPECT_EQ(j["analysis"], "orders");
  EXPECT_EQ(j["revolutions"], 59.0);
  ASSERT_FALSE(j["peaks"].empty());
  EXPECT_NEAR(j["peaks"][0]["order"].get<double>(), 6.0, j["resolution"].get<double>());
  EXPECT_NEAR(j["peaks"][0]["amplitude"].get<double>(), 0.7, 0.005 * 0.7);
  // `frequency` = order × the mean shaft speed (10 + 20 t Hz over 2 s: 30 Hz).
  EXPECT_NEAR(j["mean_shaft_hz"].get<double>(), 30.0, 0.01);
  EXPECT_DOUBLE_EQ(j["peaks"][0]["frequency"].get<double>(),
                   j["peaks"][0]["order"].get<double>() * j["mean_shaft_hz"].get<double>());
}

}  // namespace
}  // namespace raceway::test

namespace raceway::test {
namespace {

// A run whose [output] selection leaves the speed out cannot label fault families: analyze says
// so and names the channel to add; with the speed recorded the labels are back.
TEST(AnalyzeCliSelection, MissingSpeedChannelIsExplained) {
  const fs::path dir = fs::temp_directory_path() / ("raceway_sel_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ifstream in(std::string(RACEWAY_SOURCE_DIR) + "/examples/thesis_5dof.toml");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const bool with_speed : {false, true}) {
    const fs::path c = dir / (with_speed ? "with.toml" : "without.toml");
    std::ofstream(c) << text << "\n[output]\nsignals = [\"shaft.acceleration.x\""
                     << (with_speed ? ", \"shaft.speed\"" : "") << "]\n";
    const std::string h5 = (dir / (with_speed ? "with.h5" : "without.h5")).string();
    ASSERT_EQ(
        run_cli("run '" + c.string() + "' -o '" + h5 + "' --duration '0.2 s' --quiet").exit_code,
        0);
    const auto r = run_cli("analyze '" + h5 + "' --signal shaft.acceleration.x --envelope");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (with_speed) {
      EXPECT_EQ(r.err.find("no fault-family labels"), std::string::npos) << r.err;
    } else {
      EXPECT_NE(r.err.find("\"shaft.speed\""), std::string::npos) << r.err;
    }
  }
  std::error_code ignored;
  fs::remove_all(dir, ignored);
}

}  // namespace
}  // namespace raceway::test

namespace raceway::test {
namespace {

// --from/--to analyse a time window of the record (time since its first sample): a 1 kHz CSV
// whose first second is a sine of amplitude 1 and whose second second one of amplitude 2.
TEST(AnalyzeCliWindow, StatisticsOfAWindowAreThoseOfItsSamples) {
  const fs::path path =
      fs::temp_directory_path() / ("raceway_window_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(path);
    out.precision(17);
    out << "t,x [m]\n";
    for (int i = 0; i < 2000; ++i) {
      const double t = i / 1000.0;
      out << t << "," << (i < 1000 ? 1.0 : 2.0) * std::sin(2.0 * std::numbers::pi * 50.0 * t)
          << "\n";
    }
  }
  const std::string file = "'" + path.string() + "'";
  const auto rms_of = [&](const std::string& window) {
    const auto r = run_cli("analyze " + file + " --signal x --stats --json " + window);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    return std::pair{j["statistics"]["rms"].get<double>(), j["samples"].get<std::size_t>()};
  };
  // Whole periods in each window: the rms of a sine of amplitude A is A/√2.
  const auto [first, n_first] = rms_of("--to '0.999 s'");
  EXPECT_NEAR(first, 1.0 / std::sqrt(2.0), 1e-9);
  EXPECT_EQ(n_first, 1000u);
  const auto [second, n_second] = rms_of("--from '1 s'");
  EXPECT_NEAR(second, 2.0 / std::sqrt(2.0), 1e-9);
  EXPECT_EQ(n_second, 1000u);
  for (const std::string& bad :
       {std::string("--from '3 s'"), std::string("--to '5 s'"),
        std::string("--from '1 s' --to '0.5 s'"), std::string("--from '1 s' --to '1.0001 s'"),
        std::string("--from '-1 s'"), std::string("--to '1 m'")}) {
    const auto r = run_cli("analyze " + file + " --signal x --stats " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_TRUE(r.err.find("--from") != std::string::npos ||
                r.err.find("--to") != std::string::npos)
        << bad << ": " << r.err;
  }
  std::error_code ignored;
  fs::remove(path, ignored);
}

}  // namespace
}  // namespace raceway::test
