// [body.speed] and [excitation] tables: units into SI, defaults, and one message per rule.
#include "raceway/config/motion_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

#include "support/constants.hpp"

namespace raceway::config {
namespace {

constexpr double kG = 9.80665;
using ::raceway::test::constants::kPi;
// Run parameters passed to read_excitation.
constexpr double kDuration = 1.0;
constexpr double kSampleRate = 20000.0;

model::SpeedProfile speed(const std::string& text) {
  const toml::table root = parse_toml_text(text, "case.toml");
  TableReader reader(root, "case.toml", "body.speed");
  return read_speed_profile(reader);
}

ExcitationSpec excitation(const std::string& text, const std::string& file = "case.toml",
                          double duration = kDuration, double sample_rate = kSampleRate) {
  const toml::table root = parse_toml_text(text, file);
  TableReader reader(root, file, "excitation");
  return read_excitation(reader, duration, sample_rate);
}

// The InputError `action` raises (fails the test when none is raised).
InputError error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError";
  return InputError({}, "", "", "");
}

// Expect an error on `key` at `line` whose message contains `text`.
void expect_error(const InputError& error, const std::string& key, int line,
                  const std::string& text) {
  EXPECT_EQ(error.key(), key) << error.what();
  EXPECT_EQ(error.where().line, line) << error.what();
  EXPECT_NE(std::string(error.what()).find(text), std::string::npos)
      << "'" << text << "' not in: " << error.what();
}

// ----- speed ---------------------------------------------------------------------------------

TEST(MotionConfig, SpeedProfilesReadUnits) {
  EXPECT_NEAR(speed("type = \"constant\"\nspeed = \"900 rpm\"").at(0.0).speed, 30.0 * kPi, 1e-12);
  const model::SpeedProfile ramp =
      speed("type = \"ramp\"\nend_speed = 94.2\nramp_time = \"20 ms\"");
  EXPECT_NEAR(ramp.at(0.01).speed, 47.1, 1e-12);  // start_speed and start_time default to 0
  EXPECT_NEAR(ramp.at(1.0).angle, 0.942 + 94.2 * 0.98, 1e-12);
  const model::SpeedProfile table =
      speed("type = \"table\"\ntime = [0.5, \"1500 ms\"]\nspeed = [0, \"10 Hz\"]");
  EXPECT_NEAR(table.at(1.0).speed, 10.0 * kPi, 1e-12);  // "Hz" = revolutions per second
  EXPECT_EQ(table.at(0.2).speed, 0.0);
}

TEST(MotionConfig, SpeedProfileErrors) {
  // A missing key is reported at the table's own line (1 here).
  expect_error(error_of([] { speed("speed = 1.0"); }), "body.speed.type", 1, "required key");
  expect_error(error_of([] { speed("typ = \"ramp\"\nend_speed = 1"); }), "body.speed.typ", 1,
               "did you mean 'type'");
  expect_error(error_of([] { speed("type = \"rampe\"\nend_speed = 1"); }), "body.speed.type", 1,
               "did you mean \"ramp\"");
  expect_error(error_of([] { speed("type = \"ramp\"\nend_speed = 1\nramp_tme = 1"); }),
               "body.speed.ramp_tme", 3, "did you mean 'ramp_time'");
  expect_error(error_of([] { speed("type = \"constant\"\nspeed = 1\nramp_time = 1"); }),
               "body.speed.ramp_time", 3, "does not apply to type = \"constant\"");
  expect_error(error_of([] { speed("type = \"ramp\"\nend_speed = 1\nramp_time = 0"); }),
               "body.speed.ramp_time", 3, "must be > 0");
  expect_error(
      error_of([] { speed("type = \"ramp\"\nend_speed = 1\nramp_time = 1\nstart_time = -1"); }),
      "body.speed.start_time", 4, "must be >= 0");
  expect_error(error_of([] { speed("type = \"table\"\ntime = [0, 1, 1]\nspeed = [0, 1, 2]"); }),
               "body.speed.time", 2, "element 3 = 1 s is not greater than element 2");
  expect_error(error_of([] { speed("type = \"table\"\ntime = [0, 1]\nspeed = [0, 1, 2]"); }),
               "body.speed.speed", 3, "has 3 values but time has 2");
  expect_error(error_of([] { speed("type = \"table\"\ntime = [0]\nspeed = [0]"); }),
               "body.speed.time", 2, "needs at least 2");
  expect_error(error_of([] { speed("type = \"table\"\ntime = [-1, 1]\nspeed = [0, 1]"); }),
               "body.speed.time", 2, "out of range");
  expect_error(error_of([] { speed("type = \"table\"\ntime = [0, 1]\nspeed = [0, \"1 m\"]"); }),
               "body.speed.speed", 3, "element 2");
}

// ----- fade_in (issue 14 item 1) ------------------------------------------------------------

TEST(MotionConfig, FadeInDefaultsToThreeLowestPeriodsAndIsSettable) {
  const std::string random =
      "type = \"random\"\ndirection = \"z\"\npsd_frequency = [20, 2000]\n"
      "psd = [\"0.04 g^2/Hz\", \"0.04 g^2/Hz\"]\n";
  const ExcitationSpec by_default = excitation(random);
  EXPECT_NEAR(by_default.excitation.fade_in(), 3.0 / 20.0, 1e-15);
  EXPECT_NEAR(by_default.input.fade_in, 3.0 / 20.0, 1e-15);  // written back by resolved_config
  const ExcitationSpec sweep = excitation(
      "type = \"sweep\"\ndirection = \"z\"\nstart_frequency = \"2 kHz\"\n"
      "stop_frequency = \"50 Hz\"\noctaves_per_minute = 2\namplitude = \"1 g\"");
  EXPECT_NEAR(sweep.excitation.fade_in(), 3.0 / 50.0, 1e-15);  // f_min of a down sweep: its end
  EXPECT_NEAR(excitation(random + "fade_in = \"0.5 s\"").excitation.fade_in(), 0.5, 1e-15);
  const ExcitationSpec off = excitation(random + "fade_in = 0");
  EXPECT_EQ(off.excitation.fade_in(), 0.0);
  EXPECT_NE(off.excitation.at(0.0).displacement, 0.0);  // the steady motion from t = 0
  expect_error(error_of([&] { excitation(random + "fade_in = \"-1 ms\""); }), "excitation.fade_in",
               5, "must not be negative");
  expect_error(error_of([&] { excitation(random + "fade_in = \"2 s\""); }), "excitation.fade_in", 5,
               "longer than the run (simulation.duration = 1 s)");
  expect_error(error_of([&] { excitation(random + "fade_in = \"2 m\""); }), "excitation.fade_in", 5,
               "");
  expect_error(error_of([&] { excitation(random + "fadein = 0"); }), "excitation.fadein", 5,
               "fade_in");
}

// ----- sine and sweep ------------------------------------------------------------------------

TEST(MotionConfig, SineAndSweepReadUnits) {
  const ExcitationSpec sine = excitation(
      "type = \"sine\"\ndirection = \"z\"\nfrequency = \"0.12 kHz\"\namplitude = \"2 g\"\n"
      "phase = \"90 deg\"");
  EXPECT_EQ(sine.axis, 2);
  // The default fade-in (3/120 Hz = 25 ms) starts the base at rest; at t = 25 ms (3 periods)
  // the steady motion has its sin(90°) value again.
  EXPECT_EQ(sine.excitation.at(0.0).acceleration, 0.0);
  EXPECT_NEAR(sine.excitation.fade_in(), 0.025, 1e-15);
  EXPECT_NEAR(sine.excitation.at(0.025).acceleration, 2.0 * kG, 1e-9);  // sin(90°)
  EXPECT_EQ(sine.excitation.kind(), model::ExcitationKind::sine);

  const ExcitationSpec up = excitation(
      "type = \"sweep\"\ndirection = \"x\"\nstart_frequency = \"20 Hz\"\n"
      "stop_frequency = \"2 kHz\"\noctaves_per_minute = 2\namplitude = \"1 g\"");
  EXPECT_EQ(up.axis, 0);
  EXPECT_NEAR(up.excitation.sweep_duration(), 30.0 * std::log2(100.0), 1e-9);
  const ExcitationSpec down = excitation(
      "type = \"sweep\"\ndirection = \"y\"\nstart_frequency = 2000\nstop_frequency = 20\n"
      "octaves_per_minute = 1\nsweep = \"down\"\namplitude = 9.81");
  EXPECT_EQ(down.axis, 1);
  EXPECT_NE(down.excitation.description().find("sweep down 2000–20 Hz"), std::string::npos);
}

TEST(MotionConfig, SineAndSweepErrors) {
  const std::string sine = "type = \"sine\"\ndirection = \"z\"\n";
  expect_error(error_of([&] { excitation(sine + "frequency = 0\namplitude = 1"); }),
               "excitation.frequency", 3, "must be > 0");
  expect_error(error_of([&] { excitation(sine + "frequency = 10\namplitude = \"2 mm\""); }),
               "excitation.amplitude", 4, "acceleration");
  expect_error(error_of([&] { excitation(sine + "frequency = 10\namplitude = -1"); }),
               "excitation.amplitude", 4, "must be > 0");
  expect_error(error_of([&] { excitation(sine + "frequency = 10\namplitude = 1\nseed = 3"); }),
               "excitation.seed", 5, "does not apply to type = \"sine\"");
  expect_error(error_of([&] { excitation(sine + "frequency = 10\namplitude = 1\nfoo = 3"); }),
               "excitation.foo", 5, "unknown key");
  expect_error(error_of([] { excitation("type = \"sine\"\ndirektion = \"z\""); }),
               "excitation.direktion", 2, "did you mean 'direction'");
  expect_error(error_of([] { excitation("type = \"sine\"\nfrequency = 1\namplitude = 1"); }),
               "excitation.direction", 1, "required key is missing");
  expect_error(error_of([] { excitation("type = \"sine\"\ndirection = \"w\""); }),
               "excitation.direction", 2, "one of \"x\", \"y\", \"z\"");

  const std::string sweep = "type = \"sweep\"\ndirection = \"z\"\namplitude = \"1 g\"\n";
  expect_error(error_of([&] {
                 excitation(sweep +
                            "start_frequency = 20\nstop_frequency = 20\n"
                            "octaves_per_minute = 2");
               }),
               "excitation.stop_frequency", 5, "equals start_frequency");
  expect_error(error_of([&] {
                 excitation(sweep +
                            "start_frequency = -20\nstop_frequency = 20\n"
                            "octaves_per_minute = 2");
               }),
               "excitation.start_frequency", 4, "must be > 0");
  expect_error(error_of([&] {
                 excitation(sweep +
                            "start_frequency = 20\nstop_frequency = 2000\n"
                            "octaves_per_minute = 0");
               }),
               "excitation.octaves_per_minute", 6, "must be > 0");
  expect_error(error_of([&] {
                 excitation(sweep +
                            "start_frequency = 2000\nstop_frequency = 20\n"
                            "octaves_per_minute = 2\nsweep = \"up\"");
               }),
               "excitation.sweep", 7, "swap the frequencies");
  expect_error(error_of([&] {
                 excitation(sweep +
                            "start_frequency = 1\nstop_frequency = 2000\n"
                            "octaves_per_minute = 100");
               }),
               "excitation.octaves_per_minute", 6, "at most 5.439 octave/min");
  // A sweep beyond half the sample rate cannot be recorded (issue 14, bad input): the key of
  // its highest end is named, with the sample rate it needs.
  expect_error(error_of([&] {
                 excitation(sweep +
                                "start_frequency = 20\nstop_frequency = 12000\n"
                                "octaves_per_minute = 2",
                            "case.toml", kDuration, 20000.0);
               }),
               "excitation.stop_frequency", 5, "simulation.sample_rate > 24000 Hz");
  expect_error(error_of([&] {
                 excitation(sweep +
                                "start_frequency = 10000\nstop_frequency = 20\n"
                                "octaves_per_minute = 2",
                            "case.toml", kDuration, 20000.0);
               }),
               "excitation.start_frequency", 4, "not below the Nyquist frequency 10000 Hz");
}

// ----- random --------------------------------------------------------------------------------

const std::string kRandom =
    "type = \"random\"\ndirection = \"z\"\n"
    "psd_frequency = [20, \"100 Hz\", 1000, 2000]\n"
    "psd = [\"0.01 g^2/Hz\", \"0.1 g^2/Hz\", \"0.1 g^2/Hz\", 0.5]\n";

TEST(MotionConfig, RandomReadsTableAndScales) {
  const ExcitationSpec spec = excitation(kRandom + "seed = 7", "case.toml", 0.5, 10000.0);
  const model::AccelerationPsd& psd = *spec.excitation.psd();
  EXPECT_NEAR(psd.values()[1], 0.1 * kG * kG, 1e-12);
  EXPECT_EQ(psd.values()[3], 0.5);  // a bare number is SI, (m/s^2)^2/Hz
  EXPECT_NE(spec.excitation.description().find("seed 7"), std::string::npos);
  EXPECT_NE(excitation(kRandom).excitation.description().find("seed 1"), std::string::npos);
  // rms = "7.9 g" rescales the shape.
  const ExcitationSpec scaled = excitation(kRandom + "rms = \"7.9 g\"");
  EXPECT_NEAR(scaled.excitation.rms_acceleration(), 7.9 * kG, 1e-9 * kG);
  EXPECT_NE(scaled.excitation.description().find("7.9 g RMS"), std::string::npos);
}

TEST(MotionConfig, RandomErrors) {
  const std::string head = "type = \"random\"\ndirection = \"z\"\n";
  auto run = [&](const std::string& body, double sample_rate = kSampleRate) {
    return error_of([&] { excitation(head + body, "case.toml", kDuration, sample_rate); });
  };
  expect_error(run("psd_frequency = [20, 10]\npsd = [1, 1]"), "excitation.psd_frequency", 3,
               "element 2 = 10 Hz is not greater than element 1 = 20 Hz");
  expect_error(run("psd_frequency = [0, 10]\npsd = [1, 1]"), "excitation.psd_frequency", 3,
               "element 1 = 0 Hz is out of range");
  expect_error(run("psd_frequency = [20, 100]\npsd = [1, -1]"), "excitation.psd", 4,
               "element 2 = -1 (m/s^2)^2/Hz is negative");
  expect_error(run("psd_frequency = [20, 100]\npsd = [0, 0]"), "excitation.psd", 4,
               "all values are zero");
  expect_error(run("psd_frequency = [20, 100, 200]\npsd = [1, 1]"), "excitation.psd", 4,
               "has 2 values but psd_frequency has 3");
  expect_error(run("psd_frequency = [20]\npsd = [1]"), "excitation.psd_frequency", 3,
               "needs at least 2");
  expect_error(run("psd = [1, 1]"), "excitation.psd_frequency", 1, "required key is missing");
  expect_error(run("psd_frequency = [20, 100]\npsd = [\"1 g\", 1]"), "excitation.psd", 4,
               "element 1");
  // Nyquist: says what sample_rate is needed.
  const InputError nyquist = run("psd_frequency = [20, 2000]\npsd = [1, 1]", 3000.0);
  expect_error(nyquist, "excitation.psd_frequency", 3,
               "not below the Nyquist frequency 1500 Hz of the run's sample_rate = 3000 Hz");
  EXPECT_NE(nyquist.valid().find("simulation.sample_rate > 4000 Hz"), std::string::npos);
  expect_error(run("psd_frequency = [20, 100]\npsd = [1, 1]\nseed = -1"), "excitation.seed", 5,
               "must be >= 0");
  expect_error(run("psd_frequency = [20, 100]\npsd = [1, 1]\nrms = 0"), "excitation.rms", 5,
               "must be > 0");
  // Too long to synthesise: 2000 s at a 20 kHz grid is 4e7 samples.
  expect_error(error_of([&] {
                 excitation(head + "psd_frequency = [20, 100]\npsd = [1, 1]", "case.toml", 2000.0,
                            kSampleRate);
               }),
               "excitation.psd_frequency", 3, "above the limit");
}

// ----- file ----------------------------------------------------------------------------------

class MotionConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) /
           (std::string("raceway_motion_") + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "data");
    case_file_ = (dir_ / "case.toml").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  // These tests read records: the steady motion from t = 0 (no start window, `fade_in = 0`; the
  // window is tested in FadeInDefaultsToThreeLowestPeriodsAndIsSettable).
  ExcitationSpec read(const std::string& keys, double duration = 0.05) const {
    return excitation("type = \"file\"\ndirection = \"z\"\n" + keys + "\nfade_in = 0", case_file_,
                      duration);
  }
  InputError error(const std::string& keys, double duration = 0.05) const {
    return error_of([&] { read(keys, duration); });
  }

  std::filesystem::path dir_;
  std::string case_file_;
};

