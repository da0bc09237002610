// Golden runs of `raceway catalogue`, `freq` and `contact`: numbers read back from --json.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"

namespace raceway::test {
namespace {

// A fundamental of `raceway freq --json` by family (outer, inner, element, cage, shaft) or bsf.
double hz(const nlohmann::json& freq, const char* family) {
  return freq["fault_frequencies"][family].get<double>();
}

TEST(CliFreq, RailAxleBearingTable2) {
  const auto j = json_of(run_cli("freq F-803419.ZL --speed '15 Hz' --json"));
  EXPECT_NEAR(hz(j, "inner"), 99.4, 0.05);
  EXPECT_NEAR(hz(j, "outer"), 80.6, 0.05);
  EXPECT_NEAR(hz(j, "cage"), 6.7, 0.05);
  EXPECT_NEAR(hz(j, "bsf"), 70.8, 0.05);
  EXPECT_NEAR(hz(j, "element"), 2.0 * hz(j, "bsf"), 1e-12);
}

TEST(CliFreq, CwruAt1797RpmFromAFileAndCaseInsensitiveName) {
  const auto from_file =
      json_of(run_cli("freq examples/bearing_6205.toml --speed '1797 rpm' --json"));
  const auto from_name = json_of(run_cli("freq 'skf 6205-2rs jem' --speed '1797 rpm' --json"));
  const double shaft = 1797.0 / 60.0;
  EXPECT_NEAR(hz(from_file, "inner") / shaft, 5.4152, 1e-4);
  EXPECT_NEAR(hz(from_file, "outer") / shaft, 3.5848, 1e-4);
  EXPECT_NEAR(hz(from_file, "cage") / shaft, 0.3983, 1e-4);
  EXPECT_NEAR(hz(from_file, "bsf") / shaft, 2.357, 1e-3);
  EXPECT_NEAR(hz(from_name, "outer"), hz(from_file, "outer"), 1e-9);
}

TEST(CliFreq, OuterRingSpeed) {
  // Same relative speed, outer ring turning the other way: BPFO/BPFI unchanged.
  const auto a = json_of(run_cli("freq F-803419.ZL --speed '20 Hz' --json"));
  const auto b = json_of(run_cli("freq F-803419.ZL --speed '10 Hz' --outer-speed '-10 Hz' --json"));
  EXPECT_NEAR(hz(a, "outer"), hz(b, "outer"), 1e-9);
  EXPECT_NEAR(hz(a, "bsf"), hz(b, "bsf"), 1e-9);
}

TEST(CliContact, BallBearingInSiMatchingTheLibrary) {
  const auto j = json_of(run_cli("contact 'Harris 209 deep groove' --load '1 kN' --json"));
  for (const char* side : {"inner", "outer"}) {
    const auto& c = j[side];
    for (const char* key : {"curvature_sum", "curvature_difference", "ellipticity", "a", "b",
                            "approach", "max_pressure", "stiffness_constant"}) {
      ASSERT_TRUE(c.contains(key)) << side << "." << key;
    }
    // p_max = 3Q/(2πab) and Q = K δ^{3/2}, read back from the printed SI numbers.
    const double a = c["a"], b = c["b"], p = c["max_pressure"], K = c["stiffness_constant"],
                 d = c["approach"];
    EXPECT_NEAR(p / (3.0 * 1000.0 / (2.0 * M_PI * a * b)), 1.0, 1e-12);
    EXPECT_NEAR(K * std::pow(d, 1.5) / 1000.0, 1.0, 1e-12);
  }
  // Independent reference (scipy ellipk/ellipe + brentq, d_m = 64.9985 mm): κ_inner = 9.284968332.
  EXPECT_NEAR(j["inner"]["ellipticity"].get<double>() / 9.284968331636055, 1.0, 1e-9);
  const double kn = j["stiffness_constant_series"], total = j["total_approach"];
  EXPECT_NEAR(kn * std::pow(total, 1.5) / 1000.0, 1.0, 1e-12);
}

TEST(CliContact, ContactAngleAndMethodOptions) {
  const auto exact = json_of(run_cli("contact 'Harris 218 angular contact' --load 3000 --json"));
  const auto fit = json_of(
      run_cli("contact 'Harris 218 angular contact' --load 3000 --method hamrock_brewe --json"));
  EXPECT_NEAR(exact["contact_angle"].get<double>(), 40.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(
      fit["inner"]["max_pressure"].get<double>() / exact["inner"]["max_pressure"].get<double>(),
      1.0, 0.03);
  const auto at15 =
      json_of(run_cli("contact 'Harris 218 angular contact' --load 3000 "
                      "--contact-angle '15 deg' --json"));
  EXPECT_NEAR(at15["contact_angle"].get<double>(), 15.0 * M_PI / 180.0, 1e-12);
}

TEST(CliContact, RollerLineContact) {
  const auto j = json_of(run_cli("contact F-803419.ZL --load '5 kN' --json"));
  EXPECT_TRUE(j["inner"]["ellipticity"].is_null());
  EXPECT_NEAR(j["inner"]["a"].get<double>(), 0.5 * 41.2e-3, 1e-15);
  // Palmgren in mm: δ = 3.84e-5 Q^0.9 / l^0.8 per contact.
  const double delta_mm = 3.84e-5 * std::pow(5000.0, 0.9) / std::pow(41.2, 0.8);
  EXPECT_NEAR(j["inner"]["approach"].get<double>() * 1e3 / delta_mm, 1.0, 1e-9);
  EXPECT_NEAR(j["load_deflection_exponent"].get<double>(), 10.0 / 9.0, 1e-15);
}

TEST(CliCatalogue, ListsEntriesWithSources) {
  const auto j = json_of(run_cli("catalogue --json"));
  ASSERT_GE(j["bearings"].size(), 5u);
  bool rail = false;
  for (const auto& b : j["bearings"]) {
    EXPECT_FALSE(b["source"].get<std::string>().empty());
    if (b["name"] == "F-803419.ZL") rail = b["elements"] == 12;
  }
  EXPECT_TRUE(rail);
  EXPECT_NE(run_cli("catalogue").out.find("SKF 6205-2RS JEM"), std::string::npos);
}

// Bad input: a message on stderr naming what is wrong, non-zero exit, nothing on stdout.
struct BadInput {
  const char* args;
  const char* message_part;
};

void PrintTo(const BadInput& c, std::ostream* os) {
  *os << c.args;
}

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ClearMessageAndNonZeroExit) {
  const auto r = run_cli(GetParam().args);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(GetParam().message_part), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        BadInput{"freq 'SKF 6250' --speed 10", "did you mean \"SKF 6205-2RS JEM\"?"},
        BadInput{"freq F-803419.ZL --speed '30 N'", "'N' is a force, not a speed"},
        BadInput{"freq F-803419.ZL --speed 'fast'", "--speed = \"fast\""},
        BadInput{"freq F-803419.ZL --speed 10 --outer-speed 10", "nothing rolls"},
        BadInput{"freq F-803419.ZL", "--speed is required"},
        BadInput{"freq /nonexistent/x.toml --speed 10", "cannot open the file"},
        BadInput{"freq tests/app/data/bad_syntax.toml --speed 10",
                 "bad_syntax.toml:4: TOML syntax error"},
        BadInput{"freq tests/app/data/bad_groove.toml --speed 10",
                 "bad_groove.toml:7: bearing.inner_groove_curvature = 0.48"},
        BadInput{"contact F-803419.ZL --load '-5 N'", "cannot be negative"},
        BadInput{"contact F-803419.ZL --load 5 --contact-angle '10 deg'", "no contact angle"},
        BadInput{"contact 'Harris 209 deep groove' --load 5 --method guess", "--method"},
        BadInput{"contact 'Harris 209 deep groove' --load 5 --contact-angle '95 deg'",
                 "[0 deg, 90 deg)"}));

TEST(CliHelp, EverySubcommandHasHelp) {
  for (const char* sub : {"catalogue", "freq", "contact"}) {
    const auto r = run_cli(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage:"), std::string::npos) << sub;
  }
  const auto top = run_cli("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("freq"), std::string::npos);
}

}  // namespace
}  // namespace raceway::test
