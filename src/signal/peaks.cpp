// Peak finding and fault-family labelling; methods in include/raceway/signal/peaks.hpp.
#include "raceway/signal/peaks.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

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
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double f = spectrum.frequency[k];
    if (f < options.min_frequency || f > options.max_frequency) continue;
    if (!(a[k] > a[k - 1] && a[k] >= a[k + 1])) continue;
    // Local noise floor: median of the bins within ±floor_half_width.
    const std::size_t lo = k > options.floor_half_width ? k - options.floor_half_width : 0;
    const std::size_t hi = std::min(n, k + options.floor_half_width + 1);
    window.assign(a.begin() + static_cast<std::ptrdiff_t>(lo),
                  a.begin() + static_cast<std::ptrdiff_t>(hi));
    auto middle = window.begin() + static_cast<std::ptrdiff_t>(window.size() / 2);
    std::nth_element(window.begin(), middle, window.end());
    if (!(a[k] > options.floor_factor * *middle)) continue;
    // Frequency: vertex of the parabola through bins k−1, k, k+1.
    const double left = a[k - 1];
    const double centre = a[k];
    const double right = a[k + 1];
    const double curvature = left - 2.0 * centre + right;
    const double delta = curvature != 0.0 ? 0.5 * (left - right) / curvature : 0.0;
    Peak peak;
    peak.bin = k;
    peak.frequency = f + delta * spectrum.resolution;
    peak.amplitude = centre;  // the window sets amplitude accuracy (flat-top: < 0.02 %)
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

}  // namespace raceway::signal
