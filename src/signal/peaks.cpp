// Peak finding and fault-family labelling; methods in include/raceway/signal/peaks.hpp.
#include "raceway/signal/peaks.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace raceway::signal {

std::string_view family_name(LineFamily family) {
  switch (family) {
    case LineFamily::none: return "";
    case LineFamily::shaft: return "shaft";
    case LineFamily::cage: return "cage";
    case LineFamily::outer: return "outer";
    case LineFamily::inner: return "inner";
    case LineFamily::element: return "element";
    case LineFamily::natural: return "natural";
    case LineFamily::wave_passage: return "wave_passage";
  }
  return "";
}

std::vector<Peak> find_peaks(const Spectrum& spectrum, const PeakOptions& options) {
  const auto& a = spectrum.value;
  const std::size_t n = a.size();
  std::vector<Peak> peaks;
  if (n < 3) return peaks;
  std::vector<double> window;
  window.reserve(2 * options.floor_half_width + 1);
  // The Nyquist bin (even N) is not doubled: a line there is one lobe centred on it, while its
  // neighbours carry the factor 2 of a mirror image (finding 15: a +-1 tone at f_s/2 was a
  // 1.93 peak at 498.9 Hz). For the shape, the bin is doubled and mirrored about itself.
  const std::size_t last = n - 1;
  const auto shape = [&](std::size_t k) {
    return spectrum.nyquist_last && k == last ? 2.0 * a[k] : a[k];
  };
  for (std::size_t k = 1; k < n; ++k) {
    const double f = spectrum.frequency[k];
    if (f < options.min_frequency || f > options.max_frequency) continue;
    if (k == last && !spectrum.nyquist_last) continue;
    const std::size_t right_bin = k == last ? k - 1 : k + 1;
    if (!(shape(k) > shape(k - 1) && shape(k) >= shape(right_bin))) continue;
    // Local noise floor: median of the bins within ±floor_half_width.
    const std::size_t lo = k > options.floor_half_width ? k - options.floor_half_width : 0;
    const std::size_t hi = std::min(n, k + options.floor_half_width + 1);
    window.assign(a.begin() + static_cast<std::ptrdiff_t>(lo),
                  a.begin() + static_cast<std::ptrdiff_t>(hi));
    auto middle = window.begin() + static_cast<std::ptrdiff_t>(window.size() / 2);
    std::nth_element(window.begin(), middle, window.end());
    if (!(a[k] > options.floor_factor * *middle)) continue;
    // Frequency: vertex of the parabola through bins k−1, k, k+1.
    const double left = shape(k - 1);
    const double centre = shape(k);
    const double right = shape(right_bin);
    const double curvature = left - 2.0 * centre + right;
    const double delta = curvature != 0.0 ? 0.5 * (left - right) / curvature : 0.0;
    Peak peak;
    peak.bin = k;
    peak.frequency = f + delta * spectrum.resolution;
    peak.amplitude = a[k];  // the window sets amplitude accuracy (flat-top: < 0.02 %)
    peaks.push_back(std::move(peak));
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const Peak& x, const Peak& y) { return x.amplitude > y.amplitude; });
  if (peaks.size() > options.max_peaks) peaks.resize(options.max_peaks);
  return peaks;
}