TEST_F(MotionConfigFile, RoundTripInG) {
  // 50 Hz sine of 0.5 g, 5 periods at 5 kHz, written in g with times starting at 10 s; the
  // record is played from t = 0.
  std::string csv = "# shaker input, channel 1\ntime [s],acceleration [g]\n";
  const double f = 50.0;
  for (int i = 0; i <= 500; ++i) {
    const double t = i / 5000.0;
    csv +=
        std::to_string(10.0 + t) + "," + std::to_string(0.5 * std::sin(2 * kPi * f * t)) + "\r\n";
  }
  write("data/input.csv", csv);
  const ExcitationSpec spec = read("path = \"data/input.csv\"", 0.1);
  EXPECT_EQ(spec.axis, 2);
  EXPECT_EQ(spec.excitation.kind(), model::ExcitationKind::samples);
  // At the samples: the written values in m/s^2 (std::to_string keeps 6 decimals: 5e-7 g),
  // less the removed mean (≈ 0 for whole periods).
  for (int i = 0; i <= 500; i += 7) {
    const double t = i / 5000.0;
    EXPECT_NEAR(spec.excitation.at(t).acceleration, 0.5 * kG * std::sin(2 * kPi * f * t), 1e-5)
        << "t = " << t;
  }
  // Velocity is the zero-mean integral −A/ω cos ωt (cubic interpolation at 100 samples/period).
  const double omega = 2 * kPi * f;
  EXPECT_NEAR(spec.excitation.at(0.0123).velocity, -0.5 * kG / omega * std::cos(omega * 0.0123),
              1e-4 * 0.5 * kG / omega);
  EXPECT_NE(spec.excitation.description().find("samples from input.csv: 501 points, 0–0.1 s"),
            std::string::npos)
      << spec.excitation.description();
}

