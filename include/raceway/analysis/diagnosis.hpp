// Fault diagnosis of one vibration record of a bearing at a known speed (docs/diagnosis.md):
// conditioning, band selection with the physics in it, the evidence of every fault family as a
// harmonic series in the squared envelope spectrum, and a verdict in the project's one
// vocabulary (`outer`, `inner`, `element`, `cage`, `none`).
//
// Method (Randall & Antoni 2011, MSSP 25; Smith & Randall 2015, MSSP 64–65; Antoni 2007):
//  1. conditioning: optional removal of the shaft-synchronous part (time-synchronous average),
//     then cepstrum pre-whitening (signal/conditioning.hpp), both on by option and reported;
//  2. candidate bands: the full band of the conditioned signal, and the fast kurtogram's band
//     among bands at least 3× as wide as the highest family fundamental searched (a band must
//     carry the modulation it is read for: 16 Hz cannot carry 158 Hz); a user band replaces both;
//  3. in each band, the squared envelope spectrum (SES); per family the harmonic-series score of
//     signal/harmonic_series.hpp, the fundamental searched within ±speed_tolerance, the shaft
//     harmonics excluded from the bearing families' series, sidebands ±f_shaft (inner) and ±FTF
//     (element) listed;
//  4. the band whose best bearing family scores highest (shaft evidence: from the full-band SES of
//  the record before conditioning, which pre-whitening would flatten) is used; the verdict is that
//  family when
//     its score reaches the threshold, else `none`. Shaft evidence (1×, 2× … f_shaft: run-out,
//     looseness) is reported and never a verdict. The cage is the verdict only when no race or
//     element series passes: an FTF series is also what an element defect (it travels with the
//     cage through the load zone) and a race defect's load-zone passage modulate with, and the
//     FTF comb holds BPFO itself (BPFO = Z·FTF with the outer ring fixed). A family whose
//     fundamental gives fewer than 10 periods in the record is unresolved: listed, not scored.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "raceway/analysis/signal_analysis.hpp"
#include "raceway/signal/envelope.hpp"
#include "raceway/signal/harmonic_series.hpp"
#include "raceway/signal/peaks.hpp"
#include "raceway/signal/spectrum.hpp"

namespace raceway::analysis {

/// Score threshold for "fault found" [dB]. Calibrated on white noise through the whole chain,
/// not on measured records: one scored line of noise (the strongest of 3 bins of an exponential
/// power over its median) has a clamped SNR of mean 3.58 dB, standard deviation 2.46 dB, so a
/// series mean of N lines has σ = 2.46/√N dB, and the search (±2 %, two bands, four families)
/// maximises over some hundreds of trials. Measured on Gaussian records (10 s and 5 s at
/// 12 kHz): largest score 9.3–9.6 dB, from kurtogram bands where only N = 3 harmonics fit;
/// tests/analysis/diagnosis_test.cpp holds it below this in ≥ 49 of 50 records.
inline constexpr double kDiagnosisThresholdDb = 10.0;

/// Harmonics of the shaft-rate series (1×, 2×, 3×: run-out, looseness).
inline constexpr int kShaftHarmonics = 3;

struct DiagnosisOptions {
  bool prewhiten = true;                        ///< cepstrum pre-whitening
  bool remove_synchronous = false;              ///< subtract the time-synchronous average first
  std::optional<signal::FrequencyBand> band{};  ///< user band: the only candidate
  bool kurtogram = true;          ///< add the constrained fast kurtogram band as a candidate
  double speed_tolerance = 0.02;  ///< relative search window of every fundamental
  int max_harmonics = 10;         ///< N of each series (fewer when they do not fit)
  double threshold_db = kDiagnosisThresholdDb;
  std::size_t floor_half_width = 50;  ///< bins each side of the running-median floor
  double minimum_periods = 10.0;      ///< fewer periods of a fundamental in the record: unresolved
};

/// Evidence of one family.
struct FamilyEvidence {
  signal::LineFamily family = signal::LineFamily::none;
  std::string label;                ///< "BPFO", "BPFI", "2xBSF", "FTF", "f_shaft"
  double nominal = 0.0;             ///< kinematic fundamental at the given speed [Hz]
  bool resolved = true;             ///< ≥ minimum_periods periods in the record
  signal::SeriesEvidence evidence;  ///< empty when unresolved
};

struct BandChoice {
  signal::FrequencyBand band;
  std::string source;              ///< "full band", "kurtogram", "user"
  double spectral_kurtosis = 0.0;  ///< kurtogram only
  double best_score_db = 0.0;      ///< of its best bearing family
  signal::LineFamily best_family = signal::LineFamily::none;
};

struct Diagnosis {
  signal::LineFamily verdict = signal::LineFamily::none;  ///< none, outer, inner, element, cage
  std::string reason;                                     ///< one sentence
  double threshold_db = 0.0;
  std::vector<FamilyEvidence> families;  ///< outer, inner, element, cage: by score, best first
  FamilyEvidence shaft;                  ///< shaft-rate evidence (run-out, looseness)
  BandChoice band;                       ///< the band used
  std::vector<BandChoice> candidates;    ///< every band tried
  double shaft_hz = 0.0;                 ///< speed used after the search [Hz]
  bool prewhitened = false;
  bool synchronous_removed = false;
  signal::Spectrum squared_envelope;          ///< SES of the band used (for figures)
  kinematics::DefectFrequencies frequencies;  ///< at the given speed
};

/// "none", "outer", "inner", "element", "cage" (signal::family_name, "none" for none).
std::string verdict_name(signal::LineFamily verdict);

/// Diagnose `samples` (dim N ≥ 512, f_s = sample_rate [Hz]) of `bearing` at its shaft speed.
/// std::invalid_argument on a bad sample rate, speed or record.
Diagnosis diagnose(std::span<const double> samples, double sample_rate,
                   const BearingAtSpeed& bearing, const DiagnosisOptions& options = {});

/// JSON of docs/diagnosis.md: verdict, reason, threshold_db, families [{family, label,
/// nominal, fundamental, resolved, score_db, sideband_db, lines [{harmonic, sideband, frequency,
/// amplitude, snr_db, excluded}]}], shaft, band, candidates, shaft_hz, conditioning.
nlohmann::json diagnosis_json(const Diagnosis& diagnosis);

}  // namespace raceway::analysis
