// Base (shaker) excitation: sine, logarithmic sweep, random from a PSD, measured record.
// The formulas and methods are stated in the header; comments here refer to them.
#include "raceway/model/base_excitation.hpp"

#include <fftw3.h>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <mutex>
#include <numbers>
#include <random>
#include <stdexcept>
#include <type_traits>

#include "raceway/core/fftw_lock.hpp"
#include "raceway/core/units.hpp"

namespace raceway::model {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// Sweep: largest |ε| = |β|/ω_min for which the asymptotic integrals are used (residual ≤ 44ε³).
constexpr double max_sweep_epsilon = 0.01;
// Random: at least this many grid samples per period of the highest PSD frequency.
constexpr double min_samples_per_period = 8.0;
// Random: a frame (one random-phase multisine period) holds at least this many spectral lines
// inside the PSD band, so that each frame is close to Gaussian (central limit theorem).
constexpr double min_lines_in_band = 1000.0;
// Random: consecutive frames are crossfaded over T_c ≥ this many periods of the lowest PSD
// frequency, so that the crossfade terms stay small there: |w'| ≤ (π/2)(15/8)/T_c, and
// 2|w'|/ω_low ≤ 4 % of a, |w'|/ω_low ≤ 2 % of v at f_low (ω_low = 2π f_low, T_c = 24/f_low).
constexpr double crossfade_low_periods = 24.0;
// Random: a frame lasts at least this many crossfades, so that 7/8 of the time one frame alone
// plays: its line amplitudes are deterministic, and only the crossfades (two independent frames
// mixed) add the scatter of a truly random record to the realised PSD.
constexpr double frames_per_crossfade = 8.0;

// Lowest frequency at which the table is non-zero: the start of its first positive segment.
double lowest_positive_frequency(const AccelerationPsd& psd) {
  const auto& f = psd.frequency();
  const auto& v = psd.values();
  for (std::size_t k = 0; k + 1 < f.size(); ++k) {
    if (v[k] > 0.0 && v[k + 1] > 0.0) return f[k];
  }
  return f.front();
}

// Crossfade length C in grid samples of step h for a table whose lowest frequency is f_low.
std::size_t crossfade_samples_for(double f_low, double step) {
  const double samples = std::ceil(crossfade_low_periods / f_low / step - 1e-9);
  if (!(samples < 1e15)) return std::numeric_limits<std::size_t>::max() / 16;
  return std::max<std::size_t>(static_cast<std::size_t>(samples), 2);
}

// Frame length N_f in grid samples (before rounding to a fast FFT size): ≥ 8 crossfades and
// ≥ 1000 lines in the band [f_low, f_high].
std::size_t frame_samples_for(double f_low, double f_high, double step) {
  const double crossfade = static_cast<double>(crossfade_samples_for(f_low, step));
  const double lines = std::ceil(min_lines_in_band / std::max(f_high - f_low, 1e-300) / step);
  const double samples = std::max(frames_per_crossfade * crossfade, lines);
  if (!(samples < 1e15)) return std::numeric_limits<std::size_t>::max();
  return std::max<std::size_t>(static_cast<std::size_t>(samples), 16);
}

// Quintic smoothstep S(x) = x³(10 − 15x + 6x²) on [0, 1] and its first two derivatives: S(0) = 0,
// S(1) = 1, S' = S'' = 0 at both ends (the lowest-order C² ramp).
struct Ramp {
  double value, slope, curvature;
};
Ramp smoothstep(double x) {
  const double x2 = x * x;
  return {x2 * x * (10.0 + x * (-15.0 + 6.0 * x)), 30.0 * x2 * (1.0 - x) * (1.0 - x),
          60.0 * x * (1.0 - x) * (1.0 - 2.0 * x)};
}

// FFTW's planner is not thread-safe (execution is); plan creation and destruction hold the
// program-wide planner lock shared with the signal layer (raceway/core/fftw_lock.hpp).
using raceway::fftw_planner_mutex;

// Smallest even N ≥ n whose only prime factors are 2, 3 and 5 (fast FFT sizes).
std::size_t smooth_even_at_least(std::size_t n) {
  for (std::size_t m = std::max<std::size_t>(n + (n % 2), 2);; m += 2) {
    std::size_t x = m;
    for (std::size_t p : {2, 3, 5}) {
      while (x % p == 0) x /= p;
    }
    if (x == 1) return m;
  }
}

// Random: grid step h = 1/(k·sample_rate), k the smallest integer giving ≥ 8 samples per period
// of `high_hz`; the output samples n/sample_rate are then grid points.
double grid_step_for(double high_hz, double sample_rate) {
  const double k = std::max(1.0, std::ceil(min_samples_per_period * high_hz / sample_rate));
  return 1.0 / (k * sample_rate);
}

std::string format_g(double acceleration) {
  return fmt::format("{:.3g} g", acceleration / units::standard_gravity);
}

// Uniform in [0, 1) from the top 53 bits: the same on every platform (std's distributions are
// implementation-defined, mt19937_64 is not).
double uniform01(std::mt19937_64& generator) {
  return static_cast<double>(generator() >> 11) * 0x1.0p-53;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// AccelerationPsd

AccelerationPsd::AccelerationPsd(std::vector<double> frequency, std::vector<double> value)
    : frequency_(std::move(frequency)), value_(std::move(value)) {
  const size_t n = frequency_.size();
  if (n < 2 || value_.size() != n) {
    throw std::invalid_argument("PSD table: frequency and value need the same length >= 2");
  }
  bool any_positive = false;
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(frequency_[k]) || !(frequency_[k] > 0.0)) {
      throw std::invalid_argument("PSD table: frequencies must be finite and > 0");
    }
    if (k > 0 && !(frequency_[k] > frequency_[k - 1])) {
      throw std::invalid_argument("PSD table: frequencies must be strictly increasing");
    }
    if (!std::isfinite(value_[k]) || value_[k] < 0.0) {
      throw std::invalid_argument("PSD table: values must be finite and >= 0");
    }
    any_positive = any_positive || value_[k] > 0.0;
  }
  if (!any_positive) throw std::invalid_argument("PSD table: all values are zero");
  // Log–log slope per segment: n_k = ln(S_{k+1}/S_k) / ln(f_{k+1}/f_k).
  exponent_.resize(n - 1, 0.0);
  for (size_t k = 0; k + 1 < n; ++k) {
    if (value_[k] > 0.0 && value_[k + 1] > 0.0) {
      exponent_[k] =
          std::log(value_[k + 1] / value_[k]) / std::log(frequency_[k + 1] / frequency_[k]);
    }
  }
}

