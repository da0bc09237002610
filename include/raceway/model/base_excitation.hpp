// Prescribed base (shaker table) motion along one axis: none, constant sine, logarithmic sine
// sweep, stationary Gaussian random from an acceleration PSD, or a measured acceleration record.
//
// Every kind returns acceleration a, velocity v and displacement d that are mutually consistent
// (v' = a, d' = v) and free of drift, because the dynamics uses d and v (spring and damper
// forces to the base body) while the relative-frame view uses a (DESIGN.md §2, "Base excitation
// and random vibration"; ESA paper 002, "Test campaign": sine sweeps 20 Hz–2 kHz, constant sines
// near resonance, random 0.1–9 g RMS). The methods, with their formulas:
//
// - sine:   a = A sin(2πft + φ), v = −A/ω cos(2πft + φ), d = −A/ω² sin(2πft + φ): the zero-mean
//           (steady-state) integrals; the start window below brings them in from rest.
// - sweep:  logarithmic, f(t) = f₀ 2^{±R t/60} (R octave/min), phase φ = (ω₀/β)(e^{βt} − 1),
//           β = ±R ln2/60. a = A sin φ exactly; v, d are the asymptotic (slowly varying) integrals
//           with the first two corrections in ε = β/ω (derived from w' + iωw = 1):
//             v = A/ω [−(1 − 2ε²) cos φ − ε sin φ],  d = A/ω² [−(1 − 11ε²) sin φ + 3ε cos φ],
//           whose residuals are v' − a = −6ε³A cos φ and d' − v = −44ε³(A/ω) sin φ (|ε| ≤ 0.01 is
//           enforced, so < 5e-5 relative; ~1e-11 for a 2 oct/min sweep from 20 Hz). The sweep
//           lasts 60·log2(f_stop/f_start)/R s; outside [0, sweep_duration()] the base is at rest
//           at its reference position (a = v = d = 0), i.e. the excitation ends when the sweep
//           ends.
// - random: time-domain randomisation (Smallwood & Paez 1993; what digital shaker controllers
//           do): independent random-phase multisine frames, crossfaded. Frame k is periodic with
//           period T_f = max(8 T_c, 1000/bandwidth), crossfade T_c = 24/f_low (both independent
//           of the run's duration; 9.6 s and 1.2 s for 20–2000 Hz), lines f_j = j/T_f,
//           a_k(t) = Σ_j √(2 S(f_j) Δf) cos(2πf_j t + θ_jk), θ_jk uniform from mt19937_64 seeded
//           by (seed, k); S log–log interpolated from the table, zero outside it. Frame k plays
//           for one period with weight w_k = sin(π/2·S(x)) over its first T_c (where frame k − 1
//           falls as cos(π/2·S(x))), 1 in between, S the quintic smoothstep: Σw² = 1 at every t,
//           so the variance and PSD are those of one frame, 7/8 of the time one frame plays alone
//           (deterministic line amplitudes), and w is C².
//           The displacement is primary, d = Σ w_k d_k (d_k = the frame's spectrum / −ω²: no line
//           below f_low, an ideal high-pass on the displacement, so no drift for any duration);
//           v = Σ(w_k v_k + w_k' d_k) and a = Σ(w_k a_k + 2w_k' v_k + w_k'' d_k) are its exact
//           derivatives. Same seed → the same motion over the common span for any duration.
//           Values on a grid of step h (≥ 8 samples per period of the highest PSD frequency, a
//           divisor of the output interval); between grid points a quintic Hermite interpolant
//           of d through (d, v, a) at both ends is evaluated and differentiated, so v' = a and
//           d' = v hold exactly (amplitude error ~2e-4 at 8 samples per period).
// - samples: a measured record a_i at t_i (any spacing). a(t) is the C¹ cubic Hermite through
//           the samples with three-point (parabola) slopes; its mean over the record is removed
//           (sensor offset; a table cannot accelerate on average), v is its exact integral with
//           the constant chosen so that v has zero mean, d the exact integral of v with zero
//           mean. Removing the mean of a makes v(t_end) = v(t_0); zero-mean v makes
//           d(t_end) = d(t_0): no velocity or displacement drift. Outside [t_0, t_end] the base
//           is at rest (a = v = d = 0).
//
// Start window (issue 14 item 1; docs/excitation.md "fade_in"). Every kind can be started from
// rest by a C² window on its displacement over T_w (default 3/f_min, f_min = lowest_frequency()):
//   d_w = w d,  v_w = w v + w' d,  a_w = w a + 2 w' v + w'' d,  w(t) = S(t/T_w) for t < T_w,
// S(x) = x³(10 − 15x + 6x²) the quintic smoothstep (S = S' = S'' = 0 at 0; S = 1, S' = S'' = 0
// at 1). So d(0) = v(0) = a(0) = 0 and the motion joins the steady one at T_w with d, v, a
// continuous; the consistency v_w' = a_w, d_w' = v_w is exact (product rule). Windowing d rather
// than a keeps the table's mean position: a windowed acceleration would integrate to a velocity
// and displacement offset. The window's spectrum is ~1/T_w wide (≤ f_min/3), so it does not
// colour the band, and it holds ≤ T_w/duration of the record.
//
// at() is const, allocation-free and thread-safe; copies share the (immutable) sample grids.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace raceway::model {

