// The `elastomer` connector in a case file (thesis ch. 7, examples/thesis_3dof_viton90.toml):
// read into a viscoelastic element whose standard-solid branches own one first-order state per
// DOF, written into the resolved configuration (which reads back to the same element), and bad
// constants refused with the key named and what is valid.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "raceway/config/case_config.hpp"
#include "raceway/core/error.hpp"
#include "support/test_paths.hpp"

namespace raceway::config {
namespace {

std::string viton90_text() {
  std::ifstream in(std::string(RACEWAY_SOURCE_DIR) + "/examples/thesis_3dof_viton90.toml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Replace the first occurrence of `from` at or after the front O-ring's table.
std::string with_front_oring(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from, text.find("name = \"front_oring\""));
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ElastomerConfig, Viton90ExampleOwnsOneNodePerDof) {
  const Case c = read_case_text(viton90_text(), "viton90.toml");
  const model::System& s = c.system;
  ASSERT_EQ(s.viscoelastic.size(), 2u);
  const model::ViscoelasticElement& e = s.viscoelastic[0];
  EXPECT_EQ(e.name, "front_oring");
  EXPECT_EQ(e.kind, model::ViscoelasticKind::elastomer);
  ASSERT_EQ(e.branches.size(), 1u);
  for (int dof : {0, 1}) {
    EXPECT_DOUBLE_EQ(e.branches[0].series_stiffness[dof], 7.0e7);
    EXPECT_DOUBLE_EQ(e.branches[0].parallel_stiffness[dof], 3.425e7);
    EXPECT_DOUBLE_EQ(e.branches[0].damping[dof], 14300.0);
  }
  EXPECT_EQ(e.branches[0].state_index[2], -1);
  EXPECT_EQ(s.first_order_count, 4);  // x and y of two O-rings
  EXPECT_EQ(s.dof_count, 3 + 2 + 2);  // shaft x, y, z and two rings x, y
  const auto block = std::find_if(s.blocks.begin(), s.blocks.end(),
                                  [](const auto& b) { return b.owner_name == "front_oring"; });
  ASSERT_NE(block, s.blocks.end());
  EXPECT_EQ(block->names, (std::vector<std::string>{"node.x", "node.y"}));

  // The resolved configuration reads back to the same constants.
  const std::string resolved = resolved_config(c);
  EXPECT_NE(resolved.find("type = 'elastomer'"), std::string::npos) << resolved;
  const Case again = read_case_text(resolved, "resolved.toml");
  ASSERT_EQ(again.system.viscoelastic.size(), 2u);
  EXPECT_EQ(again.system.viscoelastic[0].branches[0].parallel_stiffness,
            e.branches[0].parallel_stiffness);
  EXPECT_EQ(again.system.first_order_count, 4);
}

TEST(ElastomerConfig, SeveralBranchesKelvinVoigtAndPreload) {
  std::string text = with_front_oring(
      viton90_text(), "k0 = \"7.0e7 N/m\"\nk1 = \"3.425e7 N/m\"\nc1 = \"14300 N*s/m\"",
      "stiffness = \"1e6 N/m\"\ndamping = \"20 N*s/m\"\n"
      "preload = \"15 N\"\n"
      "[[connector.branch]]\nk0 = \"4e7 N/m\"\nk1 = \"1e7 N/m\"\n"
      "c1 = \"2e4 N*s/m\"\n"
      "[[connector.branch]]\nk0 = \"2e7 N/m\"\nc1 = \"800 N*s/m\"");
  const Case c = read_case_text(text, "prony.toml");
  const model::ViscoelasticElement& e = c.system.viscoelastic[0];
  ASSERT_EQ(e.branches.size(), 2u);
  EXPECT_DOUBLE_EQ(e.stiffness[0], 1e6);
  EXPECT_DOUBLE_EQ(e.damping[1], 20.0);
  EXPECT_DOUBLE_EQ(e.preload_force[0], 15.0);
  EXPECT_DOUBLE_EQ(e.branches[1].parallel_stiffness[0], 0.0);  // k1 defaults to 0: Maxwell arm
  EXPECT_EQ(c.system.first_order_count, 2 * 2 + 2);
  const auto block = std::find_if(c.system.blocks.begin(), c.system.blocks.end(),
                                  [](const auto& b) { return b.owner_name == "front_oring"; });
  ASSERT_NE(block, c.system.blocks.end());
  EXPECT_EQ(block->names, (std::vector<std::string>{"node1.x", "node1.y", "node2.x", "node2.y"}));
  const Case again = read_case_text(resolved_config(c), "resolved.toml");
  EXPECT_EQ(again.system.viscoelastic[0].branches.size(), 2u);
  EXPECT_EQ(again.system.viscoelastic[0].preload_force, e.preload_force);
}

void expect_refused(const std::string& text, const std::string& key, const std::string& problem) {
  try {
    read_case_text(text, "bad.toml");
    FAIL() << "no error for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key);
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
    EXPECT_NE(e.valid().find("c1"), std::string::npos) << e.what();
  }
}

TEST(ElastomerConfig, BadConstantsNameTheKey) {
  // The front O-ring is connector[2] (after the two bearings).
  expect_refused(with_front_oring(viton90_text(), "k0 = \"7.0e7 N/m\"", "k0 = \"0 N/m\""),
                 "connector[2].k0", "must be positive");
  expect_refused(with_front_oring(viton90_text(), "k0 = \"7.0e7 N/m\"", "k0 = \"-1e7 N/m\""),
                 "connector[2].k0", "must be positive");
  expect_refused(with_front_oring(viton90_text(), "c1 = \"14300 N*s/m\"", "c1 = \"-5 N*s/m\""),
                 "connector[2].c1", "must not be negative");
  expect_refused(with_front_oring(viton90_text(), "c1 = \"14300 N*s/m\"", "c1 = \"0 N*s/m\""),
                 "connector[2].c1", "no relaxation");
  expect_refused(with_front_oring(viton90_text(), "k1 = \"3.425e7 N/m\"", "k1 = \"-3 N/m\""),
                 "connector[2].k1", "must not be negative");
  expect_refused(with_front_oring(viton90_text(), "c1 = \"14300 N*s/m\"\n", ""), "connector[2].c1",
                 "required key is missing");
}

// `material` takes the thesis' fit from data/elastomers.toml (names match ignoring case, spaces,
// '-' and '_'); an unknown one is refused with the nearest name.
TEST(ElastomerConfig, MaterialFromTheTable) {
  const std::string constants = "k0 = \"7.0e7 N/m\"\nk1 = \"3.425e7 N/m\"\nc1 = \"14300 N*s/m\"";
  const Case c = read_case_text(
      with_front_oring(viton90_text(), constants, "material = \"Viton-90\""), "material.toml");
  const auto& br = c.system.viscoelastic[0].branches.at(0);
  EXPECT_DOUBLE_EQ(br.series_stiffness[0], 7.0e7);
  EXPECT_DOUBLE_EQ(br.parallel_stiffness[1], 3.425e7);
  EXPECT_DOUBLE_EQ(br.damping[0], 14300.0);
  try {
    read_case_text(with_front_oring(viton90_text(), constants, "material = \"viton_95\""),
                   "bad.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "connector[2].material");
    EXPECT_NE(e.problem().find("did you mean \"viton_90\""), std::string::npos) << e.what();
  }
  try {
    read_case_text(with_front_oring(viton90_text(), "k0 = \"7.0e7 N/m\"",
                                    "material = \"buna_n\"\nk0 = \"7.0e7 N/m\""),
                   "both.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "connector[2].k0");
  }
}

}  // namespace
}  // namespace raceway::config