double AccelerationPsd::value(double f) const {
  if (!(f >= frequency_.front() && f <= frequency_.back())) return 0.0;
  size_t k = static_cast<size_t>(std::upper_bound(frequency_.begin(), frequency_.end(), f) -
                                 frequency_.begin()) -
             1;
  k = std::min(k, frequency_.size() - 2);
  if (value_[k] == 0.0 || value_[k + 1] == 0.0) return 0.0;
  // S = S_k (f/f_k)^{n_k}
  return value_[k] * std::pow(f / frequency_[k], exponent_[k]);
}

double AccelerationPsd::integral(double low, double high) const {
  double total = 0.0;
  for (size_t k = 0; k + 1 < frequency_.size(); ++k) {
    if (value_[k] == 0.0 || value_[k + 1] == 0.0) continue;
    const double a = std::max(low, frequency_[k]);
    const double b = std::min(high, frequency_[k + 1]);
    if (!(b > a)) continue;
    // ∫_a^b S_a (f/a)^n df = S_a·a·((b/a)^{n+1} − 1)/(n + 1), written with expm1 so that
    // n = −1 (−3 dB/octave) is the smooth limit S_a·a·ln(b/a).
    const double log_ratio = std::log(b / a);
    const double x = (exponent_[k] + 1.0) * log_ratio;
    const double factor = std::abs(x) < 1e-12 ? 1.0 : std::expm1(x) / x;
    total += value(a) * a * log_ratio * factor;
  }
  return total;
}

double AccelerationPsd::rms() const {
  return std::sqrt(integral(frequency_.front(), frequency_.back()));
}

// ---------------------------------------------------------------------------------------------
// Grids

struct BaseExcitation::RandomGrid {
  struct Point {
    double displacement, velocity, acceleration;  // d [m], v [m/s], a [m/s^2]
  };
  explicit RandomGrid(AccelerationPsd table) : psd(std::move(table)) {}
  AccelerationPsd psd;
  std::uint64_t seed = 0;
  double duration = 0.0;          // time the grid covers (the run plus one crossfade) [s]
  double sample_rate = 0.0;       // run output rate [Hz]
  std::size_t count = 0;          // grid intervals M: points cover [0, M h]
  std::size_t frame_samples = 0;  // N_f grid samples per frame (one multisine period)
  double step = 0.0;              // h [s]
  double inv_step = 0.0;          // 1/h [1/s]
  double frame_period = 0.0;      // T_f = N_f h [s]
  double realised_rms = 0.0;
  std::vector<Point> points;  // (M + 1)
};

struct BaseExcitation::SampledRecord {
  // Segment i on [t_i, t_{i+1}]: a = c0 + c1 τ + c2 τ² + c3 τ³ (τ = t − t_i, mean removed),
  // v = v_i + ∫a, d = d_i + ∫v.
  struct Segment {
    double time, c0, c1, c2, c3, velocity, displacement;
  };
  std::vector<double> time;       // sample times [s] (n)
  std::vector<Segment> segments;  // (n − 1)
  bool uniform = false;           // constant spacing: direct index instead of binary search
  double step = 0.0;              // spacing when uniform [s]
  double inv_step = 0.0;
  double rms = 0.0;                     // RMS of the mean-removed record [m/s^2]
  double removed_mean = 0.0;            // mean acceleration removed [m/s^2]
  double displacement_frequency = 0.0;  // rms(v)/(2π rms(d)) over the samples [Hz]
  std::string label;
};

// ---------------------------------------------------------------------------------------------
// Factories

BaseExcitation BaseExcitation::none() {
  return BaseExcitation();
}

