// Amplitude spectrum and power spectral density of a uniformly sampled real signal.
//
// Amplitude-correct scaling (Heinzel, Rüdiger & Schilling 2002, "Spectrum and spectral density
// estimation by the DFT", §9): for a window w_n with S₁ = Σw_n, S₂ = Σw_n², a sine of amplitude A
// on bin k gives |X_k| = A·S₁/2, so the one-sided amplitude is A_k = 2|X_k|/S₁ (|X_0|/S₁ at DC and
// at Nyquist). Welch's PSD (Welch 1967) averages periodograms of overlapping windowed segments:
// PSD_k = 2|X_k|²/(f_s·S₂) one-sided [units²/Hz] (no factor 2 at DC and Nyquist), so that
// Σ PSD_k·Δf = the signal's mean-square (Parseval).
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace raceway::signal {

/// Data windows, periodic (DFT-even) form w_n = Σ_m (−1)^m a_m cos(2π m n / N).
enum class Window {
  rectangular,  ///< a₀ = 1: exact for bin-centred lines, 36 % scalloping loss worst case
  hann,         ///< a = {0.5, 0.5}: general use, 15 % worst-case scalloping
  flattop,      ///< 5-term flat-top (MATLAB flattopwin / ISO 18431-1): < 0.02 % scalloping,
                ///< for amplitudes; main lobe ±5 bins
};

/// "rectangular", "hann", "flattop"; std::invalid_argument otherwise.
Window parse_window(std::string_view name);
std::string_view window_name(Window window);

/// The n window coefficients (dim n).
std::vector<double> window_coefficients(Window window, std::size_t n);

/// One-sided spectrum on the frequencies k·f_s/N, k = 0 … N/2.
struct Spectrum {
  std::vector<double> frequency;  ///< [Hz], dim N/2 + 1
  std::vector<double> value;      ///< amplitude [signal unit] or density [unit²/Hz], same dim
  double resolution = 0.0;        ///< bin spacing Δf = f_s/N [Hz]
  /// The last bin is f_s/2 (even N): it has no mirror image, so its value is not doubled and
  /// a line there folds onto itself (find_peaks compares it doubled with its neighbours).
  bool nyquist_last = false;
};

/// Amplitude spectrum of the whole record (one FFT of length N = samples.size()).
/// \param samples      signal (dim N ≥ 2)
/// \param sample_rate  f_s [Hz] > 0
/// \param window       data window; the mean is removed first when remove_mean is true
/// A sine A·cos(2πft) gives a line of height A at f (exactly for bin-centred f with any window;
/// within the window's scalloping loss otherwise). std::invalid_argument on bad arguments.
Spectrum amplitude_spectrum(std::span<const double> samples, double sample_rate,
                            Window window = Window::hann, bool remove_mean = true);

struct WelchOptions {
  std::size_t segment_length = 0;  ///< samples per segment; 0 = min(N, 4096)
  double overlap = 0.5;            ///< fraction of a segment shared with the next, [0, 1)
  Window window = Window::hann;
};

/// Welch PSD [unit²/Hz]; each segment's mean is removed before windowing. One FFT plan for all
/// segments, no allocation inside the segment loop.
Spectrum welch_psd(std::span<const double> samples, double sample_rate,
                   const WelchOptions& options = {});

}  // namespace raceway::signal

namespace raceway::signal {

struct SpectrogramOptions {
  std::size_t segment_length = 1024;  ///< samples per frame (≤ record length)
  double overlap = 0.75;              ///< fraction of a frame shared with the next, [0, 1)
  Window window = Window::hann;
};

/// Short-time amplitude spectrum (STFT, Allen & Rabiner 1977): frames of segment_length samples
/// every hop = round(segment_length·(1 − overlap)), each mean-removed, windowed and scaled like
/// amplitude_spectrum, so a steady sine shows its amplitude in every frame.
struct Spectrogram {
  std::vector<double> time;       ///< frame centres [s], dim frames
  std::vector<double> frequency;  ///< [Hz], dim bins = segment_length/2 + 1
  std::vector<double> amplitude;  ///< frame-major: amplitude[f·bins + k], dim frames × bins
  double resolution = 0.0;        ///< Δf [Hz]
  std::size_t frames() const { return time.size(); }
  std::size_t bins() const { return frequency.size(); }
};

Spectrogram spectrogram(std::span<const double> samples, double sample_rate,
                        const SpectrogramOptions& options = {});

}  // namespace raceway::signal
