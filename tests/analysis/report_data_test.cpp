// Report data sections of a synthetic run: a shaft on the CWRU drive-end bearing at 1797 rpm
// whose acceleration holds one line at BPFO. Each figure is checked for the fields the plotting
// script reads and for the numbers a user reads off it.
#include "raceway/analysis/report_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "raceway/config/catalogue.hpp"
#include "raceway/core/error.hpp"
#include "support/constants.hpp"

namespace raceway::analysis {
namespace {

using ::raceway::test::constants::kTwoPi;
constexpr double kShaftHz = 1797.0 / 60.0;
constexpr double kLine = 0.5;  // [m/s^2] at BPFO

double bpfo() {
  return kinematics::defect_frequencies(config::resolve_bearing("SKF 6205-2RS JEM"), kShaftHz).bpfo;
}

// `samples` at 10 kHz: shaft x, y (static offset + an orbit), velocities, acceleration x with
// the BPFO line, speed; bearing loads of the two elements of "drive_end".
io::ResultsData synthetic_run(std::size_t samples = 10000) {
  io::ResultsData data;
  data.path = "synthetic.h5";
  data.text_attributes = {
      {"config_path", "rig.toml"}, {"program_version", "raceway test"}, {"config_text", R"(
[[body]]
name = "shaft"
dofs = ["x", "y"]
mass = "2 kg"

[[connector]]
type = "bearing"
name = "drive_end"
between = ["shaft", "ground"]
[connector.bearing]
catalogue = "SKF 6205-2RS JEM"
)"}};
  data.numeric_attributes = {{"complete", 1.0}, {"sample_rate", 10000.0}};
  data.channels = {{"shaft.x", "m", ""},
                   {"shaft.y", "m", ""},
                   {"shaft.velocity.x", "m/s", ""},
                   {"shaft.velocity.y", "m/s", ""},
                   {"shaft.acceleration.x", "m/s^2", ""},
                   {"shaft.speed", "rad/s", ""},
                   {"drive_end.max_element_load", "N", ""},
                   {"drive_end.element_0.load", "N", ""},
                   {"drive_end.element_1.load", "N", ""}};
  data.values.assign(data.channels.size(), {});
  const double f = bpfo();
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) * 1e-4;
    const double phase = kTwoPi * f * t;
    data.time.push_back(t);
    data.values[0].push_back(1e-6 + 1e-9 * std::cos(phase));
    data.values[1].push_back(1e-9 * std::sin(phase));
    data.values[2].push_back(-1e-9 * kTwoPi * f * std::sin(phase));
    data.values[3].push_back(1e-9 * kTwoPi * f * std::cos(phase));
    data.values[4].push_back(kLine * std::cos(phase));
    data.values[5].push_back(kShaftHz * kTwoPi);
    data.values[6].push_back(100.0 + std::cos(phase));
    data.values[7].push_back(100.0);
    data.values[8].push_back(50.0);
  }
  return data;
}

TEST(ReportRecord, FirstAccelerationItsBodyAndTheFinitePrefix) {
  auto data = synthetic_run();
  const auto record = report_record(data, {});
  EXPECT_EQ(data.channels[record.signal_channel].name, "shaft.acceleration.x");
  EXPECT_EQ(record.body, "shaft");
  EXPECT_EQ(record.rigid_bodies, std::vector<std::string>{"shaft"});
  EXPECT_EQ(record.samples, 10000u);
  EXPECT_EQ(record.sample_rate, 10000.0);
  // A diverged run: analysed up to the first non-finite sample of what is plotted.
  data.values[0][9000] = std::numeric_limits<double>::quiet_NaN();
  const auto cut = report_record(data, {});
  EXPECT_EQ(cut.samples, 9000u);
  EXPECT_EQ(cut.signal.size(), 9000u);
  const auto metadata = results_metadata(cut, report_labels(cut));
  bool analysed = false;
  for (const auto& row : metadata) analysed = analysed || row[0] == "analysed";
  EXPECT_TRUE(analysed) << metadata.dump();
  EXPECT_THROW(report_record(data, {.signal = "", .body = "housing"}), InputError);
  EXPECT_THROW(report_record(data, {.signal = "shaft.acceleration.z", .body = ""}), InputError);
}

// The spectrum's strongest peak is the BPFO line: within one bin, amplitude within 0.1 %
// (flat-top), labelled BPFO of family outer; the markers name every family.
TEST(ReportSections, SpectrumLabelsTheKnownLine) {
  const auto data = synthetic_run();
  const auto record = report_record(data, {});
  const auto labels = report_labels(record);
  ASSERT_TRUE(labels.labelling) << labels.note;
  const auto figure = spectrum_figure(record, labels);
  EXPECT_EQ(figure["id"], "spectrum");
  EXPECT_EQ(figure["window"], "flattop");
  const auto& peak = figure["peaks"][0];
  EXPECT_NEAR(peak["f"].get<double>(), bpfo(), figure["resolution"].get<double>());
  EXPECT_NEAR(peak["a"].get<double>(), kLine, 1e-3 * kLine);
  EXPECT_EQ(peak["label"], "BPFO");
  EXPECT_EQ(peak["family"], "outer");
  EXPECT_EQ(figure["labels"]["connector"], "drive_end");
  EXPECT_DOUBLE_EQ(figure["labels"]["shaft_hz"].get<double>(), kShaftHz);
  EXPECT_DOUBLE_EQ(figure["labels"]["fault_frequencies"]["outer"].get<double>(), bpfo());
  // Zoom: up to max(6·BPFI, 12·f_shaft).
  const double bpfi = labels.labelling->frequencies.bpfi;
  EXPECT_DOUBLE_EQ(figure["zoom_max"].get<double>(), std::max(6.0 * bpfi, 12.0 * kShaftHz));
  std::vector<std::string> families;
  for (const auto& m : figure["families"]) families.push_back(m["family"]);
  EXPECT_EQ(families, (std::vector<std::string>{"shaft", "cage", "outer", "inner", "element"}));
  EXPECT_EQ(figure["families"][2]["name"], "BPFO");
  EXPECT_DOUBLE_EQ(figure["families"][2]["lines"][1].get<double>(), 2.0 * bpfo());
}

TEST(ReportSections, TimeOrbitLoadsAndHistogram) {
  const auto data = synthetic_run();
  const auto record = report_record(data, {});
  const auto time = time_figure(record);
  ASSERT_EQ(time["panels"].size(), 2u);
  // Displacements are drawn about their mean: the static offset of x is the mean.
  EXPECT_NEAR(time["panels"][0]["traces"][0]["mean"].get<double>(), 1e-6, 1e-11);
  EXPECT_EQ(time["panels"][1]["traces"][0]["label"], "shaft.acceleration.x");

  const auto orbit = orbit_figure(record);
  ASSERT_TRUE(orbit);
  EXPECT_EQ((*orbit)["id"], "orbit");
  EXPECT_EQ((*orbit)["x"]["v"].size(), 10000u);

  const auto loads = bearing_loads_figure(record);
  ASSERT_TRUE(loads);
  EXPECT_EQ((*loads)["bearings"][0]["label"], "drive_end");
  ASSERT_EQ((*loads)["elements"]["loads"].size(), 2u);
  EXPECT_EQ((*loads)["elements"]["loads"][1][0], 50.0);
  EXPECT_EQ((*loads)["elements"]["time_edges"].size(), 601u);

  // A sine of amplitude A: rms A/√2, kurtosis 1.5 (over ~1074 periods: within 0.5 %).
  const auto histogram = histogram_figure(record);
  const auto& s = histogram["statistics"];
  EXPECT_NEAR(s["rms"].get<double>(), kLine / std::sqrt(2.0), 5e-3 * kLine / std::sqrt(2.0));
  EXPECT_NEAR(s["kurtosis"].get<double>(), 1.5, 5e-3 * 1.5);
  EXPECT_EQ(histogram["edges"].size(), 51u);
}

// Envelope: needs 512 samples for the kurtogram; below, no figure.
TEST(ReportSections, EnvelopeNeedsAKurtogram) {
  const auto data = synthetic_run();
  const auto record = report_record(data, {});
  const auto envelope = envelope_figure(record, report_labels(record));
  ASSERT_TRUE(envelope);
  EXPECT_GT((*envelope)["band"]["high"].get<double>(), (*envelope)["band"]["low"].get<double>());
  const auto short_data = synthetic_run(400);
  const auto short_record = report_record(short_data, {});
  EXPECT_FALSE(envelope_figure(short_record, report_labels(short_record)));
}

// Diagnosis: the SES and cursors of the most significant family, the verdict; none without
// labels or below 512 samples.
TEST(ReportSections, DiagnosisFigureHasTheFamilyCursors) {
  const auto data = synthetic_run();
  const auto record = report_record(data, {});
  const auto labels = report_labels(record);
  const auto figure = diagnosis_figure(record, labels);
  ASSERT_TRUE(figure);
  const std::string verdict = (*figure)["verdict"];
  EXPECT_TRUE(verdict == "none" || verdict == "outer" || verdict == "inner" ||
              verdict == "element" || verdict == "cage")
      << verdict;
  ASSERT_FALSE((*figure)["cursors"].empty());
  EXPECT_EQ((*figure)["cursors"][0]["harmonic"], 1);
  EXPECT_LE((*figure)["spectrum"]["f"].back().get<double>(),
            (*figure)["max_frequency"].get<double>() + 1e-9);
  const auto short_data = synthetic_run(400);
  const auto short_record = report_record(short_data, {});
  EXPECT_FALSE(diagnosis_figure(short_record, report_labels(short_record)));
  auto unlabelled = synthetic_run();
  unlabelled.text_attributes.erase("config_text");
  const auto unlabelled_record = report_record(unlabelled, {});
  EXPECT_FALSE(diagnosis_figure(unlabelled_record, report_labels(unlabelled_record)));
}

// Without a spinning bearing the figures carry the reason instead of labels.
TEST(ReportSections, NoLabelsSaysWhy) {
  auto data = synthetic_run();
  data.text_attributes.erase("config_text");
  const auto record = report_record(data, {});
  const auto labels = report_labels(record);
  EXPECT_FALSE(labels.labelling);
  const auto figure = spectrum_figure(record, labels);
  EXPECT_TRUE(figure["labels"].is_null());
  EXPECT_FALSE(figure.contains("families"));
  EXPECT_NE(figure["labels_note"].get<std::string>().find("config_text"), std::string::npos);
  EXPECT_EQ(figure["peaks"][0]["label"], "");
}

// report --from/--to: only the rows of the window stay, every channel alike; bad windows name
// the option.
TEST(ReportWindow, KeepsTheRowsOfTheWindow) {
  io::ResultsData data = synthetic_run(10000);  // 1 s at 10 kHz
  const std::vector<double> x = data.values[0];
  ReportDataOptions window;
  window.from = 0.25;
  window.to = 0.5;
  window_results(data, window);
  ASSERT_EQ(data.time.size(), 2501u);  // 0.25 s … 0.5 s at 10 kHz, both ends
  EXPECT_DOUBLE_EQ(data.time.front(), 0.25);
  EXPECT_DOUBLE_EQ(data.time.back(), 0.5);
  for (const auto& values : data.values) ASSERT_EQ(values.size(), 2501u);
  EXPECT_EQ(data.values[0][0], x[2500]);
  for (const auto& [from, to] : std::vector<std::pair<double, double>>{
           {-1.0, 0.5}, {0.2, 0.1}, {0.3, 5.0}, {0.30001, 0.30002}}) {
    io::ResultsData again = synthetic_run(10000);
    ReportDataOptions bad;
    bad.from = from;
    bad.to = to;
    try {
      window_results(again, bad);
      ADD_FAILURE() << from << " " << to;
    } catch (const InputError& e) {
      EXPECT_TRUE(e.key() == "--from" || e.key() == "--to") << e.what();
    }
  }
}

}  // namespace
}  // namespace raceway::analysis