/// Base motion along the excitation axis at one instant.
struct BaseMotion {
  double acceleration;  ///< [m/s^2]
  double velocity;      ///< [m/s]
  double displacement;  ///< [m]
};

enum class SweepDirection { up, down };

enum class ExcitationKind { none, sine, sweep, random, samples };

/// A one-sided acceleration PSD table with log–log interpolation (straight lines in dB per
/// octave between points, the way test specifications are written) and zero outside the table.
/// A segment with a zero end value is zero over its whole width (log–log toward 0 is −∞ dB).
class AccelerationPsd {
 public:
  /// `frequency` [Hz] > 0 strictly increasing, `value` [(m/s^2)^2/Hz] ≥ 0, at least one > 0,
  /// equal sizes ≥ 2. Throws std::invalid_argument otherwise.
  AccelerationPsd(std::vector<double> frequency, std::vector<double> value);

  /// S(f) [(m/s^2)^2/Hz]: S_k (f/f_k)^{n_k}, n_k = ln(S_{k+1}/S_k)/ln(f_{k+1}/f_k).
  double value(double frequency) const;
  /// ∫ S df over [low, high] ∩ table [(m/s^2)^2], exact for the power-law segments:
  /// ∫_a^b S = S(a)·a·((b/a)^{n+1} − 1)/(n + 1)  (→ S(a)·a·ln(b/a) for n = −1).
  double integral(double low, double high) const;
  /// √∫S df over the whole table [m/s^2] (the "g RMS" of a test specification, in SI).
  double rms() const;

  const std::vector<double>& frequency() const { return frequency_; }
  const std::vector<double>& values() const { return value_; }

 private:
  std::vector<double> frequency_;  ///< [Hz] (n)
  std::vector<double> value_;      ///< [(m/s^2)^2/Hz] (n)
  std::vector<double> exponent_;   ///< n_k of segment k, 0 for a zero segment (n − 1)
};

class BaseExcitation {
 public:
  /// Largest random synthesis grid (samples per period): 2^24, ~0.4 GB of grid (24 B/sample)
  /// and ~0.8 GB peak while synthesising; about 14 min of motion at a 20 kHz grid.
  static constexpr std::size_t max_random_samples = std::size_t{1} << 24;

  /// No base motion (a = v = d = 0).
  static BaseExcitation none();

  /// a(t) = A sin(2πft + φ): `frequency_hz` [Hz] > 0, `amplitude` A [m/s^2], `phase` φ [rad].
  static BaseExcitation sine(double frequency_hz, double amplitude, double phase = 0.0);

  /// Logarithmic sine sweep from `start_hz` to `stop_hz` [Hz] (both > 0) at `octaves_per_minute`
  /// (> 0) with constant amplitude A [m/s^2]. `direction` must agree with the order of start and
  /// stop (up: start < stop). Ends (a = 0) after sweep_duration() = 60·log2(stop/start)/R s.
  /// Requires ε = R ln2/(60·2π·f_min) ≤ 0.01 (see the file comment); throws otherwise.
  static BaseExcitation sweep(double start_hz, double stop_hz, double octaves_per_minute,
                              SweepDirection direction, double amplitude);

