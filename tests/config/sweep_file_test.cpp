// Sweep files: expansion of axes (grid order, zip, linspace/logspace with units, random and
// Latin-hypercube draws), overrides written into the case text, and input errors that name the
// file and key before any case runs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "raceway/config/case_config.hpp"
#include "raceway/core/error.hpp"
#include "raceway/core/units.hpp"
#include "raceway/sweep/sweep_plan.hpp"
#include "support/scratch_directory.hpp"
#include "support/test_paths.hpp"

namespace raceway::test {
namespace {

const std::string kBase = std::string(RACEWAY_SOURCE_DIR) + "/examples/thesis_2dof.toml";

// A sweep file on the thesis 2-DOF case with `body` after the [sweep] header lines.
config::SweepPlan plan_of(const std::string& body, const std::string& extra_sweep_keys = "") {
  const std::string text = "[sweep]\nbase = \"" + kBase + "\"\n" + extra_sweep_keys + body +
                           "\n[[sweep.output]]\ntype = \"rms\"\nsignal = \"shaft.x\"\n";
  return sweep::read_sweep_text(text, "test_sweep.toml");
}

std::string error_of(const std::string& body, const std::string& extra = "") {
  try {
    plan_of(body, extra);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepFile, GridVariesTheLastAxisFastest) {
  const auto plan = plan_of(R"(
[[sweep.axis]]
key = "connector[0].preload"
values = ["10 N", "20 N"]
labels = ["low", "high"]
label = "preload_class"
[[sweep.axis]]
key = "body[0].speed.speed"
values = ["1000 rpm", "2000 rpm", "3000 rpm"]
)");
  ASSERT_EQ(plan.case_count, 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(plan.value_index[i][0], i / 3) << i;
    EXPECT_EQ(plan.value_index[i][1], i % 3) << i;
  }
  ASSERT_EQ(plan.parameters.size(), 2u);
  EXPECT_TRUE(plan.parameters[1].numeric);
  EXPECT_EQ(plan.parameters[1].unit, "rpm");
  EXPECT_EQ(plan.parameters[1].numbers, (std::vector<double>{1000, 2000, 3000, 1000, 2000, 3000}));
  EXPECT_EQ(plan.parameters[0].numbers, (std::vector<double>{10, 10, 10, 20, 20, 20}));
  ASSERT_EQ(plan.labels.size(), 1u);
  EXPECT_EQ(plan.labels[0].name, "preload_class");
  EXPECT_EQ(plan.labels[0].values[4], "high");
}

TEST(SweepFile, ZipPairsAxesAndRejectsUnequalLengths) {
  const auto plan = plan_of(R"(
[[sweep.axis]]
key = "connector[0].preload"
values = [10, 20, 30]
[[sweep.axis]]
key = "body[0].speed.speed"
values = ["1000 rpm", "2000 rpm", "3000 rpm"]
)",
                            "combination = \"zip\"\n");
  ASSERT_EQ(plan.case_count, 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(plan.value_index[i][0], i);
    EXPECT_EQ(plan.value_index[i][1], i);
  }
  EXPECT_EQ(plan.parameters[0].unit, "");  // bare numbers are SI and have no unit text
  const std::string e = error_of(R"(
[[sweep.axis]]
key = "connector[0].preload"
values = [10, 20]
[[sweep.axis]]
key = "body[0].speed.speed"
values = ["1000 rpm", "2000 rpm", "3000 rpm"]
)",
                                 "combination = \"zip\"\n");
  EXPECT_NE(e.find("test_sweep.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("sweep.axis[1].key"), std::string::npos) << e;
  EXPECT_NE(e.find("same number of values"), std::string::npos) << e;
}

TEST(SweepFile, LinspaceAndLogspaceKeepTheUnitAndHitTheEndsExactly) {
  const auto plan = plan_of(R"(
[[sweep.axis]]
key = "body[0].speed.speed"
linspace = ["1000 rpm", "5000 rpm", 5]
[[sweep.axis]]
key = "connector[0].preload"
logspace = [1, 100, 3]
)");
  ASSERT_EQ(plan.case_count, 15u);
  const auto& speed = plan.parameters[0];
  EXPECT_EQ(speed.unit, "rpm");
  EXPECT_EQ(speed.texts[0], "'1000 rpm'");  // TOML literal string
  EXPECT_EQ(speed.texts[3 * 3], "'4000 rpm'");
  EXPECT_EQ(speed.numbers[14], 5000.0);
  const auto& preload = plan.parameters[1];
  EXPECT_EQ(preload.numbers[0], 1.0);
  EXPECT_NEAR(preload.numbers[1], 10.0, 1e-14);  // 1·100^(1/2)
  EXPECT_EQ(preload.numbers[2], 100.0);
  // The value written into the case is the quantity text: the case reads 4000 rpm exactly.
  const config::Case c = config::read_case_text(plan.case_text(9), plan.base_path);
  EXPECT_EQ(c.system.speed_profiles[0].at(0.0).speed,
            units::parse_quantity("4000 rpm", units::Dimension::angular_speed));
}

TEST(SweepFile, LatinHypercubePutsOneSamplePerStratumAndIsReproducible) {
  const std::string axes = R"(
[[sweep.axis]]
key = "connector[0].preload"
latin_hypercube = ["5 N", "25 N", 10]
[[sweep.axis]]
key = "body[0].speed.speed"
latin_hypercube = ["1000 rpm", "6000 rpm", 10]
[[sweep.axis]]
key = "body[0].damping"
values = ["300 N*s/m", "400 N*s/m"]
)";
  const auto plan = plan_of(axes, "seed = 7\n");
  // The LHS axes are drawn jointly (zipped), the list axis forms a grid with them.
  ASSERT_EQ(plan.case_count, 20u);
  const double lo[2] = {5, 1000}, hi[2] = {25, 6000};
  for (int a = 0; a < 2; ++a) {
    std::set<int> strata;
    for (std::size_t i = 0; i < 20; i += 2) {  // damping varies fastest
      const double u = (plan.parameters[a].numbers[i] - lo[a]) / (hi[a] - lo[a]);
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      strata.insert(static_cast<int>(std::floor(u * 10)));
      EXPECT_EQ(plan.parameters[a].numbers[i], plan.parameters[a].numbers[i + 1]);
    }
    EXPECT_EQ(strata.size(), 10u) << "axis " << a << ": each of the 10 strata exactly once";
  }
  const auto again = plan_of(axes, "seed = 7\n");
  EXPECT_EQ(again.parameters[0].numbers, plan.parameters[0].numbers);
  EXPECT_EQ(again.parameters[1].numbers, plan.parameters[1].numbers);
  const auto other = plan_of(axes, "seed = 8\n");
  EXPECT_NE(other.parameters[0].numbers, plan.parameters[0].numbers);
  // The two axes are paired by independent permutations, not stratum k with stratum k.
  int same_stratum = 0;
  for (std::size_t i = 0; i < 20; i += 2) {
    same_stratum += std::floor((plan.parameters[0].numbers[i] - 5) / 2) ==
                    std::floor((plan.parameters[1].numbers[i] - 1000) / 500);
  }
  EXPECT_LT(same_stratum, 10);
}

TEST(SweepFile, RandomAxisIsUniformInItsRangeAndSeeded) {
  const std::string axes = R"(
[[sweep.axis]]
key = "connector[0].preload"
random = ["5 N", "25 N", 200]
)";
  const auto plan = plan_of(axes, "seed = 3\n");
  ASSERT_EQ(plan.case_count, 200u);
  double mean = 0.0;
  for (double v : plan.parameters[0].numbers) {
    ASSERT_GE(v, 5.0);
    ASSERT_LT(v, 25.0);
    mean += v / 200.0;
  }
  // Uniform on [5, 25): mean 15, standard error 20/√12/√200 = 0.41; 4 standard errors.
  EXPECT_NEAR(mean, 15.0, 1.65);
  EXPECT_EQ(plan_of(axes, "seed = 3\n").parameters[0].numbers, plan.parameters[0].numbers);
}

TEST(SweepFile, ValuesMayReplaceAWholeNode) {
  const auto plan = plan_of(R"(
[[sweep.axis]]
key = "load"
values = [[{type = "gravity", direction = "x"}],
          [{type = "gravity", direction = "x"}, {type = "force", body = "shaft", x = "20 N"}]]
labels = ["gravity", "gravity+20N"]
label = "loads"
)");
  ASSERT_EQ(plan.case_count, 2u);
  EXPECT_FALSE(plan.parameters[0].numeric);
  EXPECT_NE(plan.parameters[0].texts[1].find("20 N"), std::string::npos);
  const config::Case one = config::read_case_text(plan.case_text(0), plan.base_path);
  const config::Case two = config::read_case_text(plan.case_text(1), plan.base_path);
  EXPECT_EQ(one.system.loads.size() + 1, two.system.loads.size());
  EXPECT_NE(plan.case_text(1).find("20 N"), std::string::npos);
  EXPECT_EQ(plan.case_text(0).find("20 N"), std::string::npos);
}

// The case text without its first line (the "# case i (key = value) of sweep ..." comment).
std::string case_body(const config::SweepPlan& plan, std::size_t i) {
  const std::string& text = plan.case_text(i);
  return text.substr(text.find('\n') + 1);
}

TEST(SweepFile, NamedEntriesAreTheEntriesOfThatName) {
  // thesis_2dof: [[body]] shaft, [[connector]] front (index 0) and rear (index 1).
  const std::string by_name = R"(
[[sweep.axis]]
key = "connector[rear].preload"
values = ["12 N", "14 N"]
[[sweep.axis]]
key = "body[shaft].speed.speed"
values = ["1000 rpm", "2000 rpm"]
)";
  std::string by_index = by_name;
  by_index.replace(by_index.find("[rear]"), 6, "[1]");
  by_index.replace(by_index.find("[shaft]"), 7, "[0]");
  const auto named = plan_of(by_name);
  const auto indexed = plan_of(by_index);
  ASSERT_EQ(named.case_count, 4u);
  EXPECT_EQ(named.parameters[0].key, "connector[rear].preload");
  for (std::size_t i = 0; i < named.case_count; ++i) {
    EXPECT_EQ(case_body(named, i), case_body(indexed, i)) << i;
  }
  // The rear bearing took the preload, the front one kept the base case's.
  const config::Case base = config::read_case(kBase);
  const config::Case c = config::read_case_text(named.case_text(3), named.base_path);
  EXPECT_EQ(c.system.bearings[0].axial_offset, base.system.bearings[0].axial_offset);
  EXPECT_NE(c.system.bearings[1].axial_offset, base.system.bearings[1].axial_offset);
  EXPECT_EQ(c.system.speed_profiles[0].at(0.0).speed,
            units::parse_quantity("2000 rpm", units::Dimension::angular_speed));
}