std::vector<FamilyLine> fault_family_lines(const kinematics::DefectFrequencies& frequencies,
                                           double shaft_hz, const FamilyOptions& options) {
  std::vector<FamilyLine> lines;
  const auto name = [](int n, const char* base) {
    return n == 1 ? std::string(base) : fmt::format("{}x{}", n, base);
  };
  // Harmonics of the simple families first, so that an exact tie keeps the fundamental.
  struct Simple {
    const char* base;
    double frequency;
    LineFamily family;
  };
  const Simple simple[] = {{"f_shaft", shaft_hz, LineFamily::shaft},
                           {"FTF", frequencies.ftf, LineFamily::cage},
                           {"BPFO", frequencies.bpfo, LineFamily::outer},
                           {"BPFI", frequencies.bpfi, LineFamily::inner}};
  for (int n = 1; n <= options.harmonics; ++n) {
    for (const auto& [base, f, family] : simple) {
      lines.push_back({name(n, base), n * f, 0, family});
    }
  }
  // Odd BSF harmonics too belong to the element: a defect that strikes one race only.
  for (int n = 1; n <= 2 * options.harmonics; ++n) {
    lines.push_back({name(n, "BSF"), n * frequencies.bsf, 0, LineFamily::element});
  }
  // Sidebands: n·BPFI ± m·f_shaft; k·BSF ± m·FTF for even k (n·2BSF).
  for (int m = 1; m <= options.sideband_orders; ++m) {
    const std::string shaft = m == 1 ? "f_shaft" : fmt::format("{}xf_shaft", m);
    const std::string cage = m == 1 ? "FTF" : fmt::format("{}xFTF", m);
    for (int n = 1; n <= options.harmonics; ++n) {
      const double bpfi = n * frequencies.bpfi;
      lines.push_back({name(n, "BPFI") + "+" + shaft, bpfi + m * shaft_hz, 0, LineFamily::inner});
      lines.push_back({name(n, "BPFI") + "-" + shaft, bpfi - m * shaft_hz, 0, LineFamily::inner});
      const double element = 2 * n * frequencies.bsf;
      lines.push_back(
          {name(2 * n, "BSF") + "+" + cage, element + m * frequencies.ftf, 0, LineFamily::element});
      lines.push_back(
          {name(2 * n, "BSF") + "-" + cage, element - m * frequencies.ftf, 0, LineFamily::element});
    }
  }
  std::erase_if(lines, [](const FamilyLine& line) { return !(line.frequency > 0.0); });
  return lines;
}

std::vector<FamilyLine> named_frequency_lines(const std::vector<NamedFrequency>& frequencies,
                                              int priority) {
  std::vector<FamilyLine> lines;
  for (const auto& f : frequencies) {
    if (f.frequency > 0.0 && std::isfinite(f.frequency))
      lines.push_back({f.name, f.frequency, priority, f.family});
  }
  return lines;
}

std::string natural_frequency_name(int k) {
  return fmt::format("f_n{}", k);
}

const FamilyLine* labelling_line(double frequency, const std::vector<FamilyLine>& lines,
                                 double relative_tolerance) {
  const FamilyLine* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& line : lines) {
    const double distance = std::abs(frequency - line.frequency) / line.frequency;
    if (!(distance <= relative_tolerance)) continue;
    // Higher priority (smaller value) first; the nearest within a priority; an exact tie keeps
    // the earlier line (the fundamental before its harmonics' coincidences).
    if (best == nullptr || line.priority < best->priority ||
        (line.priority == best->priority && distance < best_distance)) {
      best = &line;
      best_distance = distance;
    }
  }
  return best;
}

std::string label_frequency(double frequency, const std::vector<FamilyLine>& lines,
                            double relative_tolerance) {
  const FamilyLine* line = labelling_line(frequency, lines, relative_tolerance);
  return line != nullptr ? line->label : std::string();
}

void label_peaks(std::vector<Peak>& peaks, const std::vector<FamilyLine>& lines,
                 double relative_tolerance) {
  for (auto& peak : peaks) {
    const FamilyLine* line = labelling_line(peak.frequency, lines, relative_tolerance);
    peak.label = line != nullptr ? line->label : std::string();
    peak.family = line != nullptr ? line->family : LineFamily::none;
  }
}

void label_peaks(std::vector<Peak>& peaks, const std::vector<FamilyLine>& family_lines,
                 const std::vector<NamedFrequency>& named, double relative_tolerance) {
  std::vector<FamilyLine> lines = family_lines;
  const auto extra = named_frequency_lines(named);
  lines.insert(lines.end(), extra.begin(), extra.end());
  label_peaks(peaks, lines, relative_tolerance);
}

std::string PresentSeries::summary() const {
  if (harmonics.empty()) return base;
  return fmt::format("{} x{}…{}", base, harmonics.front(), harmonics.back());
}

