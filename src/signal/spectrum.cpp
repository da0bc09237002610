// Amplitude spectrum and Welch PSD; formulas in include/raceway/signal/spectrum.hpp.
#include "raceway/signal/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "raceway/signal/fft.hpp"

namespace raceway::signal {
namespace {

void check_arguments(std::span<const double> samples, double sample_rate, const char* who) {
  if (samples.size() < 2) {
    throw std::invalid_argument(std::string(who) + ": need at least 2 samples, got " +
                                std::to_string(samples.size()));
  }
  if (!(sample_rate > 0.0) || !std::isfinite(sample_rate)) {
    throw std::invalid_argument(std::string(who) + ": sample rate must be a positive number");
  }
}

}  // namespace

Window parse_window(std::string_view name) {
  if (name == "rectangular") return Window::rectangular;
  if (name == "hann") return Window::hann;
  if (name == "flattop") return Window::flattop;
  throw std::invalid_argument("unknown window \"" + std::string(name) +
                              "\" (valid: rectangular, hann, flattop)");
}

std::string_view window_name(Window window) {
  switch (window) {
    case Window::rectangular: return "rectangular";
    case Window::hann: return "hann";
    case Window::flattop: return "flattop";
  }
  return "unknown";
}

std::vector<double> window_coefficients(Window window, std::size_t n) {
  // Cosine-sum coefficients a_m; flat-top from MATLAB flattopwin (D'Antona & Ferrero 2006).
  static constexpr double rectangular[] = {1.0};
  static constexpr double hann[] = {0.5, 0.5};
  static constexpr double flattop[] = {0.21557895, 0.41663158, 0.277263158, 0.083578947,
                                       0.006947368};
  std::span<const double> a = rectangular;
  if (window == Window::hann) a = hann;
  if (window == Window::flattop) a = flattop;
  std::vector<double> w(n);
  const double step = 2.0 * std::numbers::pi / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t m = 0; m < a.size(); ++m) {
      const double sign = (m % 2 == 0) ? 1.0 : -1.0;
      sum += sign * a[m] * std::cos(step * static_cast<double>(m * i));
    }
    w[i] = sum;
  }
  return w;
}

Spectrum amplitude_spectrum(std::span<const double> samples, double sample_rate, Window window,
                            bool remove_mean) {
  check_arguments(samples, sample_rate, "amplitude_spectrum");
  const std::size_t n = samples.size();
  const std::vector<double> w = window_coefficients(window, n);
  const double s1 = std::accumulate(w.begin(), w.end(), 0.0);
  const double mean =
      remove_mean ? std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(n)
                  : 0.0;
  RealFft fft(n);
  auto in = fft.input();
  for (std::size_t i = 0; i < n; ++i) in[i] = (samples[i] - mean) * w[i];
  fft.execute();
  const auto out = fft.output();
  Spectrum result;
  result.resolution = sample_rate / static_cast<double>(n);
  result.nyquist_last = n % 2 == 0;
  result.frequency.resize(out.size());
  result.value.resize(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    // A_k = 2|X_k|/S₁, halved at DC and (even N) at Nyquist, which have no mirror bin.
    const bool unmirrored = (k == 0) || (n % 2 == 0 && k == n / 2);
    result.frequency[k] = static_cast<double>(k) * result.resolution;
    result.value[k] = (unmirrored ? 1.0 : 2.0) * std::abs(out[k]) / s1;
  }
  return result;
}

