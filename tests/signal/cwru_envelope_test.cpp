// Real data: CWRU bearing data (../shared/data/cwru, README there), drive-end SKF 6205-2RS JEM.
// The envelope spectrum with the automatically chosen band (fast kurtogram) must have its strongest
// line within 1 % of the kinematic fault frequency, and the labeller must name it (issue #6).
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "raceway/config/catalogue.hpp"
#include "raceway/io/signal_input.hpp"
#include "raceway/kinematics/frequencies.hpp"
#include "raceway/signal/envelope.hpp"
#include "raceway/signal/peaks.hpp"
#include "support/test_paths.hpp"

namespace raceway::signal {
namespace {

std::optional<std::string> cwru_directory() {
  for (const std::string& dir : {std::string(RACEWAY_SOURCE_DIR) + "/../shared/data/cwru",
                                 std::string("/work/shared/data/cwru")}) {
    if (std::filesystem::exists(dir + "/IR007_0.mat")) return dir;
  }
  return std::nullopt;
}

struct CwruResult {
  double shaft_hz = 0.0;
  kinematics::DefectFrequencies frequencies;
  EnvelopeSpectrum envelope;
  std::vector<Peak> peaks;
};

// 12 kHz drive-end record `record` (e.g. "X105") of file `file`; speed from its RPM variable.
CwruResult analyse(const std::string& dir, const std::string& file, const std::string& record) {
  const auto signal = io::read_signal(dir + "/" + file, record + "_DE_time", 12000.0);
  CwruResult result;
  result.shaft_hz = signal.scalars.at(record + "RPM") / 60.0;
  result.frequencies =
      kinematics::defect_frequencies(config::resolve_bearing("SKF 6205-2RS JEM"), result.shaft_hz);
  result.envelope = envelope_spectrum(signal.values, signal.sample_rate);
  // Lines from 5 Hz (below: leakage of the envelope's mean and slow drift) to 500 Hz.
  result.peaks = find_peaks(result.envelope.spectrum,
                            {.max_peaks = 10, .min_frequency = 5.0, .max_frequency = 500.0});
  label_peaks(result.peaks, fault_family_lines(result.frequencies, result.shaft_hz));
  return result;
}

TEST(CwruEnvelope, InnerRaceX105StrongestLineIsBpfi) {
  const auto dir = cwru_directory();
  if (!dir)
    GTEST_SKIP() << "CWRU data not found at " << RACEWAY_SOURCE_DIR << "/../shared/data/cwru";
  const auto r = analyse(*dir, "IR007_0.mat", "X105");
  EXPECT_NEAR(r.shaft_hz, 1797.0 / 60.0, 1e-9);
  EXPECT_TRUE(r.envelope.band_automatic);
  ASSERT_FALSE(r.peaks.empty());
  const double bpfi = 5.4152 * r.shaft_hz;
  EXPECT_NEAR(r.peaks[0].frequency, bpfi, 0.01 * bpfi)
      << "band " << r.envelope.band.low << "-" << r.envelope.band.high << " Hz";
  EXPECT_EQ(r.peaks[0].label, "BPFI");
}

TEST(CwruEnvelope, OuterRaceX130StrongestLineIsBpfo) {
  const auto dir = cwru_directory();
  if (!dir)
    GTEST_SKIP() << "CWRU data not found at " << RACEWAY_SOURCE_DIR << "/../shared/data/cwru";
  const auto r = analyse(*dir, "OR007_6_0.mat", "X130");
  EXPECT_NEAR(r.shaft_hz, 1796.0 / 60.0, 0.5 / 60.0);
  EXPECT_TRUE(r.envelope.band_automatic);
  ASSERT_FALSE(r.peaks.empty());
  const double bpfo = 3.5848 * r.shaft_hz;
  EXPECT_NEAR(r.peaks[0].frequency, bpfo, 0.01 * bpfo)
      << "band " << r.envelope.band.low << "-" << r.envelope.band.high << " Hz";
  EXPECT_EQ(r.peaks[0].label, "BPFO");
}

}  // namespace
}  // namespace raceway::signal
