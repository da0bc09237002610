// Response of a structure to a logarithmic sine sweep: amplitude and transmissibility against
// the sweep's instantaneous frequency, resonances with their half-power Q, and jumps.
//
// Tracking filter (the method of shaker controllers and of ISO 7626-2's swept-sine testing):
// the sweep law is known, f(t) = f₀ e^{βt} with β = ±R ln2/60 (R octave/min), phase
// φ(t) = 2π f₀ (e^{βt} − 1)/β. Around each analysis time t_c the response y and the input x are
// demodulated by e^{−iφ(t)} and averaged with a Hann window w over `cycles` periods of f(t_c):
//   Y(t_c) = 2 Σ w_i y_i e^{−iφ_i} / Σ w_i,
// the complex amplitude of the component that follows the drive (for a steady sine
// y = Y sin(φ + θ) this returns |Y| exactly; the harmonics k f land on the zeros of the Hann
// window's transform and are rejected to < 1e-4, broadband noise by the filter bandwidth
// ≈ 2 f/cycles). Transmissibility H = Y/X, |H| and arg H (the phase of the response relative to
// the input). Besides the fundamental the window's largest |y| is kept (`peak`: the amplitude a
// peak-hold controller shows, harmonics and impacts included).
//
// Resonances: local maxima of |H| whose half-power points |H| = |H|_max/√2 are found on both
// sides before |H| rises above the maximum again (interpolated linearly in ln f); Q =
// f_r/(f₂ − f₁) (half-power bandwidth). Resolution: a window spans R·cycles/(60 f) octave of
// the sweep, a resonance's half-power band 1/(Q ln 2) octave; keep the first well below the
// second (2 oct/min, 16 cycles at 777 Hz: 7e-4 octave against 0.072 for Q = 20).
// Sweep-rate distortion (the response lags the drive: the peak falls and moves in the sweep
// direction, ISO 7626-2): measured on a linear SDOF of Q = 10 at 100 Hz (tests/app
// sweep_response_cli_test.cpp), 6 oct/min moves the peak by +0.4 % (up) / −0.4 % (down) and Q
// by −1.4 %; 2 oct/min by ±0.1 % and −0.8 %.
// Jumps (nonlinear resonance, e.g. a gapping or hardening bearing pair: Hinque & Seiler 2018,
// the up and down sweeps of Figs. 5-6): the fundamental amplitude changes by a factor ≥
// jump_ratio between two analysis points one window apart (the filter cannot resolve faster
// changes, and a linear resonance of quality Q changes by at most e^{Q·Δln f} over Δln f).
// With the default 48 points per octave (Δ ln f = 0.0144) a linear resonance up to Q ≈ 45
// stays below the default ratio 2; a sharper linear peak is reported as a jump.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace raceway::signal {

/// A logarithmic sweep f(t) = start_hz · 2^{±R t/60} for t ≥ 0 (t = 0 at the first sample).
struct SweepLaw {
  double start_hz = 0.0;            ///< f₀ [Hz] > 0
  double stop_hz = 0.0;             ///< [Hz] > 0, ≠ start (stop > start: an up sweep)
  double octaves_per_minute = 0.0;  ///< R > 0
  /// β [1/s]: d ln f/dt, negative for a down sweep.
  double beta() const;
  /// Instantaneous frequency f(t) [Hz].
  double frequency(double t) const;
  /// Phase φ(t) = 2π f₀ (e^{βt} − 1)/β [rad].
  double phase(double t) const;
  /// Time at which f(t) = f [Hz] [s].
  double time_at(double frequency_hz) const;
  /// Length of the sweep 60·|log2(stop/start)|/R [s].
  double duration() const;
};

struct SweepResponseOptions {
  double cycles = 16.0;           ///< tracking-filter window [periods of f(t_c)], ≥ 2
  double points_per_octave = 48;  ///< analysis points, > 0
  double jump_ratio = 2.0;        ///< amplitude change that counts as a jump, > 1
  /// Analyse only where the window lies in [start_time, end_time] [s] (end_time < 0: the end).
  double start_time = 0.0;
  double end_time = -1.0;
  double first_sample_time = 0.0;  ///< t of sample 0 on the sweep's clock [s] (a cut record)
};

/// One analysis point.
struct SweepPoint {
  double time = 0.0;              ///< window centre t_c [s]
  double frequency = 0.0;         ///< f(t_c) [Hz]
  double response = 0.0;          ///< |Y|, fundamental amplitude of the response (its unit)
  double input = 0.0;             ///< |X|, of the input
  double transmissibility = 0.0;  ///< |Y/X|
  double phase = 0.0;             ///< arg(Y/X) [rad], in (−π, π]
  double peak = 0.0;              ///< max |y| in the window
};

struct Resonance {
  double frequency = 0.0;         ///< of the |H| maximum [Hz]
  double peak = 0.0;              ///< |H| there
  double response = 0.0;          ///< |Y| there
  double q = 0.0;                 ///< f/(f₂ − f₁), half-power
  double lower_half_power = 0.0;  ///< f₁ [Hz]
  double upper_half_power = 0.0;  ///< f₂ [Hz]
};

struct Jump {
  double frequency = 0.0;  ///< f halfway (geometric mean) between the two points [Hz]
  double from = 0.0;       ///< |Y| before (in sweep order)
  double to = 0.0;         ///< |Y| after
  bool drop = false;       ///< to < from
};

struct SweepResponse {
  bool up = true;                     ///< sweep direction
  std::vector<SweepPoint> points;     ///< in time order (descending f for a down sweep)
  std::vector<Resonance> resonances;  ///< ascending frequency
  std::vector<Jump> jumps;            ///< in time order
};

/// Sweep response of `response` to `input` (both dim N, uniformly sampled at sample_rate [Hz],
/// sample i at t = first_sample_time + i/sample_rate on the sweep's clock). Throws
/// std::invalid_argument for mismatched or too short records, a bad law or bad options, and when no
/// window fits.
SweepResponse sweep_response(std::span<const double> response, std::span<const double> input,
                             double sample_rate, const SweepLaw& law,
                             const SweepResponseOptions& options = {});

/// Resonances of a transmissibility curve |H|(f) (points in any frequency order).
std::vector<Resonance> find_resonances(const std::vector<SweepPoint>& points);

}  // namespace raceway::signal
