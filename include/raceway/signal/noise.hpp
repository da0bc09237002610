// Dataset-mode sensor models for recorded signals (docs/dataset.md, `[sweep.noise]`):
// additive white Gaussian measurement noise at a given SNR and a sensor band-limit.
//
// Both work in place on one signal and are deterministic: the same input, SNR and seed give the
// same output on every platform that has IEEE-754 doubles and a correctly rounded libm for
// log/sqrt/cos/sin (glibc), because the generator is std::mt19937_64 (its output sequence is fixed
// by the C++ standard) with a Box–Muller transform written here rather than
// std::normal_distribution (whose algorithm differs between standard libraries).
#pragma once

#include <cstdint>
#include <span>

namespace raceway::signal {

/// \brief Add white Gaussian noise so that 10·log10(P_signal / P_noise) = snr_db.
///
/// P_signal is the mean-removed power of x, (1/N) Σ (x_n − x̄)²; the noise is zero-mean with
/// standard deviation σ = sqrt(P_signal · 10^(−snr_db/10)). Normal deviates come from
/// std::mt19937_64(seed) through Box–Muller on 53-bit uniforms u = (r >> 11)·2⁻⁵³ (both deviates
/// of each pair are used, so draw n uses 2·ceil(n/2) generator outputs).
/// \param x       signal, modified in place (dim N; N = 0 does nothing)
/// \param snr_db  signal-to-noise ratio [dB], finite (negative means more noise than signal)
/// \param seed    generator seed; the same seed gives the same noise sequence
/// A constant signal (P_signal = 0) is left unchanged: there is no power to refer the SNR to.
/// Throws std::invalid_argument for a non-finite snr_db.
void add_measurement_noise(std::span<double> x, double snr_db, std::uint64_t seed);

/// \brief Sensor band-limit: remove every frequency above `cutoff`, zero phase, flat passband.
///
/// Method: the signal is extended by its mirror image (even extension, so the periodic
/// continuation has no jump at the ends and leakage falls as 1/k² instead of 1/k) and transformed
/// with a real FFT of length 2N (FFTW through raceway::signal::RealFft / ComplexFft, planning under
/// raceway::fftw_planner_mutex()); bin k is at f_k = k·fs/(2N). The spectrum is multiplied by
///   H(f) = 1                                      for f ≤ f_t,
///          ½ (1 + cos(π (f − f_t)/(cutoff − f_t)))   for f_t < f < cutoff,
///          0                                      for f ≥ cutoff,
/// with the taper start f_t = cutoff − max(0.05·cutoff, 4·fs/(2N)) (a short raised-cosine edge,
/// 5 % of the cutoff or 4 bins, whichever is wider, clamped at 0), and transformed back; the first
/// N samples are the result. The mean (f = 0) is kept. A cutoff at or above the Nyquist frequency
/// fs/2 leaves x unchanged.
/// \param x            signal, modified in place (dim N; N < 2 does nothing)
/// \param sample_rate  fs [Hz] > 0
/// \param cutoff       highest frequency passed [Hz] > 0
/// Throws std::invalid_argument for a non-positive or non-finite sample_rate or cutoff.
void band_limit(std::span<double> x, double sample_rate, double cutoff);

}  // namespace raceway::signal
