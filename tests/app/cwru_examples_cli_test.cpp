// The simulated CWRU drive-end cases (examples/cwru_6205_*_pit.toml, issue 13): each run, 2 s
// of its 10 s, diagnosed from its own configuration (bearing and speed from the run) gives the
// family of its pit. The comparison with the measured records (noise at the measured level,
// harmonic ratios, figure) is examples/cwru_compare.py, which needs ../shared/data/cwru.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "../support/scratch_directory.hpp"
#include "cli_runner.hpp"

namespace raceway {
namespace {

TEST(CliCwruExamples, SimulatedPitsAreDiagnosedAsTheirFamily) {
  test::ScratchDirectory dir;
  for (const auto& [example, family] : {std::pair<std::string, std::string>{"inner", "inner"},
                                        {"outer", "outer"},
                                        {"ball", "element"}}) {
    const std::string out = dir.file(example + ".h5");
    auto r = test::run_cli("run examples/cwru_6205_" + example + "_pit.toml --duration '2 s' -o '" +
                           out + "' --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = test::run_cli("diagnose '" + out + "' --signal housing.acceleration.x --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["verdict"], family) << example << ": " << j["reason"];
    EXPECT_NEAR(j["nominal_shaft_hz"].get<double>(), 1797.0 / 60.0, 1e-3 * 1797.0 / 60.0);
  }
}

}  // namespace
}  // namespace raceway