Spectrum welch_psd(std::span<const double> samples, double sample_rate,
                   const WelchOptions& options) {
  check_arguments(samples, sample_rate, "welch_psd");
  const std::size_t n = samples.size();
  const std::size_t length =
      options.segment_length == 0 ? std::min<std::size_t>(n, 4096) : options.segment_length;
  if (length < 2 || length > n) {
    throw std::invalid_argument("welch_psd: segment length " + std::to_string(length) +
                                " must be in [2, " + std::to_string(n) + "] (the record length)");
  }
  if (!(options.overlap >= 0.0 && options.overlap < 1.0)) {
    throw std::invalid_argument("welch_psd: overlap must be in [0, 1)");
  }
  const std::size_t hop = std::max<std::size_t>(
      1,
      static_cast<std::size_t>(std::lround(static_cast<double>(length) * (1.0 - options.overlap))));
  const std::vector<double> w = window_coefficients(options.window, length);
  double s2 = 0.0;
  for (double v : w) s2 += v * v;

  RealFft fft(length);
  Spectrum result;
  result.resolution = sample_rate / static_cast<double>(length);
  result.nyquist_last = length % 2 == 0;
  result.frequency.resize(length / 2 + 1);
  result.value.assign(length / 2 + 1, 0.0);
  std::size_t segments = 0;
  auto in = fft.input();
  // Average |X_k|² over segments starting at 0, hop, 2·hop, … that fit in the record.
  for (std::size_t start = 0; start + length <= n; start += hop, ++segments) {
    double mean = 0.0;
    for (std::size_t i = 0; i < length; ++i) mean += samples[start + i];
    mean /= static_cast<double>(length);
    for (std::size_t i = 0; i < length; ++i) in[i] = (samples[start + i] - mean) * w[i];
    fft.execute();
    const auto out = fft.output();
    for (std::size_t k = 0; k < out.size(); ++k) result.value[k] += std::norm(out[k]);
  }
  const double scale = 1.0 / (sample_rate * s2 * static_cast<double>(segments));
  for (std::size_t k = 0; k < result.value.size(); ++k) {
    const bool unmirrored = (k == 0) || (length % 2 == 0 && k == length / 2);
    result.frequency[k] = static_cast<double>(k) * result.resolution;
    result.value[k] *= (unmirrored ? 1.0 : 2.0) * scale;
  }
  return result;
}

}  // namespace raceway::signal

namespace raceway::signal {

Spectrogram spectrogram(std::span<const double> samples, double sample_rate,
                        const SpectrogramOptions& options) {
  check_arguments(samples, sample_rate, "spectrogram");
  const std::size_t n = samples.size();
  const std::size_t length = options.segment_length;
  if (length < 2 || length > n) {
    throw std::invalid_argument("spectrogram: segment length " + std::to_string(length) +
                                " must be in [2, " + std::to_string(n) + "] (the record length)");
  }
  if (!(options.overlap >= 0.0 && options.overlap < 1.0)) {
    throw std::invalid_argument("spectrogram: overlap must be in [0, 1)");
  }
  const std::size_t hop = std::max<std::size_t>(
      1,
      static_cast<std::size_t>(std::lround(static_cast<double>(length) * (1.0 - options.overlap))));
  const std::vector<double> w = window_coefficients(options.window, length);
  const double s1 = std::accumulate(w.begin(), w.end(), 0.0);
  const std::size_t bins = length / 2 + 1;
  const std::size_t frames = (n - length) / hop + 1;

  Spectrogram result;
  result.resolution = sample_rate / static_cast<double>(length);
  result.frequency.resize(bins);
  for (std::size_t k = 0; k < bins; ++k)
    result.frequency[k] = static_cast<double>(k) * result.resolution;
  result.time.resize(frames);
  result.amplitude.resize(frames * bins);
  RealFft fft(length);
  auto in = fft.input();
  for (std::size_t f = 0; f < frames; ++f) {
    const std::size_t start = f * hop;
    result.time[f] =
        (static_cast<double>(start) + 0.5 * static_cast<double>(length - 1)) / sample_rate;
    double mean = 0.0;
    for (std::size_t i = 0; i < length; ++i) mean += samples[start + i];
    mean /= static_cast<double>(length);
    for (std::size_t i = 0; i < length; ++i) in[i] = (samples[start + i] - mean) * w[i];
    fft.execute();
    const auto out = fft.output();
    for (std::size_t k = 0; k < bins; ++k) {
      const bool unmirrored = (k == 0) || (length % 2 == 0 && k == length / 2);
      result.amplitude[f * bins + k] = (unmirrored ? 1.0 : 2.0) * std::abs(out[k]) / s1;
    }
  }
  return result;
}

}  // namespace raceway::signal
