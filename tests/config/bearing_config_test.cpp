#include "raceway/config/bearing_config.hpp"

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace raceway::config {
namespace {

using geometry::BearingType;

// Parse a case text and read its bearing; the file is called "case.toml" in messages.
geometry::BearingGeometry read(const std::string& text) {
  const toml::table root = parse_toml_text(text, "case.toml");
  TableReader reader(root, "case.toml", "");
  auto bearing = read_bearing_from_case(reader, Catalogue::builtin());
  reader.finish();
  return bearing;
}

// The InputError a case text raises (fails the test when none is raised).
InputError error_of(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError({}, "", "", "");
}

const std::string kBall = R"(
[bearing]
type = "deep_groove_ball"
elements = 9
element_diameter = "7.94 mm"
pitch_diameter = "39.04 mm"
inner_groove_curvature = 0.52
outer_groove_curvature = 0.52
)";

// Replace the line of `key` in kBall by `line` (or append it when the key is not there).
std::string ball_with(const std::string& key, const std::string& line) {
  std::string text = kBall;
  const size_t at = text.find("\n" + key + " ");
  if (at == std::string::npos) return text + line + "\n";
  const size_t end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + line + text.substr(end);
}

TEST(BearingConfig, ReadsUnitsIntoSi) {
  const auto b = read(kBall + "diametral_clearance = \"12 um\"\nbore = \"25 mm\"\n");
  EXPECT_EQ(b.type, BearingType::deep_groove_ball);
  EXPECT_EQ(b.elements, 9);
  EXPECT_DOUBLE_EQ(b.element_diameter, 7.94e-3);
  EXPECT_DOUBLE_EQ(b.pitch_diameter, 39.04e-3);
  EXPECT_DOUBLE_EQ(b.diametral_clearance, 12e-6);
  EXPECT_DOUBLE_EQ(b.contact_angle, 0.0);
  EXPECT_DOUBLE_EQ(b.material.youngs_modulus, 2.075e11);  // default bearing steel
}

TEST(BearingConfig, MaterialInBearingOrAtRoot) {
  const auto own =
      read(kBall + "[bearing.material]\nyoungs_modulus = \"200 GPa\"\npoissons_ratio = 0.28\n");
  EXPECT_DOUBLE_EQ(own.material.youngs_modulus, 200e9);
  EXPECT_DOUBLE_EQ(own.material.poissons_ratio, 0.28);
  const auto root = read(kBall + "[material]\ndensity = \"3.2 g/cm^3\"\n");
  EXPECT_DOUBLE_EQ(root.material.density, 3200.0);
  const auto e =
      error_of(kBall + "[bearing.material]\ndensity = 7000\n[material]\ndensity = 7000\n");
  EXPECT_NE(std::string(e.what()).find("both [material] and [bearing.material]"),
            std::string::npos);
}

TEST(BearingConfig, CatalogueWithOverrides) {
  const auto b =
      read("[bearing]\ncatalogue = \"skf 6205-2rs jem\"\ndiametral_clearance = \"10 um\"\n");
  EXPECT_EQ(b.elements, 9);
  EXPECT_NEAR(b.element_diameter, 7.94e-3, 1e-5);
  EXPECT_DOUBLE_EQ(b.diametral_clearance, 10e-6);
  const auto e = error_of("[bearing]\ncatalogue = \"SKF 6250\"\n");
  EXPECT_EQ(e.key(), "bearing.catalogue");
  EXPECT_NE(e.problem().find("did you mean \"SKF 6205-2RS JEM\"?"), std::string::npos) << e.what();
}

TEST(BearingConfig, AngularContactClearanceAndAngleAreOneFact) {
  const std::string base = R"(
[bearing]
type = "angular_contact_ball"
elements = 16
element_diameter = "22.23 mm"
pitch_diameter = "125.3 mm"
inner_groove_curvature = 0.5232
outer_groove_curvature = 0.5232
)";
  const double A = (0.5232 * 2 - 1) * 22.23e-3;
  // From clearance: cos α₀ = 1 − P_d/(2A) (Harris eq. 2.9).
  const double clearance = 2 * A * (1 - std::cos(40 * M_PI / 180));
  const auto from_clearance =
      read(base + fmt::format("diametral_clearance = {:.17g}\n", clearance));
  EXPECT_NEAR(from_clearance.contact_angle, 40 * M_PI / 180, 1e-6);
  const auto from_angle = read(base + "contact_angle = \"40 deg\"\n");
  EXPECT_NEAR(from_angle.diametral_clearance, clearance, 1e-12);
  const auto e = error_of(base + "contact_angle = \"25 deg\"\ndiametral_clearance = \"0.4 mm\"\n");
  EXPECT_EQ(e.key(), "bearing.diametral_clearance");
  EXPECT_NE(e.problem().find("implies a free contact angle"), std::string::npos) << e.what();
  const auto none = error_of(base);
  EXPECT_EQ(none.key(), "bearing.contact_angle");
}

// --- One test per validation rule: each names file, line, key, value and what is valid. ---

struct RuleCase {
  const char* name;
  std::string text;
  const char* key;
  int line;
  const char* value;
  const char* problem_part;
  const char* valid_part;
};