// A headerless record (issue 19) goes through io::read_signal_file: the rate and the unit from
// `sample_rate` and `unit`; digits in `column` choose a 1-based column.
TEST_F(MotionConfigFile, HeaderlessRecordWithRateAndUnit) {
  write("tape.txt", "# shaker tape: 2 channels\n0 9\n1 9\n0 9\n-1 9\n0 9\n");
  const ExcitationSpec spec =
      read("path = \"tape.txt\"\ncolumn = \"1\"\nsample_rate = \"100 Hz\"\nunit = \"g\"", 0.04);
  EXPECT_NEAR(spec.excitation.at(0.01).acceleration, kG, 1e-12);
  EXPECT_NEAR(spec.excitation.at(0.03).acceleration, -kG, 1e-12);
  expect_error(error("path = \"tape.txt\"\nsample_rate = \"100 Hz\"", 0.04), "excitation.unit", 1,
               "gives no unit");
  expect_error(error("path = \"tape.txt\"\nunit = \"g\"", 0.04), "excitation.path", 3,
               "sample_rate and unit for a headerless record");
  expect_error(
      error("path = \"tape.txt\"\ncolumn = \"3\"\nsample_rate = \"100 Hz\"\nunit = \"g\"", 0.04),
      "excitation.column", 4, "no such column");
  write("headed.csv", "t [s],a [g]\n0,0\n0.01,1\n0.02,0\n0.03,-1\n0.04,0\n");
  expect_error(error("path = \"headed.csv\"\nunit = \"g\"", 0.04), "excitation.unit", 4,
               "from the header");
}