namespace series_label_detail {

struct FamilyBase {
  LineFamily family;
  const char* base;
  double frequency;
};

// Window of series membership around k·f₀_fit [Hz]: 1.5 bins. Once f₀ is fitted to the comb, its
// lines sit at k·f₀ to within the peak interpolation (a fraction of a bin); slip smears a line
// but leaves its centre there. Without a resolution, 0.1 % of the line.
double membership_window(double f, const SeriesLabelOptions& o) {
  return o.resolution > 0.0 ? 1.5 * o.resolution : 0.001 * f;
}

// The family's series among the evidence peaks, or nullopt when fewer than minimum_members.
std::optional<PresentSeries> find_series(const FamilyBase& b, const std::vector<Peak>& evidence,
                                         const SeriesLabelOptions& o) {
  if (!(b.frequency > 0.0)) return std::nullopt;
  // Orders that the tolerance cannot confuse with their neighbours: tol·k·f₀ < f₀/2.
  const double k_max = 0.5 / std::max(o.relative_tolerance, 1e-6);
  struct Candidate {
    int k;
    double estimate;  // f/k
    double frequency;
    double amplitude;
  };
  std::vector<Candidate> candidates;
  for (const auto& p : evidence) {
    const double k = std::round(p.frequency / b.frequency);
    if (k < 1.0 || k > k_max) continue;
    if (std::abs(p.frequency - k * b.frequency) > o.relative_tolerance * p.frequency) continue;
    candidates.push_back({static_cast<int>(k), p.frequency / k, p.frequency, p.amplitude});
  }
  // The fundamental that the most distinct orders support (then the most amplitude).
  std::optional<PresentSeries> best;
  double best_amplitude = 0.0;
  for (const auto& c : candidates) {
    std::vector<int> orders;
    double amplitude = 0.0;
    double weighted = 0.0;
    double weights = 0.0;
    for (const auto& m : candidates) {
      if (std::abs(m.frequency - m.k * c.estimate) > membership_window(m.frequency, o)) continue;
      if (std::find(orders.begin(), orders.end(), m.k) == orders.end()) orders.push_back(m.k);
      amplitude += m.amplitude;
      weighted += m.estimate * m.amplitude * m.k;
      weights += m.amplitude * m.k;
    }
    const std::size_t count = orders.size();
    const std::size_t best_count = best ? best->harmonics.size() : 0;
    if (count > best_count || (count == best_count && amplitude > best_amplitude)) {
      std::sort(orders.begin(), orders.end());
      best =
          PresentSeries{b.family, b.base, weights > 0.0 ? weighted / weights : c.estimate, orders};
      best_amplitude = amplitude;
    }
  }
  if (!best || static_cast<int>(best->harmonics.size()) < o.minimum_members) return std::nullopt;
  // A comb, not scattered coincidences: its members fill at least half of the orders up to the
  // highest (a dense comb such as FTF meets some peak within the window at random).
  if (2 * best->harmonics.size() < static_cast<std::size_t>(best->harmonics.back())) {
    return std::nullopt;
  }
  return best;
}

// The evidence peaks that are members of `series` (within the window of k·f₀_fit).
bool is_member(const Peak& p, const PresentSeries& series, const SeriesLabelOptions& o) {
  const double k = std::round(p.frequency / series.fundamental);
  return k >= 1.0 &&
         std::abs(p.frequency - k * series.fundamental) <= membership_window(p.frequency, o);
}

std::string harmonic_name(int k, const std::string& base) {
  return k == 1 ? base : fmt::format("{}x{}", k, base);
}

}  // namespace series_label_detail

