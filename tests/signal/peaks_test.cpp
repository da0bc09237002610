#include "raceway/signal/peaks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "raceway/config/catalogue.hpp"

namespace raceway::signal {
namespace {

// Hann window, a sine between bins: the parabolic refinement puts the peak within 0.1 bin of
// the true frequency (raw bin error up to 0.5) — measured here on offsets 0.1 … 0.45 bin.
TEST(FindPeaks, ParabolicInterpolationRefinesFrequency) {
  const double fs = 1000.0;
  const std::size_t n = 1000;  // Δf = 1 Hz
  for (double offset : {0.1, 0.25, 0.45}) {
    const double f = 100.0 + offset;
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) / fs);
    }
    const auto peaks = find_peaks(amplitude_spectrum(x, fs, Window::hann), {.max_peaks = 1});
    ASSERT_EQ(peaks.size(), 1u);
    EXPECT_NEAR(peaks[0].frequency, f, 0.1) << offset;
  }
}

// Noise floor: a flat spectrum with one bump 2× the floor is not a peak at floor_factor 3.
TEST(FindPeaks, IgnoresMaximaBelowTheNoiseFloor) {
  Spectrum s;
  s.resolution = 1.0;
  for (int k = 0; k < 200; ++k) {
    s.frequency.push_back(k);
    s.value.push_back(1.0 + 0.01 * (k % 2));
  }
  s.value[50] = 2.0;
  s.value[120] = 5.0;
  const auto peaks = find_peaks(s);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0].bin, 120u);
}

// SKF 6205-2RS JEM at 1797 rpm (CWRU): BPFI 5.4152, BPFO 3.5848, FTF 0.39828 × f_shaft.
TEST(FaultFamilies, LabelsNearestLineWithinTolerance) {
  const auto bearing = config::resolve_bearing("SKF 6205-2RS JEM");
  const double shaft = 1797.0 / 60.0;
  const auto f = kinematics::defect_frequencies(bearing, shaft);
  const auto lines = fault_family_lines(f, shaft);
  EXPECT_EQ(label_frequency(5.4152 * shaft * 1.008, lines), "BPFI");
  EXPECT_EQ(label_frequency(3.5848 * shaft * 0.992, lines), "BPFO");
  EXPECT_EQ(label_frequency(2.0 * 3.5848 * shaft, lines), "2xBPFO");
  EXPECT_EQ(label_frequency(5.4152 * shaft + shaft, lines), "BPFI+f_shaft");
  EXPECT_EQ(label_frequency(2.0 * f.bpfi - shaft, lines), "2xBPFI-f_shaft");
  EXPECT_EQ(label_frequency(f.element_defect + f.ftf, lines), "2xBSF+FTF");
  EXPECT_EQ(label_frequency(shaft, lines), "f_shaft");
  EXPECT_EQ(label_frequency(3.0 * shaft, lines), "3xf_shaft");
  // 4 × f_shaft + 1.5 %: the nearest line is 4xf_shaft, beyond the 1 % tolerance.
  EXPECT_EQ(label_frequency(4.0 * shaft * 1.015, lines), "");
  EXPECT_EQ(label_frequency(4.0 * shaft * 1.015, lines, 0.02), "4xf_shaft");
}

// Every line carries its family's machine name next to the human label: sidebands belong to
// the family they modulate, odd BSF harmonics to the element.
TEST(FaultFamilies, LinesAndPeaksCarryTheFamily) {
  const auto bearing = config::resolve_bearing("SKF 6205-2RS JEM");
  const double shaft = 1797.0 / 60.0;
  const auto f = kinematics::defect_frequencies(bearing, shaft);
  const auto lines = fault_family_lines(f, shaft);
  const auto family_at = [&](double frequency) {
    const FamilyLine* line = labelling_line(frequency, lines);
    return line != nullptr ? family_name(line->family) : std::string_view("(none)");
  };
  EXPECT_EQ(family_at(shaft), "shaft");
  EXPECT_EQ(family_at(f.ftf), "cage");
  EXPECT_EQ(family_at(2.0 * f.bpfo), "outer");
  EXPECT_EQ(family_at(f.bpfi - shaft), "inner");
  EXPECT_EQ(family_at(f.bsf), "element");
  EXPECT_EQ(family_at(f.element_defect - f.ftf), "element");
  EXPECT_EQ(family_at(4.0 * shaft * 1.015), "(none)");
  std::vector<Peak> peaks(2);
  peaks[0].frequency = f.element_defect;
  peaks[1].frequency = 4.0 * shaft * 1.015;
  label_peaks(peaks, lines, {{"f_n1", 4.0 * shaft * 1.015, LineFamily::natural}});
  EXPECT_EQ(peaks[0].label, "2xBSF");
  EXPECT_EQ(peaks[0].family, LineFamily::element);
  EXPECT_EQ(peaks[1].label, "f_n1");
  EXPECT_EQ(peaks[1].family, LineFamily::natural);
  EXPECT_EQ(family_name(LineFamily::none), "");
}

// Named frequencies (natural frequencies of a run, later wave-passage lines) share the labeller:
// a peak near f_n1 only is "f_n1"; near both a fault line and a named frequency the fault family
// wins (priority), even when the named one is nearer; non-positive frequencies give no line.
TEST(NamedFrequencies, LabelPeaksBehindTheFaultFamilies) {
  const auto bearing = config::resolve_bearing("SKF 6205-2RS JEM");
  const double shaft = 1797.0 / 60.0;
  const auto f = kinematics::defect_frequencies(bearing, shaft);
  const auto families = fault_family_lines(f, shaft);
  const std::vector<NamedFrequency> named = {{natural_frequency_name(1), 600.0},
                                             {natural_frequency_name(2), f.bpfo * 1.004},
                                             {"f_n3", 0.0},
                                             {"f_n4", 1210.0}};
  EXPECT_EQ(named[1].name, "f_n2");
  EXPECT_EQ(named_frequency_lines(named).size(), 3u);  // f_n3 = 0 dropped
  std::vector<Peak> peaks(5);
  peaks[0].frequency = 600.0 * 1.006;   // within 1 % of f_n1, no family line near
  peaks[1].frequency = f.bpfo * 1.006;  // BPFO (0.6 %) and f_n2 (0.2 %): the family wins
  peaks[2].frequency = 1210.0 * 0.985;  // 1.5 % off f_n4: no label at 1 %
  peaks[3].frequency = 1210.0 * 1.001;
  peaks[4].frequency = f.bpfi;
  label_peaks(peaks, families, named, 0.01);
  EXPECT_EQ(peaks[0].label, "f_n1");
  EXPECT_EQ(peaks[1].label, "BPFO");
  EXPECT_EQ(peaks[2].label, "");
  EXPECT_EQ(peaks[3].label, "f_n4");
  EXPECT_EQ(peaks[4].label, "BPFI");
  // Without the families the nearer named line labels the BPFO peak; at a chosen priority −1
  // a named list can also go before the families.
  label_peaks(peaks, {}, named, 0.01);
  EXPECT_EQ(peaks[1].label, "f_n2");
  EXPECT_EQ(peaks[4].label, "");
  auto lines = families;
  const auto first = named_frequency_lines(named, -1);
  lines.insert(lines.end(), first.begin(), first.end());
  EXPECT_EQ(label_frequency(f.bpfo * 0.998, lines), "f_n2");
}

}  // namespace
}  // namespace raceway::signal
