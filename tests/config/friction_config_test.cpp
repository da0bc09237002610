// Friction keys of spring connectors in a case file (issue 14 item 8): read into the spring's
// friction law (Dahl: a bristle state block; tanh: stateless), written into the resolved
// configuration, and bad values rejected with the file, key, value and what is valid.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "raceway/config/case_config.hpp"
#include "raceway/core/error.hpp"
#include "support/test_paths.hpp"

namespace raceway::config::friction_config {

std::string friction_text() {
  std::ifstream in(std::string(RACEWAY_SOURCE_DIR) + "/examples/esa_soft_preload_friction.toml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(FrictionConfig, SoftPairExampleHasADahlBristleOnItsPreloadSpring) {
  const Case c = read_case_text(friction_text(), "soft.toml");
  const model::System& s = c.system;
  ASSERT_EQ(s.springs.size(), 1u);
  const model::SpringDamper& sp = s.springs[0];
  EXPECT_EQ(sp.friction_law, model::FrictionLaw::dahl);
  EXPECT_DOUBLE_EQ(sp.friction_force[2], 15.0);
  EXPECT_DOUBLE_EQ(sp.friction_stiffness, 15e6);
  EXPECT_EQ(s.first_order_count, 1);
  EXPECT_EQ(s.blocks.back().owner, model::StateOwner::spring);
  EXPECT_EQ(s.blocks.back().names, std::vector<std::string>{"bristle.z"});
  const std::string resolved = resolved_config(c);
  EXPECT_NE(resolved.find("friction_law = 'dahl'"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("friction_stiffness = 15000000"), std::string::npos) << resolved;
}

// Replace the example's friction lines by `keys`; the error for the resulting text.
InputError error_for(const std::string& keys) {
  std::string text = friction_text();
  const std::string lines =
      "friction_force = \"15 N\"\nfriction_law = \"dahl\"\nfriction_stiffness = \"15 N/um\"\n";
  text.replace(text.find(lines), lines.size(), keys);
  try {
    read_case_text(text, "soft.toml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << keys;
  return InputError({"", 0}, "", "", "", "");
}

TEST(FrictionConfig, BadFrictionKeysNameTheKeyValueAndWhatIsValid) {
  struct Case {
    std::string keys, key, problem, valid;
  };
  const std::vector<Case> cases = {
      {"friction_force = \"-1 N\"\nfriction_stiffness = \"1 N/um\"\n",
       "connector[0].friction_force", "negative", ">= 0"},
      {"friction_force = \"15 N\"\n", "connector[0].friction_law", "needs friction_stiffness",
       "presliding"},
      {"friction_force = \"15 N\"\nfriction_law = \"tanh\"\n", "connector[0].friction_law",
       "needs friction_velocity", "1 %"},
      {"friction_force = \"15 N\"\nfriction_law = \"coulomb\"\n", "connector[0].friction_law", "",
       "tanh"},
      {"friction_force = \"15 N\"\nfriction_stiffness = \"0 N/um\"\n",
       "connector[0].friction_stiffness", "positive", "> 0"},
      {"friction_force = \"15 N\"\nfriction_law = \"tanh\"\nfriction_velocity = \"1 mm/s\"\n"
       "friction_stiffness = \"1 N/um\"\n",
       "connector[0].friction_stiffness", "not used by tanh", "dahl"},
      {"friction_stiffness = \"1 N/um\"\n", "connector[0].friction_stiffness",
       "without a friction force", "friction_force"},
  };
  for (const Case& k : cases) {
    const InputError e = error_for(k.keys);
    const std::string what = e.what();
    EXPECT_NE(what.find("soft.toml"), std::string::npos) << what;
    EXPECT_EQ(e.key(), k.key) << what;
    EXPECT_NE(what.find(k.problem), std::string::npos) << what;
    EXPECT_NE(what.find(k.valid), std::string::npos) << what;
  }
}

TEST(FrictionConfig, TanhFrictionIsStatelessAndReadsBack) {
  std::string text = friction_text();
  const std::string lines =
      "friction_force = \"15 N\"\nfriction_law = \"dahl\"\nfriction_stiffness = \"15 N/um\"\n";
  text.replace(
      text.find(lines), lines.size(),
      "friction_force = \"15 N\"\nfriction_law = \"tanh\"\nfriction_velocity = \"1 mm/s\"\n");
  const Case c = read_case_text(text, "soft.toml");
  EXPECT_EQ(c.system.springs[0].friction_law, model::FrictionLaw::tanh);
  EXPECT_DOUBLE_EQ(c.system.springs[0].friction_velocity, 1e-3);
  EXPECT_EQ(c.system.first_order_count, 0);
  const Case again = read_case_text(resolved_config(c), "resolved.toml");
  EXPECT_EQ(again.system.springs[0].friction_law, model::FrictionLaw::tanh);
  EXPECT_EQ(again.system.springs[0].friction_velocity, 1e-3);
  EXPECT_EQ(again.system.springs[0].friction_force[2], 15.0);
}

}  // namespace raceway::config::friction_config