std::vector<PresentSeries> label_peaks_by_series(std::vector<Peak>& peaks,
                                                 const std::vector<Peak>& evidence,
                                                 const kinematics::DefectFrequencies& frequencies,
                                                 double shaft_hz,
                                                 const std::vector<FamilyLine>& fallback,
                                                 const SeriesLabelOptions& o) {
  using namespace series_label_detail;
  const FamilyBase bases[] = {{LineFamily::outer, "BPFO", frequencies.bpfo},
                              {LineFamily::inner, "BPFI", frequencies.bpfi},
                              {LineFamily::element, "BSF", frequencies.bsf},
                              {LineFamily::cage, "FTF", frequencies.ftf},
                              {LineFamily::shaft, "f_shaft", shaft_hz}};
  // Explaining away: the family with the most members (race and element families before the
  // cage, the cage before the shaft) takes its peaks out of the evidence, then the next is
  // sought among the rest (BPFO = Z·FTF: the cage comb holds every BPFO line; 16·BSF = 14·BPFO
  // within 0.04 % on the rail bearing).
  std::vector<PresentSeries> present;
  std::vector<Peak> remaining = evidence;
  std::vector<bool> taken(std::size(bases), false);
  while (true) {
    std::optional<PresentSeries> strongest;
    std::size_t which = 0;
    // Tiers: the race and element combs (sparse, the diagnostic statement), then the cage, then
    // the shaft (dense combs that hold race lines by coincidence or by construction).
    for (const int tier : {0, 1, 2}) {
      for (std::size_t i = 0; i < std::size(bases); ++i) {
        const int own = bases[i].family == LineFamily::cage    ? 1
                        : bases[i].family == LineFamily::shaft ? 2
                                                               : 0;
        if (taken[i] || own != tier) continue;
        auto series = find_series(bases[i], remaining, o);
        if (series && (!strongest || series->harmonics.size() > strongest->harmonics.size())) {
          strongest = std::move(series);
          which = i;
        }
      }
      if (strongest) break;
    }
    if (!strongest) break;
    taken[which] = true;
    std::erase_if(remaining, [&](const Peak& p) { return is_member(p, *strongest, o); });
    present.push_back(std::move(*strongest));
  }
  // Bearing families first, then the shaft.
  std::stable_partition(present.begin(), present.end(),
                        [](const PresentSeries& s) { return s.family != LineFamily::shaft; });
  const auto fitted = [&](LineFamily family, double nominal) {
    for (const auto& s : present) {
      if (s.family == family) return s.fundamental;
    }
    return nominal;
  };
  const double shaft = fitted(LineFamily::shaft, shaft_hz);
  const double cage = fitted(LineFamily::cage, frequencies.ftf);

  for (auto& peak : peaks) {
    const double f = peak.frequency;
    const double window = membership_window(f, o);
    int best_rank = 4;
    double best_distance = std::numeric_limits<double>::infinity();
    std::string label;
    LineFamily family = LineFamily::none;
    const auto offer = [&](int rank, double line, std::string name, LineFamily line_family) {
      const double distance = std::abs(f - line) / window;
      if (!(distance <= 1.0)) return;
      if (rank < best_rank || (rank == best_rank && distance < best_distance)) {
        best_rank = rank;
        best_distance = distance;
        label = std::move(name);
        family = line_family;
      }
    };
    for (const auto& s : present) {
      const auto k = static_cast<int>(std::lround(f / s.fundamental));
      const int rank = s.family == LineFamily::shaft ? 2 : 0;
      if (k >= 1) offer(rank, k * s.fundamental, harmonic_name(k, s.base), s.family);
      // Sidebands of the modulated families.
      const bool inner = s.family == LineFamily::inner;
      const bool element = s.family == LineFamily::element;
      if (!inner && !element) continue;
      const double spacing = inner ? shaft : cage;
      const std::string modulation = inner ? "f_shaft" : "FTF";
      for (int m = 1; m <= o.sideband_orders; ++m) {
        for (const int sign : {-1, 1}) {
          const double centre = f - sign * m * spacing;
          auto n = static_cast<int>(std::lround(centre / s.fundamental));
          if (element && n % 2 != 0) continue;  // FTF sidebands sit around the 2·BSF harmonics
          if (n < 1) continue;
          // Built by append: GCC 12's -Wrestrict misfires on const char* + std::string.
          std::string side(1, sign > 0 ? '+' : '-');
          side.append(harmonic_name(m, modulation));
          offer(1, n * s.fundamental + sign * m * spacing, harmonic_name(n, s.base) + side,
                s.family);
        }
      }
    }
    if (best_rank == 4) {
      const FamilyLine* line = labelling_line(f, fallback, o.relative_tolerance);
      label = line != nullptr ? line->label : std::string();
      family = line != nullptr ? line->family : LineFamily::none;
    }
    peak.label = std::move(label);
    peak.family = family;
  }
  return present;
}

}  // namespace raceway::signal
