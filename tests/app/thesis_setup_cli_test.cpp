// `raceway modes` for the thesis set-ups of issue 15 item 5: a direction with no stiffness is
// reported (text and --json) instead of a silent f_n 0, and first_element_azimuth of a bearing
// connector reaches the linearisation (Z = 3: the ball set's position changes the stiffness).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/cli_runner.hpp"

namespace raceway::test {
namespace {

namespace fs = std::filesystem;

std::string setup_case_path(const std::string& name) {
  return (fs::temp_directory_path() / ("raceway_setup_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string write_setup_case(const std::string& name, const std::string& text) {
  const std::string path = setup_case_path(name);
  std::ofstream(path) << text;
  return path;
}

TEST(ThesisSetupCli, ModesWarnsWhenADirectionHasNoStiffness) {
  const std::string path = write_setup_case("unsupported.toml", R"([simulation]
duration = "0.1 s"
sample_rate = "1 kHz"

[[body]]
name = "shaft"
dofs = ["x", "y"]
mass = "2 kg"

[[connector]]
type = "spring_damper"
between = ["shaft", "ground"]
dofs = ["x"]
stiffness = "8e5 N/m"
)");
  const auto r = run_cli("modes '" + path + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["warnings"].size(), 1u) << r.out;
  EXPECT_NE(j["warnings"][0].get<std::string>().find("shaft.y"), std::string::npos);
  EXPECT_TRUE(j["modes"][0]["no_stiffness"].get<bool>());
  EXPECT_FALSE(j["modes"][1]["no_stiffness"].get<bool>());
  EXPECT_NEAR(j["modes"][1]["frequency"].get<double>(), std::sqrt(8e5 / 2.0) / (2.0 * M_PI), 1e-3);
  const auto text = run_cli("modes '" + path + "'");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("warning: f_n1: no stiffness along shaft.y"), std::string::npos)
      << text.out;
  // A supported case has none.
  const auto fine = run_cli("modes examples/thesis_2dof.toml --json");
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_TRUE(nlohmann::json::parse(fine.out)["warnings"].empty());
  fs::remove(path);
}

TEST(ThesisSetupCli, FirstElementAzimuthReachesModes) {
  std::ifstream in(std::string(RACEWAY_SOURCE_DIR) + "/examples/thesis_2dof.toml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  for (std::size_t at = text.find("elements = 8"); at != std::string::npos;
       at = text.find("elements = 8", at))
    text.replace(at, 12, "elements = 3");
  const auto f_n1 = [&](const std::string& azimuth) {
    std::string t = text;
    const std::string key = "preload = \"10 N\"\n";
    const std::string line = "first_element_azimuth = \"" + azimuth + "\"\n";
    for (std::size_t at = t.find(key); at != std::string::npos; at = t.find(key, at)) {
      at += key.size();
      t.insert(at, line);
      at += line.size();
    }
    static int count = 0;
    const std::string path = write_setup_case("azimuth_" + std::to_string(++count) + ".toml", t);
    const auto r = run_cli("modes '" + path + "' --json");
    fs::remove(path);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["modes"][0]["frequency"].get<double>();
  };
  const double ball_under_load = f_n1("0 deg"), ball_opposite = f_n1("60 deg");
  EXPECT_GT(std::abs(ball_under_load - ball_opposite), 1e-3 * ball_under_load)
      << ball_under_load << " Hz vs " << ball_opposite << " Hz";
  // A whole ball pitch (120°) is the same set-up again.
  EXPECT_NEAR(f_n1("120 deg"), ball_under_load, 1e-6 * ball_under_load);
}

}  // namespace
}  // namespace raceway::test

namespace raceway::test {
namespace {

// `raceway damper`: K′ + iK″ of the thesis' Viton 90 fit against the closed form
// K0 (K1 + iωc1)/(K0 + K1 + iωc1), computed here, at 100 Hz, 316 Hz and 1 kHz.
TEST(DamperCli, Viton90ComplexStiffnessAndLossFactor) {
  const auto r =
      run_cli("damper --material viton_90 --from '100 Hz' --to '1 kHz' --points 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["response"].size(), 3u);
  for (const auto& row : j["response"]) {
    const double f = row["frequency"].get<double>();
    const std::complex<double> iwc(0.0, 2.0 * M_PI * f * 14300.0);
    const std::complex<double> k = 7.0e7 * (3.425e7 + iwc) / (7.0e7 + 3.425e7 + iwc);
    EXPECT_NEAR(row["storage_stiffness"].get<double>() / k.real(), 1.0, 1e-12) << f;
    EXPECT_NEAR(row["loss_stiffness"].get<double>() / k.imag(), 1.0, 1e-12) << f;
    EXPECT_NEAR(row["loss_factor"].get<double>(), k.imag() / k.real(), 1e-12) << f;
  }
  EXPECT_NEAR(j["response"][1]["frequency"].get<double>(), std::sqrt(100.0 * 1000.0), 1e-9);
  EXPECT_NEAR(j["relaxed_stiffness"].get<double>(), 7.0e7 * 3.425e7 / (7.0e7 + 3.425e7), 1e-3);
  const auto bad = run_cli("damper --material viton_95");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("viton_90"), std::string::npos) << bad.err;
}

TEST(DamperCli, DamperFileWithTwoBranches) {
  const std::string path = write_setup_case("damper.toml", R"([damper]
name = "two-branch fit"
stiffness = "1e6 N/m"
[[damper.branch]]
k0 = "4e7 N/m"
k1 = "1e7 N/m"
c1 = "2e4 N*s/m"
[[damper.branch]]
k0 = "2e7 N/m"
c1 = "800 N*s/m"
[frequency]
from = "50 Hz"
to = "50 Hz"
)");
  const auto refused = run_cli("damper '" + path + "'");
  EXPECT_EQ(refused.exit_code, 2) << refused.err;  // to must be above from
  EXPECT_NE(refused.err.find("frequency.to"), std::string::npos) << refused.err;
  std::string text;
  {
    std::ifstream in(path);
    std::stringstream b;
    b << in.rdbuf();
    text = b.str();
  }
  text.replace(text.rfind("50 Hz"), 5, "5 kHz");
  std::ofstream(path) << text;
  const auto r = run_cli("damper '" + path + "' --points 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double f = j["response"][1]["frequency"].get<double>();
  EXPECT_NEAR(f, 5000.0, 1e-9);
  const double w = 2.0 * M_PI * f;
  const std::complex<double> a(1e7, w * 2e4), b(0.0, w * 800.0);
  const std::complex<double> k = 1e6 + 4e7 * a / (4e7 + a) + 2e7 * b / (2e7 + b);
  EXPECT_NEAR(j["response"][1]["storage_stiffness"].get<double>() / k.real(), 1.0, 1e-12);
  EXPECT_NEAR(j["response"][1]["loss_stiffness"].get<double>() / k.imag(), 1.0, 1e-12);
  fs::remove(path);
}

}  // namespace
}  // namespace raceway::test