BaseExcitation BaseExcitation::sine(double frequency_hz, double amplitude, double phase) {
  if (!std::isfinite(frequency_hz) || !(frequency_hz > 0.0)) {
    throw std::invalid_argument("BaseExcitation::sine: frequency must be > 0");
  }
  if (!std::isfinite(amplitude) || !std::isfinite(phase)) {
    throw std::invalid_argument("BaseExcitation::sine: amplitude and phase must be finite");
  }
  BaseExcitation e;
  e.kind_ = ExcitationKind::sine;
  e.amplitude_ = amplitude;
  e.omega_ = two_pi * frequency_hz;
  e.phase_ = phase;
  return e;
}

BaseExcitation BaseExcitation::sweep(double start_hz, double stop_hz, double octaves_per_minute,
                                     SweepDirection direction, double amplitude) {
  if (!std::isfinite(start_hz) || !std::isfinite(stop_hz) || !(start_hz > 0.0) ||
      !(stop_hz > 0.0)) {
    throw std::invalid_argument("BaseExcitation::sweep: frequencies must be > 0");
  }
  if (start_hz == stop_hz) {
    throw std::invalid_argument("BaseExcitation::sweep: start and stop frequency are equal");
  }
  if (!std::isfinite(octaves_per_minute) || !(octaves_per_minute > 0.0)) {
    throw std::invalid_argument("BaseExcitation::sweep: rate must be > 0 octave/min");
  }
  if ((direction == SweepDirection::up) != (stop_hz > start_hz)) {
    throw std::invalid_argument(
        "BaseExcitation::sweep: direction disagrees with start/stop (up needs start < stop)");
  }
  if (!std::isfinite(amplitude)) {
    throw std::invalid_argument("BaseExcitation::sweep: amplitude must be finite");
  }
  // β = ±R ln2/60 [1/s]: f(t) = f₀ e^{βt} doubles every 60/R s.
  const double beta_magnitude = octaves_per_minute * std::numbers::ln2 / 60.0;
  const double epsilon = beta_magnitude / (two_pi * std::min(start_hz, stop_hz));
  if (epsilon > max_sweep_epsilon) {
    throw std::invalid_argument(
        fmt::format("BaseExcitation::sweep: too fast for the lowest frequency (ε = {:.3g} > {})",
                    epsilon, max_sweep_epsilon));
  }
  BaseExcitation e;
  e.kind_ = ExcitationKind::sweep;
  e.amplitude_ = amplitude;
  e.omega_ = two_pi * start_hz;
  e.beta_ = direction == SweepDirection::up ? beta_magnitude : -beta_magnitude;
  e.octaves_per_minute_ = octaves_per_minute;
  // T = 60·log2(stop/start)/R
  e.duration_ = 60.0 * std::abs(std::log2(stop_hz / start_hz)) / octaves_per_minute;
  return e;
}

std::size_t BaseExcitation::random_sample_count(double psd_low_hz, double psd_high_hz,
                                                double duration, double sample_rate) {
  const double step = grid_step_for(psd_high_hz, sample_rate);
  const std::size_t frame = frame_samples_for(psd_low_hz, psd_high_hz, step);
  if (frame > max_random_samples) return frame;
  // The grid covers [0, duration + one crossfade], plus the frame being synthesised.
  const double samples = std::ceil(duration / step - 1e-9) +
                         static_cast<double>(crossfade_samples_for(psd_low_hz, step));
  if (!(samples < 1e15)) return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(samples) + smooth_even_at_least(frame);
}