// Name the case in test listings instead of dumping its bytes.
void PrintTo(const RuleCase& c, std::ostream* os) {
  *os << c.name;
}

class ValidationRule : public ::testing::TestWithParam<RuleCase> {};

TEST_P(ValidationRule, MessageNamesFileLineKeyValueAndValidRange) {
  const RuleCase& c = GetParam();
  const InputError e = error_of(c.text);
  EXPECT_EQ(e.where().file, "case.toml");
  EXPECT_EQ(e.where().line, c.line) << e.what();
  EXPECT_EQ(e.key(), c.key) << e.what();
  EXPECT_EQ(e.value(), c.value) << e.what();
  EXPECT_NE(e.problem().find(c.problem_part), std::string::npos) << e.what();
  EXPECT_NE(e.valid().find(c.valid_part), std::string::npos) << e.what();
  const std::string what = e.what();
  EXPECT_EQ(what.rfind("case.toml:" + std::to_string(c.line) + ": " + c.key, 0), 0u) << what;
}

// kBall lines: 2 [bearing], 3 type, 4 elements, 5 element_diameter, 6 pitch_diameter,
// 7 inner_groove_curvature, 8 outer_groove_curvature, appended keys on line 9.
INSTANTIATE_TEST_SUITE_P(
    Rules, ValidationRule,
    ::testing::Values(
        RuleCase{"too_few_elements", ball_with("elements", "elements = 2"), "bearing.elements", 4,
                 "2", "out of range", "3 to 10000"},
        RuleCase{"fractional_elements", ball_with("elements", "elements = 8.5"), "bearing.elements",
                 4, "8.5", "whole number", "integer"},
        RuleCase{"elements_overlap", ball_with("elements", "elements = 16"), "bearing.elements", 4,
                 "16", "do not fit on a pitch circle", "at most 15 elements"},
        RuleCase{"element_bigger_than_pitch",
                 ball_with("element_diameter", "element_diameter = \"40 mm\""),
                 "bearing.element_diameter", 5, "\"40 mm\"", "not smaller than the pitch",
                 "element_diameter < pitch_diameter"},
        RuleCase{"negative_diameter", ball_with("element_diameter", "element_diameter = -0.001"),
                 "bearing.element_diameter", 5, "-0.001", "must be positive", "> 0"},
        RuleCase{
            "groove_too_tight", ball_with("inner_groove_curvature", "inner_groove_curvature = 0.5"),
            "bearing.inner_groove_curvature", 7, "0.5", "tighter than the ball", "0.5 < r/D < 1"},
        RuleCase{"groove_too_open",
                 ball_with("outer_groove_curvature", "outer_groove_curvature = 1.2"),
                 "bearing.outer_groove_curvature", 8, "1.2", "below 1", "0.5 < r/D < 1"},
        RuleCase{"groove_missing", ball_with("outer_groove_curvature", ""),
                 "bearing.outer_groove_curvature", 2, "", "required key is missing",
                 "0.5 < r/D < 1"},
        RuleCase{"contact_angle_90", kBall + "contact_angle = \"90 deg\"", "bearing.contact_angle",
                 9, "\"90 deg\"", "out of range", "[0 deg, 90 deg)"},
        RuleCase{"contact_angle_negative", kBall + "contact_angle = \"-5 deg\"",
                 "bearing.contact_angle", 9, "\"-5 deg\"", "out of range", "[0 deg, 90 deg)"},
        // A deep-groove bearing may have P_d < 0 (radial interference, issue 15), not beyond
        // −2A (A = 0.318 mm here).
        RuleCase{"interference_crushes_balls", kBall + "diametral_clearance = \"-1 mm\"",
                 "bearing.diametral_clearance", 9, "\"-1 mm\"", "would crush the balls",
                 "-P_d < 2"},
        RuleCase{"clearance_beyond_grooves", kBall + "diametral_clearance = \"1 mm\"",
                 "bearing.diametral_clearance", 9, "\"1 mm\"", "cannot touch both grooves",
                 "P_d < 2(f_i + f_o - 1)D"},
        RuleCase{"bore_too_big", kBall + "bore = \"35 mm\"", "bearing.bore", 9, "\"35 mm\"",
                 "leave room for the inner ring", "bore < pitch_diameter - element_diameter"},
        RuleCase{"outside_diameter_too_small", kBall + "outside_diameter = \"45 mm\"",
                 "bearing.outside_diameter", 9, "\"45 mm\"", "room for the outer ring",
                 "outside_diameter > pitch_diameter + element_diameter"},
        RuleCase{"youngs_modulus_zero", kBall + "[bearing.material]\nyoungs_modulus = 0",
                 "bearing.material.youngs_modulus", 10, "0", "must be positive", "modulus > 0"},
        RuleCase{"poisson_half", kBall + "[bearing.material]\npoissons_ratio = 0.5",
                 "bearing.material.poissons_ratio", 10, "0.5", "stable isotropic solid",
                 "(-1, 0.5)"},
        RuleCase{"density_negative", kBall + "[material]\ndensity = \"-7 g/cm^3\"",
                 "material.density", 10, "\"-7 g/cm^3\"", "must be positive", "density > 0"},
        RuleCase{"wrong_dimension", ball_with("pitch_diameter", "pitch_diameter = \"39 N\""),
                 "bearing.pitch_diameter", 6, "\"39 N\"", "'N' is a force, not a length", ""},
        RuleCase{"unknown_unit", ball_with("pitch_diameter", "pitch_diameter = \"39 mmm\""),
                 "bearing.pitch_diameter", 6, "\"39 mmm\"", "unknown unit 'mmm'", ""},
        RuleCase{"unknown_key_typo", kBall + "pitch_diamter = \"39 mm\"", "bearing.pitch_diamter",
                 9, "\"39 mm\"", "did you mean 'pitch_diameter'?", "keys of [bearing]"},
        RuleCase{"unknown_type", ball_with("type", "type = \"deep_grove_ball\""), "bearing.type", 3,
                 "\"deep_grove_ball\"", "did you mean \"deep_groove_ball\"?",
                 "\"cylindrical_roller\""},
        RuleCase{"roller_without_length",
                 "[bearing]\ntype = \"cylindrical_roller\"\nelements = 12\n"
                 "element_diameter = \"17.8 mm\"\npitch_diameter = \"170 mm\"\n",
                 "bearing.element_length", 1, "", "required key is missing", "length"},
        RuleCase{"roller_with_groove",
                 "[bearing]\ncatalogue = \"F-803419.ZL\"\ninner_groove_curvature = 0.52\n",
                 "bearing.inner_groove_curvature", 3, "0.52", "ball bearings only", "leave it out"},
        RuleCase{"roller_longer_than_width",
                 "[bearing]\ncatalogue = \"F-803419.ZL\"\nelement_length = \"90 mm\"\n",
                 "bearing.element_length", 3, "\"90 mm\"", "longer than the bearing width",
                 "element_length <= width"},
        RuleCase{"ball_with_roller_length", kBall + "element_length = \"5 mm\"",
                 "bearing.element_length", 9, "\"5 mm\"", "cylindrical_roller bearings only",
                 "leave it out"},
        RuleCase{"string_for_integer", ball_with("elements", "elements = \"nine\""),
                 "bearing.elements", 4, "\"nine\"", "whole number", "integer"}),
    [](const ::testing::TestParamInfo<RuleCase>& info) { return std::string(info.param.name); });

