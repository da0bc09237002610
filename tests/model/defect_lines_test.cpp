// Every defect gives the spectral lines the literature says it gives (issue 5; thesis ch. 6 and
// §8.2; DESIGN.md §2), each checked within one frequency bin on a steady run of the thesis
// 2-DOF case (shaft free in x, y on two preloaded 8-ball angular-contact bearings, 5000 rpm,
// gravity along +x): f_shaft 83.33 Hz, f_c 35.00 Hz, BPF = BPFO 280.0 Hz, BPFI 386.7 Hz,
// BSF 229.9 Hz. Each run: 0.15 s transient dropped, then 1 s (1 Hz bins) at 20 kHz.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "raceway/config/case_config.hpp"
#include "raceway/kinematics/frequencies.hpp"
#include "raceway/model/equilibrium.hpp"
#include "raceway/signal/envelope.hpp"
#include "raceway/signal/peaks.hpp"
#include "raceway/signal/spectrum.hpp"
#include "raceway/solver/integrator.hpp"
#include "raceway/surface/surface_model.hpp"

namespace raceway {
namespace {

constexpr double kRate = 20000.0;
constexpr double kTransient = 0.15;
constexpr double kWindow = 1.0;

std::string bearing_block(const std::string& name, const std::string& position,
                          const std::string& orientation, int elements,
                          const std::string& defects) {
  return "[[connector]]\ntype = \"bearing\"\nname = \"" + name +
         "\"\nbetween = [\"shaft\", \"ground\"]\npositions = [\"" + position + "\", \"" + position +
         "\"]\norientation = \"" + orientation +
         "\"\npreload = \"10 N\"\n"
         "[connector.bearing]\ntype = \"angular_contact_ball\"\nelements = " +
         std::to_string(elements) +
         "\nelement_diameter = \"7.9375 mm\"\npitch_diameter = \"44.96 mm\"\n"
         "contact_angle = \"25 deg\"\ninner_groove_curvature = 0.52\n"
         "outer_groove_curvature = 0.52\n" +
         defects + "\n";
}

// The thesis 2-DOF case with `front` and `rear` defect tables (TOML, [[connector.defect]]).
std::string thesis_case(const std::string& front, const std::string& rear, int elements = 8,
                        const std::string& extra = "", bool gravity = true) {
  return "[simulation]\nduration = \"1.15 s\"\nsample_rate = \"20 kHz\"\n"
         "relative_tolerance = 1e-7\n"
         "[[body]]\nname = \"shaft\"\ndofs = [\"x\", \"y\"]\nmass = \"5.5 kg\"\n"
         "diametral_inertia = \"0.0413 kg*m^2\"\ndamping = \"300 N*s/m\"\n"
         "[body.speed]\ntype = \"constant\"\nspeed = \"5000 rpm\"\n" +
         bearing_block("front", "-100 mm", "+z", elements, front) +
         bearing_block("rear", "100 mm", "-z", elements, rear) +
         (gravity ? "[[load]]\ntype = \"gravity\"\ndirection = \"x\"\n" : "") + extra;
}

struct SteadyRun {
  std::vector<double> x, y;  // shaft displacement after the transient [m]
  std::vector<double> ax;    // shaft acceleration along x [m/s²] (what an accelerometer reads)
  kinematics::DefectFrequencies f;
  double shaft_hz = 5000.0 / 60.0;
};

SteadyRun simulate(const std::string& text) {
  config::Case c = config::read_case_text(text, "defect_lines_test");
  model::SystemData data = model::make_data(c.system);
  const int n = c.system.dof_count;
  std::vector<double> y0(2 * static_cast<size_t>(n), 0.0);
  const auto eq = model::static_equilibrium(c.system, data);
  std::copy(eq.displacement.begin(), eq.displacement.end(), y0.begin());
  SteadyRun run;
  run.f = kinematics::defect_frequencies(c.system.bearings[0].model.geometry, run.shaft_hz);
  model::SystemData probe = model::make_data(c.system);
  std::vector<double> ydot(y0.size());
  const auto outcome = solver::integrate(
      c.system, data, y0, 0.0, kTransient + kWindow, 1.0 / kRate, c.simulation.solver,
      [&](double t, const std::vector<double>& y) {
        if (t >= kTransient - 1e-9 && run.x.size() < static_cast<size_t>(kWindow * kRate)) {
          run.x.push_back(y[0]);
          run.y.push_back(y[1]);
          model::rhs(c.system, probe, t, y.data(), ydot.data());
          run.ax.push_back(ydot[static_cast<size_t>(n)]);
        }
        return true;
      });
  EXPECT_TRUE(outcome.complete) << outcome.message;
  return run;
}

struct Line {
  double frequency = 0.0, amplitude = 0.0;
};

// Strongest bin within ±2 bins of f.
Line line_near(const signal::Spectrum& s, double f) {
  const auto centre = static_cast<long>(std::lround(f / s.resolution));
  Line best;
  for (long k = std::max(1L, centre - 2);
       k <= std::min<long>(centre + 2, static_cast<long>(s.value.size()) - 1); ++k) {
    if (s.value[static_cast<size_t>(k)] > best.amplitude) {
      best = {s.frequency[static_cast<size_t>(k)], s.value[static_cast<size_t>(k)]};
    }
  }
  return best;
}

// Median of the spectrum over ±40 bins around f, leaving out ±4 bins: the floor a line stands on.
double floor_near(const signal::Spectrum& s, double f) {
  const auto centre = static_cast<long>(std::lround(f / s.resolution));
  std::vector<double> v;
  for (long k = std::max(1L, centre - 40);
       k <= std::min<long>(centre + 40, static_cast<long>(s.value.size()) - 1); ++k) {
    if (std::abs(k - centre) > 4) v.push_back(s.value[static_cast<size_t>(k)]);
  }
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// A line at f: the local maximum lies within one bin of f and stands `factor` above its floor.
void expect_line(const signal::Spectrum& s, double f, const std::string& what,
                 double factor = 10.0) {
  const Line l = line_near(s, f);
  EXPECT_NEAR(l.frequency, f, s.resolution) << what << ": strongest bin near " << f << " Hz";
  EXPECT_GT(l.amplitude, factor * floor_near(s, f))
      << what << " at " << f << " Hz: " << l.amplitude << " over floor " << floor_near(s, f);
}

signal::Spectrum spectrum_of(const std::vector<double>& x) {
  return signal::amplitude_spectrum(x, kRate, signal::Window::hann);
}

const std::string kOuterPit =
    "[[connector.defect]]\ntype = \"pit\"\nsurface = \"outer_race\"\nshape = \"step\"\n"
    "width = \"1 mm\"\ndepth = \"20 um\"\nlocation = \"0 deg\"\n";

// Outer-race pit in the load zone → BPFO and its harmonics (thesis §8.2.8.1; rail Fig. 9); the
// envelope spectrum's strongest line is labelled BPFO (issue 6, simulated data).
TEST(DefectLines, OuterRacePitGivesBpfoAndHarmonics) {
  const SteadyRun run = simulate(thesis_case(kOuterPit, ""));
  const auto s = spectrum_of(run.x);
  // BPFO is also the ball passage frequency of a healthy bearing: the pit must raise it.
  const auto healthy = spectrum_of(simulate(thesis_case("", "")).x);
  for (int k = 1; k <= 3; ++k) {
    expect_line(s, k * run.f.bpfo, std::to_string(k) + "xBPFO");
    EXPECT_GT(line_near(s, k * run.f.bpfo).amplitude,
              3 * line_near(healthy, k * run.f.bpfo).amplitude)
        << k << "xBPFO against the healthy bearing";
  }
  const auto env = signal::envelope_spectrum(run.ax, kRate);
  signal::PeakOptions options;
  options.min_frequency = 10.0;
  auto peaks = signal::find_peaks(env.spectrum, options);
  ASSERT_FALSE(peaks.empty());
  signal::label_peaks(peaks, signal::fault_family_lines(run.f, run.shaft_hz));
  EXPECT_EQ(peaks.front().label, "BPFO") << peaks.front().frequency << " Hz";
}

// Inner-race pit: BPFI with sidebands at ± f_shaft and the shaft line itself (the pit is
// carried through the load zone once per turn; thesis §8.2.8.2); envelope labelled BPFI.
TEST(DefectLines, InnerRacePitGivesBpfiWithShaftSidebands) {
  const std::string pit =
      "[[connector.defect]]\ntype = \"pit\"\nsurface = \"inner_race\"\nshape = \"step\"\n"
      "width = \"1 mm\"\ndepth = \"20 um\"\nlocation = \"0 deg\"\n";
  const SteadyRun run = simulate(thesis_case(pit, ""));
  const auto s = spectrum_of(run.x);
  expect_line(s, run.f.bpfi, "BPFI");
  expect_line(s, run.f.bpfi - run.shaft_hz, "BPFI-f_shaft");
  expect_line(s, run.f.bpfi + run.shaft_hz, "BPFI+f_shaft");
  expect_line(s, run.shaft_hz, "f_shaft");
  const auto env = signal::envelope_spectrum(run.ax, kRate);
  signal::PeakOptions options;
  options.min_frequency = 100.0;  // above the shaft-rate modulation lines
  auto peaks = signal::find_peaks(env.spectrum, options);
  ASSERT_FALSE(peaks.empty());
  signal::label_peaks(peaks, signal::fault_family_lines(run.f, run.shaft_hz));
  EXPECT_EQ(peaks.front().label, "BPFI") << peaks.front().frequency << " Hz";
}

// Ball pit: it strikes a race twice per ball revolution → 2·BSF, modulated by the cage as the
// ball goes round the load zone → 2·BSF ± FTF (thesis §8.2.8.4).
TEST(DefectLines, BallPitGivesTwiceBsfWithCageSidebands) {
  const std::string pit =
      "[[connector.defect]]\ntype = \"pit\"\nsurface = \"element\"\nelement = 0\n"
      "shape = \"step\"\nwidth = \"0.5 mm\"\ndepth = \"20 um\"\nlocation = \"0 deg\"\n";
  const SteadyRun run = simulate(thesis_case(pit, ""));
  const auto s = spectrum_of(run.x);
  expect_line(s, 2 * run.f.bsf, "2xBSF");
  expect_line(s, 2 * run.f.bsf - run.f.ftf, "2xBSF-FTF");
  expect_line(s, 2 * run.f.bsf + run.f.ftf, "2xBSF+FTF");
}

// One off-sized ball → the cage frequency (thesis §8.2.6.1); a healthy bearing has no f_c line.
TEST(DefectLines, OneOffSizedBallGivesCageFrequency) {
  const std::string ball =
      "[[connector.defect]]\ntype = \"off_sized\"\nelements = [2]\n"
      "diameter_deviation = \"1 um\"\n";
  const SteadyRun sized = simulate(thesis_case(ball, ball));
  const SteadyRun healthy = simulate(thesis_case("", ""));
  const auto s = spectrum_of(sized.x);
  expect_line(s, sized.f.ftf, "f_c");
  const double healthy_fc = line_near(spectrum_of(healthy.x), healthy.f.ftf).amplitude;
  EXPECT_GT(line_near(s, sized.f.ftf).amplitude, 100 * healthy_fc);
}

// Symmetric sets repeat every 2π/m of cage travel → lines at multiples of m·f_c only (thesis
// Table 6.1): Z = 8 with balls {0, 4} → 2 f_c, {0, 2, 4, 6} → 4 f_c, and no f_c line. For
// Z = 7 any arrangement ({0, 2, 4} here) → f_c (§8.2.6.4).
TEST(DefectLines, SymmetricOffSizedSetsGiveMultiplesOfCageFrequency) {
  const auto sized = [](const std::string& list) {
    return "[[connector.defect]]\ntype = \"off_sized\"\nelements = " + list +
           "\ndiameter_deviation = \"1 um\"\n";
  };
  for (const auto& [list, m] :
       {std::pair{std::string("[0, 4]"), 2}, std::pair{std::string("[0, 2, 4, 6]"), 4}}) {
    const SteadyRun run = simulate(thesis_case(sized(list), sized(list)));
    const auto s = spectrum_of(run.x);
    expect_line(s, m * run.f.ftf, list + ": " + std::to_string(m) + "xf_c");
    EXPECT_LT(line_near(s, run.f.ftf).amplitude, 1e-3 * line_near(s, m * run.f.ftf).amplitude)
        << list << ": no f_c line";
  }
  const SteadyRun odd = simulate(thesis_case(sized("[0, 2, 4]"), sized("[0, 2, 4]"), 7));
  expect_line(spectrum_of(odd.x), odd.f.ftf, "Z = 7: f_c");
}

std::string waviness(const std::string& surface, int order, const std::string& amplitude) {
  return "[[connector.defect]]\ntype = \"waviness\"\nsurface = \"" + surface + "\"\norders = [" +
         std::to_string(order) + "]\namplitudes = [\"" + amplitude + "\"]\n";
}

// Outer-race waviness: N = Z → BPF and harmonics; N = Z ± 1 drives radial vibration at BPF and
// N = Z does not (Wardle; thesis §8.2.3) — without a radial load, where symmetry makes N = Z
// purely axial (under gravity N = Z modulates the preload and so the sag, and does shake x);
// N = 12 with Z = 8 moves the vibration from BPF to its harmonics (thesis Fig. 6.26, 2 µm:
// there 2·BPF dominates; with our bearing 3·BPF = 840 Hz is the strongest, 2·BPF > 3 × BPF).
TEST(DefectLines, OuterRaceWavinessLines) {
  const auto bpf_amplitude = [](const SteadyRun& run) {
    return line_near(spectrum_of(run.x), run.f.bpfo).amplitude;
  };
  const SteadyRun n8 = simulate(
      thesis_case(waviness("outer_race", 8, "0.5 um"), waviness("outer_race", 8, "0.5 um")));
  const auto s8 = spectrum_of(n8.x);
  expect_line(s8, n8.f.bpfo, "N=8: BPF");
  expect_line(s8, 2 * n8.f.bpfo, "N=8: 2xBPF");
  const auto unloaded = [](int order) {
    return simulate(thesis_case(waviness("outer_race", order, "0.5 um"),
                                waviness("outer_race", order, "0.5 um"), 8, "", false));
  };
  const double radial_8 = bpf_amplitude(unloaded(8));
  EXPECT_GT(bpf_amplitude(unloaded(9)), 100 * radial_8);
  EXPECT_GT(bpf_amplitude(unloaded(7)), 100 * radial_8);

  const SteadyRun n12 =
      simulate(thesis_case(waviness("outer_race", 12, "2 um"), waviness("outer_race", 12, "2 um")));
  const auto s12 = spectrum_of(n12.x);
  EXPECT_GT(line_near(s12, 2 * n12.f.bpfo).amplitude, 3 * line_near(s12, n12.f.bpfo).amplitude);
}

// Inner-race waviness of order N = iZ ± 1 → lines at iZ (f_i − f_c) ± f_i (thesis eq. 6.7,
// Yhland): N = 9 and N = 7 with Z = 8 → BPFI ± f_shaft.
TEST(DefectLines, InnerRaceWavinessLines) {
  for (int order : {7, 9}) {
    const SteadyRun run = simulate(thesis_case(waviness("inner_race", order, "0.5 um"),
                                               waviness("inner_race", order, "0.5 um")));
    const auto s = spectrum_of(run.x);
    const double zi = 8 * (run.shaft_hz - run.f.ftf);
    const double line = order == 9 ? zi + run.shaft_hz : zi - run.shaft_hz;
    expect_line(s, line, "N=" + std::to_string(order) + ": iZ(f_i - f_c) ± f_i");
  }
}

// A ball with a wavy surface (even order N) → the cage frequency and its wave passage
// frequency N·BSF (thesis §8.2.5.1); the labeller names the N·BSF peak through the surface
// layer's wave passage list.
TEST(DefectLines, WavyBallGivesCageAndWavePassageFrequencies) {
  const std::string wavy =
      "[[connector.defect]]\ntype = \"waviness\"\nsurface = \"element\"\nelements = [0]\n"
      "orders = [4]\namplitudes = [\"0.2 um\"]\n";
  config::Case c = config::read_case_text(thesis_case(wavy, ""), "wavy");
  const auto waves = surface::wave_passage_frequencies(
      c.system.bearings[0].surface.defects, c.system.bearings[0].model.geometry, 5000.0 / 60.0);
  ASSERT_EQ(waves.size(), 1u);
  const SteadyRun run = simulate(thesis_case(wavy, ""));
  EXPECT_NEAR(waves[0].frequency, 4 * run.f.bsf, 1e-9);
  const auto s = spectrum_of(run.x);
  expect_line(s, run.f.ftf, "f_c");
  expect_line(s, 4 * run.f.bsf, "4xBSF wave passage");
  signal::PeakOptions options;
  options.min_frequency = 600.0;
  options.max_frequency = 1200.0;
  auto peaks = signal::find_peaks(s, options);
  ASSERT_FALSE(peaks.empty());
  signal::label_peaks(peaks, {}, {{"WPF_e(N=4)", waves[0].frequency}});
  EXPECT_EQ(peaks.front().label, "WPF_e(N=4)") << peaks.front().frequency << " Hz";
}

std::string misalignment(const std::string& ring, const std::string& angle) {
  return "[[connector.defect]]\ntype = \"misalignment\"\nring = \"" + ring + "\"\nangle = \"" +
         angle + "\"\n";
}

// Misalignment (thesis §8.2.7): inner rings tilted → the tilt turns with the shaft → f_shaft.
// Outer rings tilted: the tilt stands still and a set of identical balls repeats every 2π/Z of
// cage travel, so the lines are BPF and harmonics and there is no f_c line (the thesis reports
// f_c, which needs the balls to differ: with one off-sized ball f_c appears). Opposite senses in
// the two bearings, as in the thesis, keep the shaft's net tilt load zero.
TEST(DefectLines, MisalignmentLines) {
  const SteadyRun inner =
      simulate(thesis_case(misalignment("inner", "1 mrad"), misalignment("inner", "-1 mrad")));
  expect_line(spectrum_of(inner.x), inner.shaft_hz, "inner misalignment: f_shaft");
  const SteadyRun outer =
      simulate(thesis_case(misalignment("outer", "1 mrad"), misalignment("outer", "-1 mrad")));
  const auto s = spectrum_of(outer.x);
  expect_line(s, outer.f.bpfo, "outer misalignment: BPF");
  EXPECT_LT(line_near(s, outer.f.ftf).amplitude, 1e-3 * line_near(s, outer.f.bpfo).amplitude);
}

// Combined defects give the union of their lines (thesis §8.4.2): an outer-race pit in the front
// bearing, an off-sized ball in the rear one, and an unbalance on the shaft → BPFO, f_c and
// f_shaft together.
TEST(DefectLines, CombinedDefectsGiveTheUnionOfTheirLines) {
  const std::string ball =
      "[[connector.defect]]\ntype = \"off_sized\"\nelements = [2]\n"
      "diameter_deviation = \"1 um\"\n";
  const std::string unbalance =
      "[[load]]\ntype = \"unbalance\"\nbody = \"shaft\"\nmass = \"2 g\"\neccentricity = \"10 "
      "mm\"\n";
  const SteadyRun run = simulate(thesis_case(kOuterPit, ball, 8, unbalance));
  const auto s = spectrum_of(run.x);
  expect_line(s, run.f.bpfo, "BPFO");
  expect_line(s, run.f.ftf, "f_c");
  expect_line(s, run.shaft_hz, "f_shaft");
}

}  // namespace
}  // namespace raceway