BaseExcitation BaseExcitation::random(std::vector<double> psd_frequency_hz,
                                      std::vector<double> psd_value, double duration,
                                      double sample_rate, std::uint64_t seed) {
  AccelerationPsd psd(std::move(psd_frequency_hz), std::move(psd_value));
  if (!std::isfinite(duration) || !(duration > 0.0)) {
    throw std::invalid_argument("BaseExcitation::random: duration must be > 0");
  }
  if (!std::isfinite(sample_rate) || !(sample_rate > 0.0)) {
    throw std::invalid_argument("BaseExcitation::random: sample_rate must be > 0");
  }
  const double low = lowest_positive_frequency(psd);
  const double high = psd.frequency().back();
  if (!(high < 0.5 * sample_rate)) {
    throw std::invalid_argument(fmt::format(
        "BaseExcitation::random: the PSD extends to {} Hz, not below the Nyquist frequency {} Hz "
        "of sample_rate {} Hz",
        high, 0.5 * sample_rate, sample_rate));
  }
  const std::size_t needed = random_sample_count(low, high, duration, sample_rate);
  if (needed > max_random_samples) {
    throw std::invalid_argument(
        fmt::format("BaseExcitation::random: {} grid samples needed, more than the limit {}",
                    needed, max_random_samples));
  }

  auto grid = std::make_shared<RandomGrid>(std::move(psd));
  grid->seed = seed;
  grid->sample_rate = sample_rate;
  grid->step = grid_step_for(high, sample_rate);
  grid->inv_step = 1.0 / grid->step;
  // Frame: N_f samples (even, 2-3-5 smooth for the FFT), crossfade C samples, a new frame every
  // L = N_f − C samples. Nothing here depends on the duration, so a longer run only appends
  // frames (issue 14 item 2).
  const std::size_t frame = smooth_even_at_least(frame_samples_for(low, high, grid->step));
  const std::size_t crossfade = crossfade_samples_for(low, grid->step);
  const std::size_t hop = frame - crossfade;
  grid->frame_samples = frame;
  grid->frame_period = static_cast<double>(frame) * grid->step;
  // Grid over [0, duration + C]: the integrator may evaluate a little past the end.
  const std::size_t count =
      static_cast<std::size_t>(std::ceil(duration * grid->inv_step - 1e-9)) + crossfade;
  grid->count = count;
  grid->duration = static_cast<double>(count) * grid->step;
  grid->points.assign(count + 1, {0.0, 0.0, 0.0});

  // Time-domain randomisation (overlap-add of independent random-phase frames, as digital
  // shaker controllers synthesise random drives; Smallwood & Paez 1993). Frame k is a periodic
  // multisine p_k of period T_f with lines f_j = j/T_f, j = 1 … N_f/2 − 1, amplitudes
  // √(2 S(f_j) Δf) and phases θ_jk from mt19937_64 seeded by (seed, k). It plays on
  // [kL − C, (k+1)L] (one period, N_f = L + C samples) with the weight w_k rising as
  // sin(π/2·S(x)) over its first C samples, 1 in between, and falling as cos(π/2·S(x)) over its
  // last C, where frame k+1 rises (S the quintic smoothstep, x the position in the crossfade).
  // sin² + cos² = 1: the variance, and the PSD, are those of one frame at every t; w is C² with
  // w' = w'' = 0 at the crossfade ends, so the sum is C².
  // The displacement is the primary signal, d = Σ w_k d_k, and v, a are its exact derivatives:
  //   v = Σ (w_k v_k + w_k' d_k),   a = Σ (w_k a_k + 2 w_k' v_k + w_k'' d_k),
  // with d_k, v_k, a_k the exact integrals of frame k (its spectrum divided by −ω² and iω).
  // d has no line below the table's lowest frequency: an ideal high-pass on the synthesised
  // displacement, so the table stays near its mean for any duration (no drift).
  const std::size_t half = frame / 2;
  const double line_spacing = 1.0 / grid->frame_period;
  std::vector<std::complex<double>> lines(half + 1, {0.0, 0.0});
  std::vector<double> amplitude(half + 1, 0.0);
  for (std::size_t j = 1; j < half; ++j) {
    const double sj = grid->psd.value(static_cast<double>(j) * line_spacing);
    amplitude[j] = sj > 0.0 ? std::sqrt(0.5 * sj * line_spacing) : 0.0;
  }

  // RAII for the FFTW buffers and plan, so that nothing leaks if an allocation throws.
  const std::unique_ptr<double, decltype(&fftw_free)> out(fftw_alloc_real(frame), &fftw_free);
  const std::unique_ptr<fftw_complex, decltype(&fftw_free)> spectrum(fftw_alloc_complex(half + 1),
                                                                     &fftw_free);
  if (out == nullptr || spectrum == nullptr) throw std::bad_alloc();
  const auto destroy_plan = [](fftw_plan plan) {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    fftw_destroy_plan(plan);
  };
  std::unique_ptr<std::remove_pointer_t<fftw_plan>, decltype(destroy_plan)> plan(nullptr,
                                                                                 destroy_plan);
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    plan.reset(
        fftw_plan_dft_c2r_1d(static_cast<int>(frame), spectrum.get(), out.get(), FFTW_ESTIMATE));
  }
  if (plan == nullptr) throw std::runtime_error("BaseExcitation::random: FFTW planning failed");

  std::vector<RandomGrid::Point> framed(frame);  // d_k, v_k, a_k of one frame
  const double inv_crossfade_time = 1.0 / (static_cast<double>(crossfade) * grid->step);
  const double quarter_turn = 0.5 * std::numbers::pi;
  const std::size_t frames = count / hop + 1;
  for (std::size_t k = 0; k < frames; ++k) {
    // Phases of frame k: a generator of its own, seeded by (seed, k) through seed_seq (whose
    // algorithm is fixed by the standard), drawn for every line in order.
    std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                           static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k >> 32)};
    std::mt19937_64 generator(sequence);
    for (std::size_t j = 1; j < half; ++j) {
      const double theta = two_pi * uniform01(generator);
      lines[j] = std::polar(amplitude[j], theta);
    }
    // Three inverse transforms: a from X, v from X/(iω), d from −X/ω² (exact integrals). X_j =
    // ½√(2SΔf)e^{iθ}, so the unnormalised c2r gives Σ_j √(2SΔf) cos(2πf_j t + θ_j).
    for (int quantity = 0; quantity < 3; ++quantity) {
      for (std::size_t j = 0; j <= half; ++j) {
        const double omega = two_pi * static_cast<double>(j) * line_spacing;
        std::complex<double> x = lines[j];
        if (j > 0 && quantity == 1) x /= std::complex<double>(0.0, omega);
        if (j > 0 && quantity == 2) x /= -(omega * omega);
        spectrum.get()[j][0] = x.real();
        spectrum.get()[j][1] = x.imag();
      }
      fftw_execute(plan.get());  // c2r overwrites `spectrum`; it is refilled for each quantity
      for (std::size_t i = 0; i < frame; ++i) {
        auto& p = framed[i];
        (quantity == 0   ? p.acceleration
         : quantity == 1 ? p.velocity
                         : p.displacement) = out.get()[i];
      }
    }
    // Add w_k p_k over the frame's span [kL − C, (k+1)L) ∩ [0, M] (frame 0 rises before t = 0).
    const std::size_t begin = k == 0 ? 0 : k * hop - crossfade;
    const std::size_t end = std::min(count + 1, (k + 1) * hop);
    for (std::size_t i = begin; i < end; ++i) {
      double w = 1.0, dw = 0.0, ddw = 0.0;
      const bool rising = k > 0 && i < k * hop;
      const bool falling = i >= (k + 1) * hop - crossfade;
      if (rising || falling) {
        const std::size_t start = rising ? k * hop - crossfade : (k + 1) * hop - crossfade;
        const Ramp r = smoothstep(static_cast<double>(i - start) / static_cast<double>(crossfade));
        // φ = (π/2) S(x), x = (t − t_start)/T_c; w = sin φ (rising) or cos φ (falling).
        const double phi = quarter_turn * r.value;
        const double dphi = quarter_turn * r.slope * inv_crossfade_time;
        const double ddphi = quarter_turn * r.curvature * inv_crossfade_time * inv_crossfade_time;
        const double sp = std::sin(phi), cp = std::cos(phi);
        if (rising) {
          w = sp;
          dw = cp * dphi;
          ddw = -sp * dphi * dphi + cp * ddphi;
        } else {
          w = cp;
          dw = -sp * dphi;
          ddw = -cp * dphi * dphi - sp * ddphi;
        }
      }
      const auto& f = framed[i % frame];
      auto& p = grid->points[i];
      p.displacement += w * f.displacement;
      p.velocity += w * f.velocity + dw * f.displacement;
      p.acceleration += w * f.acceleration + 2.0 * dw * f.velocity + ddw * f.displacement;
    }
  }

  // Realised RMS over the grid samples the run covers, [0, duration).
  const std::size_t covered =
      std::min(count, static_cast<std::size_t>(std::ceil(duration * grid->inv_step - 1e-9)));
  double sum_squares = 0.0;
  for (std::size_t i = 0; i < covered; ++i) {
    sum_squares += grid->points[i].acceleration * grid->points[i].acceleration;
  }
  grid->realised_rms =
      std::sqrt(sum_squares / static_cast<double>(std::max<std::size_t>(covered, 1)));

  BaseExcitation e;
  e.kind_ = ExcitationKind::random;
  e.random_ = std::move(grid);
  return e;
}

