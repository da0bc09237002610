// Spectral peaks and their fault-family labels.
//
// Peaks: local maxima of a one-sided spectrum that stand above the local noise floor (median of
// the surrounding bins, robust to the peaks themselves), strongest first. Frequency refined by the
// vertex of the parabola through the peak bin b and its neighbours a, c (quadratic interpolation,
// Smith & Serra 1987): δ = ½(a − c)/(a − 2b + c) bins. The height is the peak bin's value: the
// parabola overshoots on a flat-top window's flat main lobe, and amplitude accuracy is what that
// window is for.
//
// Labels: the kinematic families of DESIGN.md §2 (kinematics::defect_frequencies) and
// Randall & Antoni 2011 §2: f_shaft, FTF, BPFO, BPFI, BSF, and n× harmonics of each; BPFI with
// ±m·f_shaft sidebands (an inner-race fault turns with the shaft through the load zone); the
// element-defect rate 2·BSF with ±m·FTF sidebands (the element turns with the cage). A peak gets
// the name of the nearest family line within a relative tolerance, "" when none is that close.
//
// Named frequencies: any other source of lines goes through the same labeller as a list of
// (name, frequency) pairs — the natural frequencies a run stores (`f_n1`, `f_n2`, …,
// model/modes.hpp), and later e.g. the wave-passage frequencies of waviness defects. They become
// FamilyLines of a lower priority (named_frequency_lines): among the lines within the tolerance
// of a peak the highest priority wins (smallest `priority` value; the fault families are 0),
// and within one priority the nearest. So a peak within 1 % of both BPFO and f_n1 is "BPFO": the
// fault family is the diagnostic statement, and a resonance near a fault line is reported by its
// own list (e.g. `raceway modes`). A named frequency is one line: no harmonics, no sidebands
// (add them to the list under their own names when a source has them).
//
// Families: every line, and so every labelled peak, carries the machine name of what it belongs
// to next to its human label — `outer` (BPFO and harmonics), `inner` (BPFI, harmonics and their
// ±f_shaft sidebands), `element` (BSF harmonics, 2·BSF and its ±FTF sidebands), `cage` (FTF),
// `shaft` (f_shaft), and for named frequencies the family their source gives (`natural`,
// `wave_passage`). Programs read the family; people read the label ("2xBPFI", "BPFI+f_shaft").
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "raceway/kinematics/frequencies.hpp"
#include "raceway/signal/spectrum.hpp"