TEST(SweepFile, AnUnknownNameIsNamedWithTheValidOnes) {
  const std::string e = error_of(R"(
[[sweep.axis]]
key = "connector[middle].preload"
values = ["12 N"]
)");
  EXPECT_NE(e.find("test_sweep.toml:"), std::string::npos) << e;  // with the line of the key
  EXPECT_NE(e.find("connector[middle].preload"), std::string::npos) << e;
  EXPECT_NE(e.find("no connector named \"middle\""), std::string::npos) << e;
  EXPECT_NE(e.find("\"front\", \"rear\""), std::string::npos) << e;
  // A near miss is suggested.
  const std::string near = error_of(R"(
[[sweep.axis]]
key = "body[shaf].mass"
values = ["6 kg"]
)");
  EXPECT_NE(near.find("did you mean \"shaft\""), std::string::npos) << near;
  // A bracket must hold an index or a name.
  const std::string bad = error_of(R"(
[[sweep.axis]]
key = "connector[fr ont].preload"
values = ["12 N"]
)");
  EXPECT_NE(bad.find("not a dotted key path"), std::string::npos) << bad;
}

TEST(SweepFile, FaultFamiliesTakeTheirNamesAndTheOldFrequencyNames) {
  using config::Family;
  const std::vector<std::pair<std::string, Family>> spellings = {
      {"2*outer", Family::outer}, {"2*bpfo", Family::outer},    {"bpf", Family::outer},
      {"inner", Family::inner},   {"bpfi", Family::inner},      {"element", Family::element},
      {"2bsf", Family::element},  {"0.5 * cage", Family::cage}, {"ftf", Family::cage},
      {"shaft", Family::shaft},   {"f_shaft", Family::shaft},   {"bsf", Family::ball_spin},
      {"280 Hz", Family::none}};
  std::string outputs =
      "\n[[sweep.axis]]\nkey = \"body[0].speed.speed\"\nvalues = [\"1000 rpm\"]\n";
  for (const auto& [text, family] : spellings) {
    outputs += "[[sweep.output]]\ntype = \"amplitude\"\nsignal = \"shaft.x\"\nfrequency = \"" +
               text + "\"\n" + (family != Family::none ? "bearing = \"front\"\n" : "");
  }
  const auto plan = plan_of(outputs);
  ASSERT_EQ(plan.outputs.size(), spellings.size() + 1);  // + the rms output of plan_of
  for (std::size_t k = 0; k < spellings.size(); ++k) {
    const config::OutputSpec& out = plan.outputs[k];
    EXPECT_EQ(out.frequency_text, spellings[k].first);
    EXPECT_EQ(out.family, spellings[k].second) << spellings[k].first;
  }
  EXPECT_EQ(plan.outputs[0].multiple, 2.0);
  EXPECT_EQ(plan.outputs[7].multiple, 0.5);
  EXPECT_EQ(plan.outputs[12].frequency, 280.0);
}