TEST_F(MotionConfigFile, PicksNamedColumnAndUnits) {
  // An odd record (0, 1, 0, −1, 0): the mean of its cubic interpolant is exactly 0.
  write("three.csv",
        "t [ms], force [N], accel [m/s^2]\n0, 1, 0\n10, 2, 1\n20, 3, 0\n30, 4, -1\n40, 5, 0\n");
  const ExcitationSpec spec = read("path = \"three.csv\"\ncolumn = \"accel\"", 0.04);
  EXPECT_NEAR(spec.excitation.at(0.01).acceleration, 1.0, 1e-12);
  EXPECT_NEAR(spec.excitation.at(0.03).acceleration, -1.0, 1e-12);
  expect_error(error("path = \"three.csv\"", 0.03), "excitation.column", 1, "has 3 columns");
  expect_error(error("path = \"three.csv\"\ncolumn = \"acc\"", 0.03), "excitation.column", 4,
               "'t', 'force', 'accel'");
}

TEST_F(MotionConfigFile, Errors) {
  expect_error(error("path = \"missing.csv\""), "excitation.path", 3, "does not exist");
  expect_error(error("path = \"data\""), "excitation.path", 3, "is a directory");
  write("empty.csv", "# nothing\n\n");
  expect_error(error("path = \"empty.csv\""), "excitation.path", 3, "is empty");
  write("noheader.csv", "0,1\n1,2\n");
  expect_error(error("path = \"noheader.csv\""), "excitation.path", 3, "not column names");
  write("back.csv", "time [s],acceleration [g]\n0,0\n0.1,1\n0.1,2\n");
  expect_error(error("path = \"back.csv\""), "excitation.path", 3,
               "line 4: time 0.1 s is not after the previous sample (0.1 s)");
  write("text.csv", "time [s],acceleration [g]\n0,0\n0.1,abc\n");
  expect_error(error("path = \"text.csv\""), "excitation.path", 3,
               "line 3: 'abc' in column 'acceleration' is not a number");
  write("unit.csv", "time [s],acceleration [mm]\n0,0\n0.1,1\n");
  expect_error(error("path = \"unit.csv\""), "excitation.path", 3, "unit [mm]");
  write("short.csv", "time [s],acceleration [g]\n0,0\n0.01,1\n0.02,0\n");
  expect_error(error("path = \"short.csv\"", 0.05), "excitation.path", 3,
               "the record lasts 0.02 s, shorter than the run");
  write("one.csv", "time [s],acceleration [g]\n0,0\n");
  expect_error(error("path = \"one.csv\""), "excitation.path", 3, "1 data line");
  write("ragged.csv", "time [s],acceleration [g]\n0,0\n0.1\n");
  expect_error(error("path = \"ragged.csv\""), "excitation.path", 3, "line 3: 1 values");
  expect_error(error("column = \"a\""), "excitation.path", 1, "required key is missing");
}

}  // namespace
}  // namespace raceway::config