  /// Stationary Gaussian random acceleration with the one-sided PSD table
  /// (`psd_frequency_hz` [Hz], `psd_value` [(m/s^2)^2/Hz]), synthesised for a run of
  /// `duration` [s] recorded at `sample_rate` [Hz]; the table must end below sample_rate/2.
  /// Reproducible: the same arguments and seed give bit-identical motion.
  static BaseExcitation random(std::vector<double> psd_frequency_hz, std::vector<double> psd_value,
                               double duration, double sample_rate, std::uint64_t seed);

  /// A measured acceleration record: `time` [s] strictly increasing, `acceleration` [m/s^2],
  /// equal sizes ≥ 2. `label` (e.g. the file name) is used in description().
  static BaseExcitation samples(std::vector<double> time, std::vector<double> acceleration,
                                std::string label = {});

  /// Number of grid samples (one period) random() would synthesise for these inputs; the caller
  /// can compare it with max_random_samples before asking for the excitation.
  static std::size_t random_sample_count(double psd_low_hz, double psd_high_hz, double duration,
                                         double sample_rate);

  /// Motion at time t [s]: the steady motion of the kind, times the start window when
  /// t < fade_in() (a = v = d = 0 at t = 0).
  BaseMotion at(double t) const;

  /// Default start-window length in periods of lowest_frequency() (issue 14: ≥ 3/f_min).
  static constexpr double default_fade_in_periods = 3.0;
  /// A copy whose motion starts at rest: the C² start window of the file comment over
  /// `seconds` (≥ 0; 0 = the steady motion from t = 0). Throws std::invalid_argument otherwise.
  BaseExcitation with_fade_in(double seconds) const;
  /// Start-window length T_w [s] (0 = none).
  double fade_in() const { return fade_in_; }
  /// f_min [Hz], the lowest input frequency: sine f; sweep min(start, stop); random the lowest
  /// frequency where the PSD table is non-zero; samples the frequency that carries the
  /// displacement, rms(v)/(2π rms(d)) of the record; none 0.
  double lowest_frequency() const;
  /// default_fade_in_periods / lowest_frequency() [s] (0 for none).
  double default_fade_in() const;

  ExcitationKind kind() const { return kind_; }
  /// RMS acceleration [m/s^2]: sine/sweep A/√2; random √∫PSD df of the input table; samples the
  /// RMS of the (mean-removed) record; none 0.
  double rms_acceleration() const;
  /// RMS [m/s^2] of what at() produces: random over the grid samples in [0, duration); the
  /// other kinds equal rms_acceleration().
  double realised_rms() const;
  /// Sweep only: 60·log2(f_stop/f_start)/R [s]; 0 for the other kinds.
  double sweep_duration() const;
  /// One line for logs and result files, e.g. "random 20–2000 Hz, 7.9 g RMS, seed 1".
  std::string description() const;

  /// Random only (nullptr otherwise): the input PSD table.
  const AccelerationPsd* psd() const;
  /// Random only: the frame period T_f [s] (one random-phase multisine; frames overlap by half),
  /// and the grid step h [s].
  double random_period() const;
  double random_grid_step() const;

 private:
  struct RandomGrid;
  struct SampledRecord;

  BaseExcitation() = default;
  BaseMotion steady_at(double t) const;
  BaseMotion faded_at(double t) const;
  std::string steady_description() const;
  BaseMotion random_at(double t) const;
  BaseMotion samples_at(double t) const;

  ExcitationKind kind_ = ExcitationKind::none;
  double amplitude_ = 0.0;  ///< A [m/s^2] (sine, sweep)
  double omega_ = 0.0;      ///< ω [rad/s] (sine); ω₀ at the sweep start (sweep)
  double phase_ = 0.0;      ///< φ [rad] (sine)
  double beta_ = 0.0;       ///< β = ω'/ω [1/s] (sweep; < 0 for a down sweep)
  double duration_ = 0.0;   ///< sweep duration [s]
  double octaves_per_minute_ = 0.0;
  double fade_in_ = 0.0;  ///< start-window length T_w [s], 0 = none
  std::shared_ptr<const RandomGrid> random_;
  std::shared_ptr<const SampledRecord> record_;
};

}  // namespace raceway::model
