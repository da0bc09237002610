// config::override_case_text: one key path of a case written over, as a sweep axis writes it
// (the Python API's Case.set, docs/python.md); a path the case does not have is an InputError
// naming the key, the value and the valid entries.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "raceway/config/case_config.hpp"
#include "raceway/config/sweep_file.hpp"
#include "raceway/core/error.hpp"
#include "support/test_paths.hpp"

namespace raceway::test {
namespace {

std::string thesis_2dof_text() {
  std::ifstream in(std::string(RACEWAY_SOURCE_DIR) + "/examples/thesis_2dof.toml");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CaseOverride, WritesTheNamedConnectorAndKeepsTheOthers) {
  const std::string text = config::override_case_text(thesis_2dof_text(), "thesis_2dof.toml",
                                                      "connector[rear].preload", "\"40 N\"");
  const config::Case base = config::read_case_text(thesis_2dof_text(), "thesis_2dof.toml");
  const config::Case changed = config::read_case_text(text, "thesis_2dof.toml");
  // Only the rear bearing's preload changed: the resolved text differs, and a second override
  // back to 10 N resolves to the base case again.
  EXPECT_NE(config::resolved_config(changed), config::resolved_config(base));
  const std::string back =
      config::override_case_text(text, "thesis_2dof.toml", "connector[1].preload", "\"10 N\"");
  EXPECT_EQ(config::resolved_config(config::read_case_text(back, "thesis_2dof.toml")),
            config::resolved_config(base));
}

TEST(CaseOverride, AMissingEntryNamesTheKeyAndTheValidNames) {
  try {
    (void)config::override_case_text(thesis_2dof_text(), "thesis_2dof.toml",
                                     "connector[rera].preload", "\"40 N\"");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "connector[rera].preload");
    EXPECT_EQ(e.where().file, "thesis_2dof.toml");
    EXPECT_NE(e.problem().find("did you mean \"rear\""), std::string::npos) << e.what();
    EXPECT_NE(e.valid().find("\"front\""), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)config::override_case_text(thesis_2dof_text(), "t", "simulation..x", "1"),
               InputError);
  EXPECT_THROW((void)config::override_case_text(thesis_2dof_text(), "t", "nosuch.table.key", "1"),
               InputError);
  EXPECT_THROW((void)config::override_case_text(thesis_2dof_text(), "t", "simulation.duration",
                                                "\"unterminated"),
               InputError);
}

}  // namespace
}  // namespace raceway::test