TEST(BearingConfig, MissingBearingTable) {
  const auto e = error_of("[load]\naxial = 5\n");
  EXPECT_EQ(e.key(), "bearing");
  EXPECT_NE(e.problem().find("no [bearing] table"), std::string::npos);
}

TEST(BearingConfig, MalformedTomlGivesParseErrorWithLine) {
  try {
    parse_toml_text("[bearing]\ntype = \"deep_groove_ball\"\nelements = = 9\n", "bad.toml");
    FAIL() << "no parse error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "bad.toml");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(e.problem().find("TOML syntax error"), std::string::npos);
  }
}

TEST(BearingConfig, MissingFileSaysSo) {
  try {
    parse_toml_file("/nonexistent/case.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/case.toml: cannot open the file"),
              std::string::npos);
  }
}

TEST(Catalogue, ShippedEntriesAreValidAndSourced) {
  const auto& catalogue = Catalogue::builtin();
  ASSERT_GE(catalogue.entries().size(), 5u);
  for (const auto& b : catalogue.entries()) {
    EXPECT_FALSE(b.source.empty()) << b.name;
    EXPECT_TRUE(geometry::check(b).empty()) << b.name;
  }
  const auto* rail = catalogue.find("f-803419.zl");
  ASSERT_NE(rail, nullptr);
  EXPECT_EQ(rail->type, BearingType::cylindrical_roller);
  EXPECT_EQ(rail->elements, 12);
  EXPECT_DOUBLE_EQ(rail->element_length, 41.2e-3);
  EXPECT_DOUBLE_EQ(rail->pitch_diameter, 170e-3);
  const auto* fan = catalogue.find("SKF6203-2RS JEM");  // spacing ignored
  ASSERT_NE(fan, nullptr);
  EXPECT_EQ(fan->elements, 8);
  EXPECT_NEAR(fan->element_diameter, 6.746e-3, 1e-6);
  EXPECT_NEAR(fan->pitch_diameter, 28.50e-3, 1e-5);
}

TEST(Catalogue, EntriesNeedNameAndSourceAndNoDuplicates) {
  EXPECT_THROW(
      Catalogue::parse("[[bearing]]\nname = \"x\"\ntype = \"deep_groove_ball\"\n", "c.toml"),
      InputError);
  const std::string entry =
      "[[bearing]]\nname = \"A 1\"\nsource = \"s\"\ntype = \"cylindrical_roller\"\nelements = 10\n"
      "element_diameter = 0.01\npitch_diameter = 0.08\nelement_length = 0.01\n";
  EXPECT_NO_THROW(Catalogue::parse(entry, "c.toml"));
  EXPECT_THROW(Catalogue::parse(entry + entry, "c.toml"), InputError);
}

}  // namespace
}  // namespace raceway::config