namespace raceway::signal {

/// What a line belongs to (family_name gives the name every JSON uses).
enum class LineFamily { none, shaft, cage, outer, inner, element, natural, wave_passage };

/// "", "shaft", "cage", "outer", "inner", "element", "natural", "wave_passage".
std::string_view family_name(LineFamily family);

struct Peak {
  double frequency = 0.0;                ///< interpolated [Hz]
  double amplitude = 0.0;                ///< value of the peak bin, in the spectrum's unit
  std::size_t bin = 0;                   ///< index of the local maximum in the spectrum
  std::string label;                     ///< fault-family label, "" when none (see label_peaks)
  LineFamily family = LineFamily::none;  ///< family of the labelling line
};

struct PeakOptions {
  std::size_t max_peaks = 10;
  double min_frequency = 0.0;  ///< [Hz], peaks below are ignored (e.g. to skip DC leakage)
  double max_frequency = std::numeric_limits<double>::infinity();  ///< [Hz]
  double floor_factor = 3.0;          ///< a peak must exceed floor_factor × local median
  std::size_t floor_half_width = 50;  ///< bins each side used for the local median
};

/// Peaks of `spectrum`, strongest first (at most max_peaks).
std::vector<Peak> find_peaks(const Spectrum& spectrum, const PeakOptions& options = {});

/// One line of a fault family.
struct FamilyLine {
  std::string label;       ///< "BPFI", "2xBPFO", "BPFI+f_shaft", "2xBSF-FTF", "3xf_shaft"
  double frequency = 0.0;  ///< [Hz]
  /// Among the lines within tolerance the smallest value wins (then the nearest line). Fault
  /// families: 0; named frequencies: kNamedFrequencyPriority unless the caller chooses.
  int priority = 0;
  LineFamily family = LineFamily::none;
};

/// Default priority of named frequencies: behind the fault families.
inline constexpr int kNamedFrequencyPriority = 1;

/// A frequency with a name from any source other than the bearing kinematics (natural
/// frequencies "f_n1", …; wave-passage frequencies of a waviness defect, …).
struct NamedFrequency {
  std::string name;
  double frequency = 0.0;                ///< [Hz]; a value ≤ 0 or not finite gives no line
  LineFamily family = LineFamily::none;  ///< of the source, e.g. natural for f_n1
};

/// One line per named frequency, at `priority`; non-positive and non-finite frequencies dropped.
std::vector<FamilyLine> named_frequency_lines(const std::vector<NamedFrequency>& frequencies,
                                              int priority = kNamedFrequencyPriority);

/// The name of natural frequency k (1-based) in labels and results files: "f_n1", "f_n2", …
std::string natural_frequency_name(int k);

struct FamilyOptions {
  int harmonics = 5;        ///< n = 1 … harmonics for every family (BSF: 1 … 2·harmonics)
  int sideband_orders = 1;  ///< m = 1 … sideband_orders
};

/// The lines of every family for a bearing whose inner ring turns at shaft_hz (outer ring
/// fixed), fundamentals first. BSF harmonics kxBSF with even k are the element-defect lines
/// (2xBSF = 2·BSF) and carry the ±FTF sidebands.
std::vector<FamilyLine> fault_family_lines(const kinematics::DefectFrequencies& frequencies,
                                           double shaft_hz, const FamilyOptions& options = {});

/// The line within |f − f_line| ≤ relative_tolerance · f_line of the highest priority (smallest
/// `priority`), the nearest of those; nullptr if none.
const FamilyLine* labelling_line(double frequency, const std::vector<FamilyLine>& lines,
                                 double relative_tolerance = 0.01);

/// Label of labelling_line; "" if none.
std::string label_frequency(double frequency, const std::vector<FamilyLine>& lines,
                            double relative_tolerance = 0.01);

/// Set the label and family of every peak (labelling_line with the same tolerance).
void label_peaks(std::vector<Peak>& peaks, const std::vector<FamilyLine>& lines,
                 double relative_tolerance = 0.01);

/// Label with the fault-family lines and extra named frequencies together (the named ones at
/// kNamedFrequencyPriority, i.e. a family line within tolerance wins). Either list may be empty.
void label_peaks(std::vector<Peak>& peaks, const std::vector<FamilyLine>& family_lines,
                 const std::vector<NamedFrequency>& named, double relative_tolerance = 0.01);

/// A fault family's comb found among the peaks (series membership, label_peaks_by_series).
struct PresentSeries {
  LineFamily family = LineFamily::none;
  std::string base;            ///< "BPFO", "BPFI", "BSF", "FTF", "f_shaft"
  double fundamental = 0.0;    ///< fitted to the members [Hz]
  std::vector<int> harmonics;  ///< member orders k, ascending
  /// "BPFO x1…14" (the orders from the lowest to the highest member).
  std::string summary() const;
};

struct SeriesLabelOptions {
  double relative_tolerance = 0.01;  ///< of a fundamental (slip); lines k·f₀ searched within
  double resolution = 0.0;  ///< spectrum bin [Hz]: membership window 1.5 bins (0: 0.1 % of f)
  int minimum_members = 3;  ///< distinct harmonics for a series to be present
  int sideband_orders = 2;  ///< m = 1, 2: the load zone modulates an inner race at several orders
};

/// Label `peaks` by series membership (issue 13): for every family (outer BPFO, inner BPFI,
/// element BSF, cage FTF, shaft) its fundamental is fitted to the peaks of `evidence` (a longer
/// list of the same spectrum's peaks) that lie within the relative tolerance of one of its
/// harmonics k·f₀ (any k below the top of the list, as long as the tolerance cannot confuse k with
/// k ± 1); the family is present when ≥ minimum_members distinct harmonics lie within the window
/// max(1 bin, 0.2 % f) of k·f₀_fit. A peak then takes, in this order:
///   1. the plain harmonic of a present race, element or cage family (nearest in windows);
///   2. a sideband of a present family (k·BPFI ± m·f_shaft, k·BSF ± m·FTF for even k);
///   3. a harmonic of a present shaft series (the shaft rate is measured: same window);
///   4. the nearest of `fallback` within the relative tolerance (the fixed n ≤ 5 family lines and
///      the named frequencies, label_peaks above).
/// So the comb of a race fault is labelled up to its highest line, a plain harmonic wins over a
/// sideband of another family, and high shaft harmonics do not swallow every line. Returns the
/// present series (bearing families first, then the shaft).
std::vector<PresentSeries> label_peaks_by_series(std::vector<Peak>& peaks,
                                                 const std::vector<Peak>& evidence,
                                                 const kinematics::DefectFrequencies& frequencies,
                                                 double shaft_hz,
                                                 const std::vector<FamilyLine>& fallback,
                                                 const SeriesLabelOptions& options = {});

}  // namespace raceway::signal
