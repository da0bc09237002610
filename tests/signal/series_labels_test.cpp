// signal::label_peaks_by_series on peak lists built by hand: a BPFO comb to its 14th harmonic is
// labelled and reported as one series, a plain harmonic wins over a sideband of another family,
// and high shaft harmonics do not take the comb's lines (the rail bearing's numbers: Z = 12,
// f_shaft = 15 Hz, BPFO 80.6 Hz, BPFI 99.4 Hz, FTF 6.7 Hz, BSF 70.8 Hz).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "raceway/signal/peaks.hpp"

namespace raceway::signal {
namespace {

kinematics::DefectFrequencies rail_frequencies() {
  kinematics::DefectFrequencies f;
  f.ftf = 6.7;
  f.bpfo = 80.6;
  f.bpfi = 99.4;
  f.bsf = 70.8;
  f.element_defect = 2 * f.bsf;
  return f;
}

Peak peak_at(double f, double a) {
  Peak p;
  p.frequency = f;
  p.amplitude = a;
  return p;
}

TEST(SeriesLabels, CombToTheFourteenthHarmonicIsOneSeries) {
  const auto f = rail_frequencies();
  // The comb with 0.4 % slip (80.28 Hz), lines 1…14, strongest at 14 and 13, plus a shaft comb
  // 1…3 (15 Hz) and one line off every family (1234.5 Hz).
  const double bpfo = 80.28;
  std::vector<Peak> peaks;
  for (int k = 1; k <= 14; ++k) peaks.push_back(peak_at(k * bpfo, k >= 13 ? 40.0 : 10.0 + k));
  for (int n = 1; n <= 3; ++n) peaks.push_back(peak_at(n * 15.0, 5.0));
  peaks.push_back(peak_at(1234.5, 3.0));
  const auto lines = fault_family_lines(f, 15.0);
  auto labelled = peaks;
  const auto series = label_peaks_by_series(labelled, peaks, f, 15.0, lines, {.resolution = 0.5});
  ASSERT_FALSE(series.empty());
  EXPECT_EQ(series[0].family, LineFamily::outer);
  EXPECT_EQ(series[0].summary(), "BPFO x1…14");
  EXPECT_NEAR(series[0].fundamental, bpfo, 1e-9);
  for (int k = 1; k <= 14; ++k) {
    const std::string expected = k == 1 ? "BPFO" : std::to_string(k) + "xBPFO";
    EXPECT_EQ(labelled[k - 1].label, expected) << labelled[k - 1].frequency;
    EXPECT_EQ(labelled[k - 1].family, LineFamily::outer);
  }
  // 1123.9 Hz (14x) is also within 1 % of 75·15 Hz: the comb, not the shaft, labels it; the
  // shaft lines keep their own labels; the odd line gets none.
  EXPECT_EQ(labelled[14].label, "f_shaft");
  EXPECT_EQ(labelled[16].label, "3xf_shaft");
  EXPECT_EQ(labelled[17].label, "");
}

// 6·BPFO = 483.6 Hz is also 5·BPFI − f_shaft = 482 Hz within 1 %: the plain harmonic of the
// present comb wins (the old nearest-line labeller said 5xBPFI-f_shaft).
TEST(SeriesLabels, PlainHarmonicBeatsAnotherFamilysSideband) {
  const auto f = rail_frequencies();
  std::vector<Peak> peaks;
  for (int k = 1; k <= 8; ++k) peaks.push_back(peak_at(k * f.bpfo, 10.0));
  auto labelled = peaks;
  label_peaks_by_series(labelled, peaks, f, 15.0, fault_family_lines(f, 15.0), {.resolution = 1.0});
  EXPECT_EQ(labelled[5].label, "6xBPFO");
  // Without the series (one line alone) the fixed lines label it as before.
  std::vector<Peak> alone = {peak_at(6 * f.bpfo, 10.0)};
  label_peaks_by_series(alone, alone, f, 15.0, fault_family_lines(f, 15.0), {.resolution = 1.0});
  EXPECT_EQ(alone[0].label, label_frequency(6 * f.bpfo, fault_family_lines(f, 15.0)));
}

// An inner-race series with ±f_shaft and ±2·f_shaft sidebands: harmonics and sidebands named
// after the series, the sidebands of the present comb before any other family's line.
TEST(SeriesLabels, InnerRaceSidebandsFollowTheSeries) {
  const auto f = rail_frequencies();
  std::vector<Peak> peaks;
  for (int k = 1; k <= 4; ++k) {
    peaks.push_back(peak_at(k * f.bpfi, 10.0));
    peaks.push_back(peak_at(k * f.bpfi + 15.0, 4.0));
    peaks.push_back(peak_at(k * f.bpfi - 30.0, 3.0));
  }
  auto labelled = peaks;
  const auto series = label_peaks_by_series(labelled, peaks, f, 15.0, fault_family_lines(f, 15.0),
                                            {.resolution = 0.5});
  ASSERT_FALSE(series.empty());
  EXPECT_EQ(series[0].summary(), "BPFI x1…4");
  EXPECT_EQ(labelled[3].label, "2xBPFI");
  EXPECT_EQ(labelled[4].label, "2xBPFI+f_shaft");
  EXPECT_EQ(labelled[5].label, "2xBPFI-2xf_shaft");
}

}  // namespace
}  // namespace raceway::signal
