// The `maxwell` connector in a case file: read into a Maxwell element that owns a first-order
// state block, written into the resolved configuration, and rejected with the key named when
// it lacks a stiffness or a damping.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "raceway/config/case_config.hpp"
#include "raceway/core/error.hpp"
#include "support/test_paths.hpp"

namespace raceway::config {
namespace {

std::string mount_text() {
  std::ifstream in(std::string(RACEWAY_SOURCE_DIR) + "/examples/viscoelastic_mount.toml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(MaxwellConfig, MountExampleOwnsOneFirstOrderState) {
  const Case c = read_case_text(mount_text(), "mount.toml");
  const model::System& s = c.system;
  ASSERT_EQ(s.viscoelastic.size(), 1u);
  EXPECT_EQ(s.viscoelastic[0].name, "mount_arm");
  EXPECT_DOUBLE_EQ(s.viscoelastic[0].branches[0].series_stiffness[2], 4e5);
  EXPECT_DOUBLE_EQ(s.viscoelastic[0].branches[0].damping[2], 400.0);
  EXPECT_EQ(s.dof_count, 1);
  EXPECT_EQ(s.first_order_count, 1);
  ASSERT_EQ(s.blocks.size(), 2u);
  EXPECT_EQ(s.blocks[1].owner_name, "mount_arm");
  EXPECT_EQ(s.blocks[1].names, std::vector<std::string>{"stroke.z"});
  EXPECT_NE(resolved_config(c).find("type = 'maxwell'"), std::string::npos) << resolved_config(c);
}

TEST(MaxwellConfig, MissingDampingNamesTheKey) {
  std::string text = mount_text();
  const std::string line = "damping = \"400 N*s/m\"\n";
  text.replace(text.find(line), line.size(), "");
  try {
    read_case_text(text, "mount.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "connector[1].damping");
    EXPECT_NE(e.problem().find("required key is missing"), std::string::npos) << e.what();
  }
}

TEST(MaxwellConfig, NoDofIsRejectedNotIgnored) {
  std::string text = mount_text();
  const std::size_t arm = text.find("type = \"maxwell\"");
  text.replace(text.find("dofs = [\"z\"]", arm), 12, "dofs = []");
  try {
    read_case_text(text, "mount.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "connector[1].dofs");
    EXPECT_NE(e.problem().find("does nothing"), std::string::npos) << e.what();
  }
}

// The same for the parallel spring_damper of the mount (it used to act on nothing, silently).
TEST(MaxwellConfig, SpringDamperWithNoDofIsRejectedNotIgnored) {
  std::string text = mount_text();
  const std::size_t spring = text.find("type = \"spring_damper\"");
  text.replace(text.find("dofs = [\"z\"]", spring), 12, "dofs = []");
  try {
    read_case_text(text, "mount.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "connector[0].dofs");
    EXPECT_NE(e.problem().find("does nothing"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace raceway::config
