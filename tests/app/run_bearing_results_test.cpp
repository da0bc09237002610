// Bearing results over time recorded by `raceway run` (<bearing>.max_pressure.inner|outer,
// <bearing>.load_zone): at a static equilibrium they equal `raceway static`'s numbers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "app/cli_runner.hpp"
#include "raceway/io/results_file.hpp"

namespace raceway::test {
namespace {

namespace fs = std::filesystem;

class BearingResultsCli : public ::testing::Test {
 protected:
  void TearDown() override {
    std::error_code ignored;
    for (const auto& p : files_) fs::remove(p, ignored);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (fs::temp_directory_path() / ("raceway_bearing_results_" +
                                                           std::to_string(::getpid()) + "_" + name))
                                 .string();
    std::ofstream(path) << text;
    files_.push_back(path);
    return path;
  }
  static std::string quoted(const std::string& path) {
    std::string q(1, '\'');
    q.append(path).push_back('\'');
    return q;
  }

  // `raceway static` of [bearing] + [load]/[displacement] tables: peak inner and outer pressure
  // over the element table, and the load zone half angle.
  struct Static {
    double inner = 0.0, outer = 0.0, half_zone = 0.0;
  };
  Static run_static(const std::string& bearing, const std::string& conditions) {
    const auto r =
        run_cli("static " + quoted(write("static.toml", bearing + conditions)) + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (r.exit_code != 0) return {};
    const auto j = nlohmann::json::parse(r.out);
    Static s;
    for (const auto& e : j["elements"]) {
      s.inner = std::max(s.inner, e["inner"]["max_pressure"].get<double>());
      s.outer = std::max(s.outer, e["outer"]["max_pressure"].get<double>());
    }
    s.half_zone = j["load_zone_half_angle"].get<double>();
    return s;
  }

  // `raceway run` of one shaft (free in `dofs`) on the bearing, loaded by `force`: first sample
  // (t = 0, the static equilibrium).
  struct Recorded {
    double inner = 0.0, outer = 0.0, zone = 0.0, loaded = 0.0;
    double x = 0.0, y = 0.0;  // shaft displacement at t = 0
  };
  Recorded run_dynamic(const std::string& bearing_table, const std::string& dofs,
                       const std::string& force) {
    const std::string text =
        "[simulation]\nduration = \"1 ms\"\nsample_rate = \"10 kHz\"\n\n"
        "[[body]]\nname = \"shaft\"\ndofs = " +
        dofs +
        "\nmass = \"2 kg\"\ndiametral_inertia = \"0.002 kg*m^2\"\n\n"
        "[[connector]]\ntype = \"bearing\"\nname = \"brg\"\n"
        "between = [\"shaft\", \"ground\"]\n[connector.bearing]\n" +
        bearing_table + "\n[[load]]\ntype = \"force\"\nbody = \"shaft\"\n" + force + "\n";
    const std::string out = write("run.h5", "");
    const auto r = run_cli("run " + quoted(write("run.toml", text)) + " -o " + quoted(out) +
                           " --quiet --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (r.exit_code != 0) return {};
    const auto results = io::read_results(out);
    Recorded d;
    d.inner = results.signal("brg.max_pressure.inner").front();
    d.outer = results.signal("brg.max_pressure.outer").front();
    d.zone = results.signal("brg.load_zone").front();
    d.loaded = results.signal("brg.loaded_elements").front();
    d.x = results.signal("shaft.x").front();
    d.y = results.signal("shaft.y").front();
    for (const auto& c : results.channels) {
      if (c.name == "brg.max_pressure.inner") {
        EXPECT_EQ(c.unit, "Pa");
      }
      if (c.name == "brg.load_zone") {
        EXPECT_EQ(c.unit, "rad");
      }
    }
    return d;
  }

  std::vector<std::string> files_;
};

// Harris 209 (P_d = 15 µm) under the 4.45 kN radial load of Harris' example, and with 1.5 kN of
// thrust added (every ball's contact angle differs): the peak pressures equal those of
// `raceway static` within 1e-6 relative, the load zone equals twice its half angle (1e-9 rad).
TEST_F(BearingResultsCli, BallPressureAndLoadZoneMatchStatics) {
  const std::string bearing =
      "catalogue = \"Harris 209 deep groove\"\ndiametral_clearance = \"0.015 mm\"\n";
  for (const bool thrust : {false, true}) {
    const Static s = run_static("[bearing]\n" + bearing,
                                thrust ? "[load]\nradial_x = \"4.45 kN\"\naxial = \"1.5 kN\"\n"
                                       : "[load]\nradial_x = \"4.45 kN\"\n");
    const Recorded d = run_dynamic(bearing, "[\"x\", \"y\", \"z\", \"theta_x\", \"theta_y\"]",
                                   thrust ? "x = \"4.45 kN\"\nz = \"1.5 kN\"" : "x = \"4.45 kN\"");
    ASSERT_GT(s.inner, 1e9) << thrust;  // GPa range (Harris: ~2 GPa for this example)
    EXPECT_NEAR(d.inner / s.inner, 1.0, 1e-6) << thrust << ": " << d.inner << " vs " << s.inner;
    EXPECT_NEAR(d.outer / s.outer, 1.0, 1e-6) << thrust << ": " << d.outer << " vs " << s.outer;
    EXPECT_NEAR(d.zone, 2.0 * s.half_zone, 1e-9) << thrust;
    if (!thrust) {
      EXPECT_LT(d.zone, std::numbers::pi);  // clearance: less than Stribeck's ±90°
      EXPECT_GT(d.zone, 0.5 * std::numbers::pi);
    }
  }
}

// Rail-axle cylindrical roller bearing (with 30 µm diametral clearance) under 60 kN radial (x, y
// free; no tilt): the most loaded slice's line-contact pressure equals `raceway static`'s within
// 1e-6 relative, and the load zone twice its half angle. (Without clearance the zone edge lies
// exactly on ψ = ±90°, where `raceway static`'s 0.1° scan reports π + π/1800 for rollers; the
// run's is π, see ZeroClearanceLoadZoneIsStribecks180Degrees.)
TEST_F(BearingResultsCli, RollerPressureMatchesStatics) {
  const std::string bearing = "catalogue = \"F-803419.ZL\"\ndiametral_clearance = \"0.03 mm\"\n";
  const Static s =
      run_static("[bearing]\n" + bearing,
                 "[load]\nradial_x = \"60 kN\"\n[displacement]\nz = 0\ntheta_x = 0\ntheta_y = 0\n");
  const Recorded d = run_dynamic(bearing, "[\"x\", \"y\"]", "x = \"60 kN\"");
  ASSERT_GT(s.inner, 1e8);
  EXPECT_NEAR(d.inner / s.inner, 1.0, 1e-6) << d.inner << " vs " << s.inner;
  EXPECT_NEAR(d.outer / s.outer, 1.0, 1e-6) << d.outer << " vs " << s.outer;
  EXPECT_GT(d.inner, d.outer);  // convex inner race: smaller effective radius
  EXPECT_NEAR(d.zone, 2.0 * s.half_zone, 1e-9);
}

// Stribeck: a radially loaded bearing without clearance is loaded over ±90°, a load zone of π
// (not the element count's 2π·loaded/Z, which is 2π·4/9 or 2π·5/9 for 9 balls), for balls and
// for rollers.
TEST_F(BearingResultsCli, ZeroClearanceLoadZoneIsStribecks180Degrees) {
  const Recorded ball =
      run_dynamic("catalogue = \"SKF 6205-2RS JEM\"\n", "[\"x\", \"y\"]", "x = \"2 kN\"");
  EXPECT_NEAR(ball.zone, std::numbers::pi, 1e-9);
  EXPECT_GT(ball.loaded, 0.0);
  const Recorded roller =
      run_dynamic("catalogue = \"F-803419.ZL\"\n", "[\"x\", \"y\"]", "x = \"60 kN\"");
  EXPECT_NEAR(roller.zone, std::numbers::pi, 1e-9);
}

// A zone narrower than the 3° scan step, between two scan points: Harris 209 (P_d = 15 µm) under
// 0.2 mN towards ψ = 40° (ball 1's azimuth, between the scan points 39° and 42°) carries it on
// one ball, and a deep-groove ball at ψ is loaded where r cos(ψ − 40°) > P_d/2 (p = 0, q = A −
// P_d/2 + r cos(ψ − 40°) > A), r the radial displacement: load zone 2 acos(P_d/(2r)), to 1e-9 rad.
// (`raceway static` finds no equilibrium at this load: its tolerance is relative to the load.)
TEST_F(BearingResultsCli, NarrowZoneBetweenScanPointsAgainstClosedForm) {
  const double force = 2e-4, direction = 40.0 * std::numbers::pi / 180.0;
  // Full precision: the single ball carries the load only if it points exactly at it.
  char components[128];
  std::snprintf(components, sizeof components, "x = %.17g\ny = %.17g", force * std::cos(direction),
                force * std::sin(direction));
  const Recorded d =
      run_dynamic("catalogue = \"Harris 209 deep groove\"\ndiametral_clearance = \"0.015 mm\"\n",
                  "[\"x\", \"y\"]", components);
  EXPECT_EQ(d.loaded, 1.0);
  const double r = std::hypot(d.x, d.y);
  const double expected = 2.0 * std::acos(7.5e-6 / r);
  EXPECT_NEAR(d.zone, expected, 1e-9) << "r = " << r;
  EXPECT_GT(d.zone, 0.005);
  EXPECT_LT(d.zone, 3.0 * std::numbers::pi / 180.0);  // narrower than the scan step
}

}  // namespace
}  // namespace raceway::test
