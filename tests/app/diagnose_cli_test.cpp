// Golden runs of `raceway diagnose`: a synthetic outer-race record written as CSV gives `outer`
// with the documented JSON fields; --help; the errors users meet (exit 2 with what is valid);
// the CWRU inner-race record (skipped when ../shared/data/cwru is absent).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli_runner.hpp"
#include "raceway/config/catalogue.hpp"
#include "raceway/kinematics/frequencies.hpp"
#include "support/fault_signals.hpp"
#include "support/test_paths.hpp"

namespace raceway::test {
namespace {

// "t,accel [g]" at 12 kHz, 3 s: impacts at BPFO of an SKF 6205 at 1797 rpm on a 3 kHz
// resonance, −10 dB SNR.
class DiagnoseCli : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("raceway_diagnose_" + std::to_string(::getpid()) + ".csv");
    FaultTrain train;
    train.duration = 3.0;
    train.rate =
        kinematics::defect_frequencies(config::resolve_bearing("SKF 6205-2RS JEM"), 1797.0 / 60.0)
            .bpfo;
    const auto x = fault_train_record(train, 11);
    std::ofstream out(path_);
    out << "t,accel [g]\n";
    out.precision(10);
    for (std::size_t i = 0; i < x.size(); ++i) out << i / 12000.0 << "," << x[i] << "\n";
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  std::string file() const {
    std::string quoted(1, '\'');
    quoted.append(path_.string()).push_back('\'');
    return quoted;
  }
  std::filesystem::path path_;
};

TEST_F(DiagnoseCli, OuterRaceJson) {
  const auto j = json_of(run_cli("diagnose " + file() +
                                 " --signal accel --bearing 'SKF 6205-2RS JEM' --speed '1797 rpm'"
                                 " --json"));
  EXPECT_EQ(j["verdict"], "outer");
  ASSERT_FALSE(j["families"].empty());
  const auto& best = j["families"][0];
  EXPECT_EQ(best["family"], "outer");
  EXPECT_GE(best["score_db"].get<double>(), best["threshold_db"].get<double>());
  EXPECT_GE(best["significance"].get<double>(), j["significance"].get<double>());
  const double bpfo = j["fault_frequencies"]["outer"].get<double>();
  EXPECT_NEAR(best["fundamental"].get<double>(), bpfo, 0.02 * bpfo);
  ASSERT_FALSE(best["lines"].empty());
  for (const char* key : {"harmonic", "sideband", "frequency", "amplitude", "snr_db"}) {
    EXPECT_TRUE(best["lines"][0].contains(key)) << key;
  }
  for (const char* key : {"shaft", "band", "shaft_hz", "conditioning", "candidates"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["conditioning"]["cepstrum_prewhitening"].get<bool>());
  EXPECT_NEAR(j["shaft_hz"].get<double>(), 1797.0 / 60.0, 0.02 * 1797.0 / 60.0);
}

TEST_F(DiagnoseCli, TextNamesTheVerdictAndHelpListsTheOptions) {
  const auto r = run_cli("diagnose " + file() +
                         " --signal accel --bearing 'SKF 6205-2RS JEM' --speed '1797 rpm'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("verdict: outer"), std::string::npos) << r.out;
  const auto help = run_cli("diagnose --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option : {"--signal", "--bearing", "--speed", "--speed-tolerance", "--json",
                             "--no-prewhiten", "--band"}) {
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  }
}

TEST_F(DiagnoseCli, BadInputExitsTwoWithWhatIsValid) {
  const auto unknown = run_cli("diagnose " + file() +
                               " --signal accel --bearing 'NoSuchBearing 1' --speed '1797 rpm'");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("NoSuchBearing"), std::string::npos) << unknown.err;
  for (const char* speed : {"'0 rpm'", "'-5 rpm'", "'nan rpm'"}) {
    const auto r = run_cli("diagnose " + file() +
                           " --signal accel --bearing 'SKF 6205-2RS JEM' --speed " + speed);
    EXPECT_EQ(r.exit_code, 2) << speed;
    EXPECT_NE(r.err.find("--speed"), std::string::npos) << r.err;
  }
  const auto no_bearing = run_cli("diagnose " + file() + " --signal accel --speed '1797 rpm'");
  EXPECT_EQ(no_bearing.exit_code, 2);
  EXPECT_NE(no_bearing.err.find("--bearing"), std::string::npos) << no_bearing.err;
}

std::string cwru_diagnose_directory() {
  for (const std::string& dir : {std::string(RACEWAY_SOURCE_DIR) + "/../shared/data/cwru",
                                 std::string("/work/shared/data/cwru")}) {
    if (std::filesystem::exists(dir + "/IR007_0.mat")) return dir;
  }
  return {};
}

// A .mat without a sample rate: exit 2 naming --sample-rate; with it, X105 → inner.
TEST(DiagnoseCliCwru, InnerRaceRecordAndMissingSampleRate) {
  const std::string dir = cwru_diagnose_directory();
  if (dir.empty()) {
    GTEST_SKIP() << "CWRU data not found at " << RACEWAY_SOURCE_DIR << "/../shared/data/cwru";
  }
  const std::string file = "'" + dir + "/IR007_0.mat' --signal X105_DE_time";
  const auto no_rate = run_cli("diagnose " + file + " --bearing 'SKF 6205-2RS JEM'");
  EXPECT_EQ(no_rate.exit_code, 2);
  EXPECT_NE(no_rate.err.find("sample"), std::string::npos) << no_rate.err;
  const auto j = json_of(run_cli("diagnose " + file +
                                 " --sample-rate '12 kHz' --bearing 'SKF 6205-2RS JEM'"
                                 " --json"));
  EXPECT_EQ(j["verdict"], "inner");
  EXPECT_NEAR(j["nominal_shaft_hz"].get<double>(), 1797.0 / 60.0, 1e-9);  // from X105RPM
}

}  // namespace
}  // namespace raceway::test