BaseExcitation BaseExcitation::samples(std::vector<double> time, std::vector<double> acceleration,
                                       std::string label) {
  const size_t n = time.size();
  if (n < 2 || acceleration.size() != n) {
    throw std::invalid_argument(
        "BaseExcitation::samples: time and acceleration need the same "
        "length >= 2");
  }
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(time[i]) || !std::isfinite(acceleration[i])) {
      throw std::invalid_argument("BaseExcitation::samples: values must be finite");
    }
    if (i > 0 && !(time[i] > time[i - 1])) {
      throw std::invalid_argument("BaseExcitation::samples: time must be strictly increasing");
    }
  }
  auto record = std::make_shared<SampledRecord>();
  record->label = std::move(label);

  // Slopes m_i of the C¹ cubic Hermite: the derivative of the parabola through three samples,
  // m_i = (h_{i−1} δ_i + h_i δ_{i−1})/(h_{i−1} + h_i), δ_i = (a_{i+1} − a_i)/h_i; one-sided
  // three-point formula at the ends (Catmull–Rom on a uniform grid; exact for quadratics).
  std::vector<double> h(n - 1), delta(n - 1), slope(n);
  for (size_t i = 0; i + 1 < n; ++i) {
    h[i] = time[i + 1] - time[i];
    delta[i] = (acceleration[i + 1] - acceleration[i]) / h[i];
  }
  if (n == 2) {
    slope[0] = slope[1] = delta[0];
  } else {
    for (size_t i = 1; i + 1 < n; ++i) {
      slope[i] = (h[i - 1] * delta[i] + h[i] * delta[i - 1]) / (h[i - 1] + h[i]);
    }
    slope[0] = ((2.0 * h[0] + h[1]) * delta[0] - h[0] * delta[1]) / (h[0] + h[1]);
    const size_t m = n - 2;  // last segment
    slope[n - 1] = ((2.0 * h[m] + h[m - 1]) * delta[m] - h[m] * delta[m - 1]) / (h[m] + h[m - 1]);
  }

  // Hermite cubic per segment: a = a_i + m_i τ + c2 τ² + c3 τ³,
  // c2 = (3δ − 2m_i − m_{i+1})/h, c3 = (m_i + m_{i+1} − 2δ)/h².
  auto& segments = record->segments;
  segments.resize(n - 1);
  double integral_a = 0.0;
  for (size_t i = 0; i + 1 < n; ++i) {
    auto& s = segments[i];
    s.time = time[i];
    s.c0 = acceleration[i];
    s.c1 = slope[i];
    s.c2 = (3.0 * delta[i] - 2.0 * slope[i] - slope[i + 1]) / h[i];
    s.c3 = (slope[i] + slope[i + 1] - 2.0 * delta[i]) / (h[i] * h[i]);
    // ∫_0^h a dτ = c0 h + c1 h²/2 + c2 h³/3 + c3 h⁴/4
    integral_a += h[i] * (s.c0 + h[i] * (s.c1 / 2.0 + h[i] * (s.c2 / 3.0 + h[i] * s.c3 / 4.0)));
  }
  const double length = time.back() - time.front();
  record->removed_mean = integral_a / length;

  // Remove the mean of a; integrate v from 0, then shift v to zero mean; integrate d from 0,
  // then shift d to zero mean. The per-segment integrals are exact for the polynomials.
  double integral_v = 0.0;
  double velocity = 0.0;
  for (size_t i = 0; i + 1 < n; ++i) {
    auto& s = segments[i];
    s.c0 -= record->removed_mean;
    s.velocity = velocity;
    const double hi = h[i];
    // ∫_0^h v dτ = v_i h + c0 h²/2 + c1 h³/6 + c2 h⁴/12 + c3 h⁵/20
    integral_v +=
        hi *
        (velocity + hi * (s.c0 / 2.0 + hi * (s.c1 / 6.0 + hi * (s.c2 / 12.0 + hi * s.c3 / 20.0))));
    velocity += hi * (s.c0 + hi * (s.c1 / 2.0 + hi * (s.c2 / 3.0 + hi * s.c3 / 4.0)));
  }
  const double mean_v = integral_v / length;
  double integral_d = 0.0;
  double displacement = 0.0;
  double sum_squares = 0.0;
  for (size_t i = 0; i + 1 < n; ++i) {
    auto& s = segments[i];
    s.velocity -= mean_v;
    s.displacement = displacement;
    const double hi = h[i];
    const double v = s.velocity;
    // ∫_0^h d dτ = d_i h + v_i h²/2 + c0 h³/6 + c1 h⁴/24 + c2 h⁵/60 + c3 h⁶/120
    integral_d +=
        hi * (displacement +
              hi * (v / 2.0 + hi * (s.c0 / 6.0 +
                                    hi * (s.c1 / 24.0 + hi * (s.c2 / 60.0 + hi * s.c3 / 120.0)))));
    displacement +=
        hi * (v + hi * (s.c0 / 2.0 + hi * (s.c1 / 6.0 + hi * (s.c2 / 12.0 + hi * s.c3 / 20.0))));
    // RMS of the record: exact ∫a² would need the square of the cubic; the trapezoid rule on
    // the sample values is what a user computes from the file.
    const double a0 = acceleration[i] - record->removed_mean;
    const double a1 = acceleration[i + 1] - record->removed_mean;
    sum_squares += 0.5 * hi * (a0 * a0 + a1 * a1);
  }
  const double mean_d = integral_d / length;
  for (auto& s : segments) s.displacement -= mean_d;
  record->rms = std::sqrt(sum_squares / length);
  // Frequency that carries the displacement, f_d = rms(v)/(2π rms(d)) (trapezoid on the sample
  // values): exactly f for a sine record; for a flat 20–2000 Hz acceleration PSD it is
  // √(∫f⁻² df/∫f⁻⁴ df) = 34.5 Hz. It stands for the record's lowest frequency in the default
  // fade-in (a record has no table to read f_min from).
  {
    double v2 = 0.0, d2 = 0.0;
    for (size_t i = 0; i + 1 < n; ++i) {
      const double hi = h[i];
      const auto& s0 = segments[i];
      // End values of segment i: the start values of i + 1, or the integrals for the last.
      const double v1 =
          i + 2 < n ? segments[i + 1].velocity
                    : s0.velocity +
                          hi * (s0.c0 + hi * (s0.c1 / 2.0 + hi * (s0.c2 / 3.0 + hi * s0.c3 / 4.0)));
      const double d1 =
          i + 2 < n
              ? segments[i + 1].displacement
              : s0.displacement +
                    hi * (s0.velocity +
                          hi * (s0.c0 / 2.0 +
                                hi * (s0.c1 / 6.0 + hi * (s0.c2 / 12.0 + hi * s0.c3 / 20.0))));
      v2 += 0.5 * hi * (s0.velocity * s0.velocity + v1 * v1);
      d2 += 0.5 * hi * (s0.displacement * s0.displacement + d1 * d1);
    }
    record->displacement_frequency = d2 > 0.0 ? std::sqrt(v2 / d2) / two_pi : 0.0;
  }

  // Uniform spacing (within 1e-6 of a step at every sample): direct index in at().
  const double step = length / static_cast<double>(n - 1);
  bool uniform = true;
  for (size_t i = 0; i < n && uniform; ++i) {
    uniform = std::abs(time[i] - (time.front() + static_cast<double>(i) * step)) <= 1e-6 * step;
  }
  record->uniform = uniform;
  record->step = step;
  record->inv_step = 1.0 / step;
  record->time = std::move(time);

  BaseExcitation e;
  e.kind_ = ExcitationKind::samples;
  e.record_ = std::move(record);
  return e;
}

