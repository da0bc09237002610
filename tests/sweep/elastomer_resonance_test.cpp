// A run-up through the damped resonance of a mass on an elastomer (standard linear solid) support
// peaks at the speed `modes` predicts from the augmented first-order system. The case: 1 kg on
// K0 = K1 = 1e6 N/m, c1 = 200 N s/m (relaxed 5e5 N/m), unbalanced: the cubic
// m c1 s³ + m (K0 + K1) s² + K0 c1 s + K0 K1 = 0 has f_d = 112.75 Hz, ζ = 0.035, and the steady
// unbalance response |X| = m_u e ω²/|K*(ω) − m ω²| peaks at 112.96 Hz (6778 rpm, numpy on a
// 0.01 rad/s grid). Run-up in 40 rpm steps (0.6 %), each case from the last one's state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "raceway/config/case_config.hpp"
#include "raceway/model/equilibrium.hpp"
#include "raceway/model/modes.hpp"
#include "raceway/sweep/dataset_file.hpp"
#include "raceway/sweep/executor.hpp"
#include "raceway/sweep/sweep_plan.hpp"
#include "support/scratch_directory.hpp"

namespace raceway::test {
namespace {

constexpr const char* kElastomerRotor = R"([simulation]
duration = "0.5 s"
sample_rate = "5 kHz"

[[body]]
name = "ring"
dofs = ["x"]
mass = "1 kg"
[body.speed]
type = "constant"
speed = "6400 rpm"

[[connector]]
type = "elastomer"
name = "mount"
between = ["ring", "ground"]
dofs = ["x"]
k0 = "1e6 N/m"
k1 = "1e6 N/m"
c1 = "200 N*s/m"

[[load]]
type = "unbalance"
body = "ring"
mass = "1 g"
eccentricity = "10 mm"
)";

TEST(ElastomerResonance, RunUpPeaksAtTheSpeedModesPredicts) {
  const ScratchDirectory dir;
  std::ofstream(dir.file("rotor.toml")) << kElastomerRotor;
  std::string values;
  for (int rpm = 6400; rpm <= 7200; rpm += 40) {
    values += '"';
    values += std::to_string(rpm);
    values += " rpm\", ";
  }
  std::string sweep_text =
      "[sweep]\nbase = \"rotor.toml\"\n[[sweep.axis]]\nkey = \"body[ring].speed.speed\"\n";
  sweep_text += "values = [";
  sweep_text += values;
  sweep_text += "]\n";
  sweep_text += R"(continuation = true
[[sweep.output]]
name = "x_pp"
type = "peak_to_peak"
signal = "ring.x"
skip = "0.3 s"
)";
  std::ofstream(dir.file("runup.toml")) << sweep_text;
  // modes: the damped frequency of the augmented system.
  const config::Case c = config::read_case(dir.file("rotor.toml"));
  model::SystemData data = model::make_data(c.system);
  const auto eq = model::static_equilibrium(c.system, data);
  const model::ModalAnalysis modal = model::modal_analysis(c.system, data, eq.displacement);
  ASSERT_EQ(modal.damped.size(), 1u);
  const double predicted_rpm = 60.0 * modal.damped[0].frequency;
  EXPECT_NEAR(modal.damped[0].frequency, 112.75, 0.01);  // the cubic's root (header)

  const config::SweepPlan plan = sweep::read_sweep(dir.file("runup.toml"));
  sweep::SweepOptions options;
  options.jobs = 1;
  options.quiet = true;
  sweep::run_local(plan, dir.file("runup.h5"), options);
  const sweep::DatasetContents d = sweep::read_dataset(dir.file("runup.h5"));
  const auto& x_pp = d.outputs.at("x_pp");
  const auto& speed = d.parameters.at("body[ring].speed.speed");
  const std::size_t peak =
      static_cast<std::size_t>(std::max_element(x_pp.begin(), x_pp.end()) - x_pp.begin());
  ASSERT_GT(peak, 0u);
  ASSERT_LT(peak + 1, x_pp.size()) << "the peak is inside the run-up";
  EXPECT_NEAR(speed[peak] / predicted_rpm, 1.0, 0.03)
      << "peak at " << speed[peak] << " rpm, modes " << predicted_rpm << " rpm";
  // Closer than the grid: the steady peak is 0.2 % above f_d, the step 0.6 %.
  EXPECT_NEAR(speed[peak] / predicted_rpm, 1.0, 0.008);
}

}  // namespace
}  // namespace raceway::test