TEST(SweepFile, BadSweepFilesNameTheFileAndKey) {
  const std::string speed_axis =
      "\n[[sweep.axis]]\nkey = \"body[0].speed.speed\"\nvalues = [\"1000 rpm\"]\n";
  struct Case {
    std::string body;
    std::string key;
    std::string problem;
  };
  const std::vector<Case> cases = {
      {"\n[[sweep.axis]]\nkey = \"body[0].speed.speed\"\nvales = [\"1000 rpm\"]\n",
       "sweep.axis[0].vales", "values"},
      {"\n[[sweep.axis]]\nkey = \"body[3].speed.speed\"\nvalues = [\"1000 rpm\"]\n",
       "body[0].speed.speed", "no error"},  // placeholder replaced below
      {"\n[[sweep.axis]]\nkey = \"body[0].speed.speed\"\nvalues = [\"fast\"]\n",
       "body[0].speed.speed", "case 0"},
      {"\n[[sweep.axis]]\nkey = \"body[0].sped.speed\"\nvalues = [\"1000 rpm\"]\n",
       "body[0].sped.speed", "no table body[0].sped"},
      {"\n[[sweep.axis]]\nkey = \"body..x\"\nvalues = [1]\n", "sweep.axis[0].key",
       "not a dotted key"},
      {"\n[[sweep.axis]]\nkey = \"body[0].speed.speed\"\nlinspace = [\"1 rpm\", \"2 Hz\", 3]\n",
       "sweep.axis[0].linspace", "different units"},
      {speed_axis + "[[sweep.output]]\ntype = \"rms\"\nsignal = \"shaft.q\"\n",
       "sweep.output[0].signal", "no such signal"},
      {speed_axis + "[[sweep.output]]\ntype = \"amplitude\"\nsignal = \"shaft.x\"\n"
                    "frequency = \"3*bfpo\"\nbearing = \"front\"\n",
       "sweep.output[0].frequency", "fault family"},
      {speed_axis + "[[sweep.output]]\ntype = \"max_pressure\"\nbearing = \"middle\"\n",
       "sweep.output[0].bearing", "front, rear"},
      {speed_axis + "[[sweep.output]]\ntype = \"kurtosis\"\nsignal = \"shaft.q\"\n",
       "sweep.output[0].signal", "no such signal"},
      {speed_axis + "[[sweep.output]]\ntype = \"kurtosys\"\nsignal = \"shaft.x\"\n",
       "sweep.output[0].type", "share_beyond_3_sigma"},
      {speed_axis + "[[sweep.output]]\ntype = \"min\"\nsignal = \"shaft.x\"\nbearing = "
                    "\"front\"\n",
       "sweep.output[0].bearing", "not used"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (k == 1) {
      const std::string e = error_of(cases[k].body);
      EXPECT_NE(e.find("body[3] is out of range"), std::string::npos) << e;
      EXPECT_NE(e.find("1 entries"), std::string::npos) << e;
      continue;
    }
    const std::string e = error_of(cases[k].body);
    EXPECT_NE(e.find("test_sweep.toml"), std::string::npos) << k << ": " << e;
    EXPECT_NE(e.find(cases[k].key), std::string::npos) << k << ": " << e;
    EXPECT_NE(e.find(cases[k].problem), std::string::npos) << k << ": " << e;
  }
}

}  // namespace
}  // namespace raceway::test

namespace raceway::test {
namespace {

// [sweep.record] signals take the [output] syntax: names and glob patterns, each channel once,
// in the order matched; a pattern that matches nothing names the key.
TEST(SweepFile, RecordedSignalsAcceptGlobPatterns) {
  const auto plan = plan_of(R"(
[[sweep.axis]]
key = "body[0].speed.speed"
values = ["1000 rpm", "2000 rpm"]
[sweep.record]
signals = ["shaft.velocity.*", "shaft.x", "shaft.velocity.x"]
)");
  std::vector<std::string> names;
  for (const auto& s : plan.record) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"shaft.velocity.x", "shaft.velocity.y", "shaft.x"}));
  EXPECT_EQ(plan.record[0].unit, "m/s");
  const std::string message = error_of(R"(
[[sweep.axis]]
key = "body[0].speed.speed"
values = ["1000 rpm", "2000 rpm"]
[sweep.record]
signals = ["shaft.acceleration.q*"]
)");
  EXPECT_NE(message.find("sweep.record.signals"), std::string::npos) << message;
  EXPECT_NE(message.find("matches no channel"), std::string::npos) << message;
}

}  // namespace
}  // namespace raceway::test