// ---------------------------------------------------------------------------------------------
// Evaluation (hot path)

BaseMotion BaseExcitation::at(double t) const {
  if (fade_in_ > 0.0 && t < fade_in_) return faded_at(t);
  return steady_at(t);
}

BaseMotion BaseExcitation::faded_at(double t) const {
  // Start window on the displacement (see the header): d_w = w d, v_w = w v + w' d,
  // a_w = w a + 2 w' v + w'' d with w = S(t/T_w), the quintic smoothstep; w = w' = w'' = 0 at
  // t = 0, so the table starts at rest, and w = 1, w' = w'' = 0 at T_w, so it joins the steady
  // motion with d, v, a continuous (C² displacement).
  if (!(t > 0.0)) return {0.0, 0.0, 0.0};
  const BaseMotion m = steady_at(t);
  const double inverse = 1.0 / fade_in_;
  const Ramp r = smoothstep(t * inverse);
  const double w = r.value, dw = r.slope * inverse, ddw = r.curvature * inverse * inverse;
  return {w * m.acceleration + 2.0 * dw * m.velocity + ddw * m.displacement,
          w * m.velocity + dw * m.displacement, w * m.displacement};
}

BaseMotion BaseExcitation::steady_at(double t) const {
  switch (kind_) {
    case ExcitationKind::none: return {0.0, 0.0, 0.0};
    case ExcitationKind::sine: {
      // a = A sin(ωt + φ), v = −A/ω cos(ωt + φ), d = −A/ω² sin(ωt + φ)
      const double angle = omega_ * t + phase_;
      const double s = std::sin(angle);
      const double c = std::cos(angle);
      const double v_amplitude = amplitude_ / omega_;
      return {amplitude_ * s, -v_amplitude * c, -v_amplitude / omega_ * s};
    }
    case ExcitationKind::sweep: {
      if (!(t >= 0.0 && t <= duration_)) return {0.0, 0.0, 0.0};
      // ω = ω₀ e^{βt}, φ = (ω₀/β)(e^{βt} − 1), ε = β/ω; v, d from the header's series.
      const double omega = omega_ * std::exp(beta_ * t);
      const double phase = omega_ / beta_ * std::expm1(beta_ * t);
      const double s = std::sin(phase);
      const double c = std::cos(phase);
      const double epsilon = beta_ / omega;
      const double e2 = epsilon * epsilon;
      const double v_amplitude = amplitude_ / omega;
      return {amplitude_ * s, v_amplitude * (-(1.0 - 2.0 * e2) * c - epsilon * s),
              v_amplitude / omega * (-(1.0 - 11.0 * e2) * s + 3.0 * epsilon * c)};
    }
    case ExcitationKind::random: return random_at(t);
    case ExcitationKind::samples: return samples_at(t);
  }
  return {0.0, 0.0, 0.0};
}

