// Bearing connectors of a case text, read without building the System.
#include "raceway/config/case_summary.hpp"

#include <gtest/gtest.h>

#include "raceway/core/error.hpp"

namespace raceway::config {
namespace {

// Two bearings and a spring; the case names an excitation file that does not exist and a body
// the reader of a whole case would reject (no mass): the summary needs neither.
const char* const kCase = R"(
[[body]]
name = "shaft"
dofs = ["x"]

[excitation]
type = "file"
path = "missing.csv"

[[connector]]
type = "spring_damper"
between = ["shaft", "ground"]

[[connector]]
type = "bearing"
name = "front"
between = ["shaft", "housing"]
preload = "10 N"
[connector.bearing]
catalogue = "SKF 6205-2RS JEM"

[[connector]]
type = "bearing"
between = ["shaft", "ground"]
[connector.bearing]
type = "deep_groove_ball"
elements = 2
)";

TEST(BearingConnectors, NamesBodiesAndBearingsInCaseOrder) {
  const auto connectors = bearing_connectors(kCase, "case.toml");
  ASSERT_EQ(connectors.size(), 2u);
  EXPECT_EQ(connectors[0].name, "front");
  EXPECT_EQ(connectors[0].inner_body, "shaft");
  EXPECT_EQ(connectors[0].outer_body, "housing");
  ASSERT_TRUE(connectors[0].bearing);
  EXPECT_EQ(connectors[0].bearing->elements, 9);  // the catalogue's 6205: 9 balls
  EXPECT_EQ(connectors[0].error, "");
  // Unnamed: the name the case reader gives it; a bearing that cannot be read says why, with
  // the file and key.
  EXPECT_EQ(connectors[1].name, "bearing_2");
  EXPECT_EQ(connectors[1].outer_body, "ground");
  EXPECT_FALSE(connectors[1].bearing);
  EXPECT_NE(connectors[1].error.find("case.toml"), std::string::npos) << connectors[1].error;
  EXPECT_NE(connectors[1].error.find("connector[2].bearing"), std::string::npos)
      << connectors[1].error;
}

TEST(BearingConnectors, NoConnectorsAndBadText) {
  EXPECT_TRUE(bearing_connectors("[[body]]\nname = \"shaft\"\n", "case.toml").empty());
  EXPECT_THROW(bearing_connectors("[[connector]\n", "case.toml"), InputError);
  EXPECT_THROW(bearing_connectors("connector = 3\n", "case.toml"), InputError);
}

}  // namespace
}  // namespace raceway::config