BaseMotion BaseExcitation::random_at(double t) const {
  const RandomGrid& g = *random_;
  // Grid interval i and local coordinate s ∈ [0, 1]; the motion starts at t = 0 (before it the
  // table rests) and is held at the grid's end (one crossfade past the run).
  if (!(t >= 0.0)) return {0.0, 0.0, 0.0};
  const double u = std::min(t * g.inv_step, static_cast<double>(g.count));
  const std::size_t i = std::min(static_cast<std::size_t>(u), g.count - 1);
  const double s = u - static_cast<double>(i);
  const auto& p0 = g.points[i];
  const auto& p1 = g.points[i + 1];
  // Quintic Hermite d(s) = d0 + h v0 s + ½h² a0 s² + c3 s³ + c4 s⁴ + c5 s⁵ matching d, v, a at
  // s = 0 and 1: with D = d1 − d0 − h v0 − ½h² a0, V = h(v1 − v0) − h² a0, W = h²(a1 − a0),
  // c3 = 10D − 4V + W/2, c4 = −15D + 7V − W, c5 = 6D − 3V + W/2. v = d_s/h, a = d_ss/h².
  const double h = g.step;
  const double hv0 = h * p0.velocity;
  const double h2a0 = h * h * p0.acceleration;
  const double big_d = p1.displacement - p0.displacement - hv0 - 0.5 * h2a0;
  const double big_v = h * p1.velocity - hv0 - h2a0;
  const double big_w = h * h * p1.acceleration - h2a0;
  const double c3 = 10.0 * big_d - 4.0 * big_v + 0.5 * big_w;
  const double c4 = -15.0 * big_d + 7.0 * big_v - big_w;
  const double c5 = 6.0 * big_d - 3.0 * big_v + 0.5 * big_w;
  const double d = p0.displacement + s * (hv0 + s * (0.5 * h2a0 + s * (c3 + s * (c4 + s * c5))));
  const double d_s = hv0 + s * (h2a0 + s * (3.0 * c3 + s * (4.0 * c4 + s * 5.0 * c5)));
  const double d_ss = h2a0 + s * (6.0 * c3 + s * (12.0 * c4 + s * 20.0 * c5));
  return {d_ss * g.inv_step * g.inv_step, d_s * g.inv_step, d};
}

BaseMotion BaseExcitation::samples_at(double t) const {
  const SampledRecord& r = *record_;
  if (!(t >= r.time.front() && t <= r.time.back())) return {0.0, 0.0, 0.0};
  std::size_t i = 0;
  if (r.uniform) {
    i = static_cast<std::size_t>((t - r.time.front()) * r.inv_step);
  } else {
    i = static_cast<std::size_t>(std::upper_bound(r.time.begin(), r.time.end(), t) -
                                 r.time.begin()) -
        1;
  }
  i = std::min(i, r.segments.size() - 1);
  const auto& s = r.segments[i];
  const double tau = t - s.time;
  constexpr double third = 1.0 / 3.0;
  constexpr double twelfth = 1.0 / 12.0;
  constexpr double sixth = 1.0 / 6.0;
  const double a = s.c0 + tau * (s.c1 + tau * (s.c2 + tau * s.c3));
  const double v =
      s.velocity + tau * (s.c0 + tau * (0.5 * s.c1 + tau * (third * s.c2 + tau * 0.25 * s.c3)));
  const double d =
      s.displacement +
      tau * (s.velocity + tau * (0.5 * s.c0 + tau * (sixth * s.c1 +
                                                     tau * (twelfth * s.c2 + tau * 0.05 * s.c3))));
  return {a, v, d};
}

// ---------------------------------------------------------------------------------------------
// Summary

double BaseExcitation::rms_acceleration() const {
  switch (kind_) {
    case ExcitationKind::none: return 0.0;
    case ExcitationKind::sine:
    case ExcitationKind::sweep: return std::abs(amplitude_) / std::numbers::sqrt2;
    case ExcitationKind::random: return random_->psd.rms();
    case ExcitationKind::samples: return record_->rms;
  }
  return 0.0;
}

double BaseExcitation::realised_rms() const {
  return kind_ == ExcitationKind::random ? random_->realised_rms : rms_acceleration();
}

double BaseExcitation::sweep_duration() const {
  return kind_ == ExcitationKind::sweep ? duration_ : 0.0;
}

const AccelerationPsd* BaseExcitation::psd() const {
  return kind_ == ExcitationKind::random ? &random_->psd : nullptr;
}

double BaseExcitation::random_period() const {
  return kind_ == ExcitationKind::random ? random_->frame_period : 0.0;
}

double BaseExcitation::random_grid_step() const {
  return kind_ == ExcitationKind::random ? random_->step : 0.0;
}

std::string BaseExcitation::description() const {
  std::string text = steady_description();
  if (fade_in_ > 0.0) text += fmt::format(", fade-in {:.6g} s", fade_in_);
  return text;
}

BaseExcitation BaseExcitation::with_fade_in(double seconds) const {
  if (!std::isfinite(seconds) || seconds < 0.0) {
    throw std::invalid_argument("BaseExcitation::with_fade_in: the fade-in must be >= 0 s");
  }
  BaseExcitation e = *this;
  e.fade_in_ = kind_ == ExcitationKind::none ? 0.0 : seconds;
  return e;
}

double BaseExcitation::lowest_frequency() const {
  switch (kind_) {
    case ExcitationKind::none: return 0.0;
    case ExcitationKind::sine: return omega_ / two_pi;
    case ExcitationKind::sweep: {
      const double start = omega_ / two_pi;
      return std::min(start, start * std::exp(beta_ * duration_));
    }
    case ExcitationKind::random: return lowest_positive_frequency(random_->psd);
    case ExcitationKind::samples: return record_->displacement_frequency;
  }
  return 0.0;
}

double BaseExcitation::default_fade_in() const {
  const double f = lowest_frequency();
  return f > 0.0 ? default_fade_in_periods / f : 0.0;
}

std::string BaseExcitation::steady_description() const {
  switch (kind_) {
    case ExcitationKind::none: return "none";
    case ExcitationKind::sine:
      return fmt::format("sine {:.6g} Hz, {} amplitude, phase {:.6g} rad", omega_ / two_pi,
                         format_g(amplitude_), phase_);
    case ExcitationKind::sweep: {
      const double start = omega_ / two_pi;
      const double stop = start * std::exp(beta_ * duration_);
      return fmt::format("sweep {} {:.6g}–{:.6g} Hz at {:.6g} octave/min ({:.6g} s), {} amplitude",
                         beta_ > 0.0 ? "up" : "down", start, stop, octaves_per_minute_, duration_,
                         format_g(amplitude_));
    }
    case ExcitationKind::random:
      return fmt::format("random {:.6g}–{:.6g} Hz, {} RMS, seed {}",
                         random_->psd.frequency().front(), random_->psd.frequency().back(),
                         format_g(random_->psd.rms()), random_->seed);
    case ExcitationKind::samples: {
      const SampledRecord& r = *record_;
      return fmt::format("samples{}{}: {} points, {:.6g}–{:.6g} s, {} RMS (mean {} removed)",
                         r.label.empty() ? "" : " from ", r.label, r.time.size(), r.time.front(),
                         r.time.back(), format_g(r.rms), format_g(r.removed_mean));
    }
  }
  return "none";
}

}  // namespace raceway::model
