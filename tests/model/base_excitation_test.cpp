// Base excitation: consistency of a, v, d for every kind, the sweep law, and the statistics of
// the random synthesis (RMS, PSD, Gaussian tails, reproducibility).
#include "raceway/model/base_excitation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "support/constants.hpp"

namespace raceway::model {
namespace {

using ::raceway::test::constants::kPi;
constexpr double kG = 9.80665;

// Central differences of d and v, compared with v and a; `scale_v`, `scale_a` are the
// amplitudes the errors are relative to. Step h: truncation (ωh)²/6 and rounding ε/(ωh) both
// stay below 1e-7 for ωh ≈ 1e-3.
void expect_consistent(const BaseExcitation& e, double t, double h, double scale_v, double scale_a,
                       double tolerance = 1e-6) {
  const BaseMotion m = e.at(t);
  const BaseMotion plus = e.at(t + h);
  const BaseMotion minus = e.at(t - h);
  EXPECT_NEAR((plus.displacement - minus.displacement) / (2.0 * h), m.velocity, tolerance * scale_v)
      << "d' = v at t = " << t;
  EXPECT_NEAR((plus.velocity - minus.velocity) / (2.0 * h), m.acceleration, tolerance * scale_a)
      << "v' = a at t = " << t;
}

// ----- sine ----------------------------------------------------------------------------------

TEST(BaseExcitation, SineIntegralsAreExactAndZeroMean) {
  const double f = 120.0;
  const double amplitude = 2.0 * kG;
  const double omega = 2.0 * kPi * f;
  const BaseExcitation e = BaseExcitation::sine(f, amplitude, 0.3);
  for (int i = 0; i < 50; ++i) {
    const double t = 0.0137 * i;
    expect_consistent(e, t, 1e-3 / omega, amplitude / omega, amplitude);
    EXPECT_NEAR(e.at(t).acceleration, amplitude * std::sin(omega * t + 0.3), 1e-12 * amplitude);
  }
  // Mean over whole periods (rectangle rule on a periodic function is exact to rounding).
  const int per_period = 64;
  const int periods = 10;
  double mean_v = 0.0;
  double mean_d = 0.0;
  for (int i = 0; i < per_period * periods; ++i) {
    const BaseMotion m = e.at(i / (per_period * f));
    mean_v += m.velocity;
    mean_d += m.displacement;
  }
  mean_v /= per_period * periods;
  mean_d /= per_period * periods;
  EXPECT_NEAR(mean_v, 0.0, 1e-12 * amplitude / omega);
  EXPECT_NEAR(mean_d, 0.0, 1e-12 * amplitude / (omega * omega));
  EXPECT_DOUBLE_EQ(e.rms_acceleration(), amplitude / std::sqrt(2.0));
  EXPECT_EQ(e.sweep_duration(), 0.0);
  EXPECT_EQ(e.description(), "sine 120 Hz, 2 g amplitude, phase 0.3 rad");
}

TEST(BaseExcitation, NoneIsRest) {
  const BaseExcitation e = BaseExcitation::none();
  const BaseMotion m = e.at(1.0);
  EXPECT_EQ(m.acceleration, 0.0);
  EXPECT_EQ(m.velocity, 0.0);
  EXPECT_EQ(m.displacement, 0.0);
  EXPECT_EQ(e.rms_acceleration(), 0.0);
  EXPECT_EQ(e.description(), "none");
}

// ----- sweep ---------------------------------------------------------------------------------

// A zero crossing of a(t) in [low, high] (a changes sign there) by bisection.
double zero_crossing(const BaseExcitation& e, double low, double high) {
  double a_low = e.at(low).acceleration;
  for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
    const double mid = 0.5 * (low + high);
    const double a_mid = e.at(mid).acceleration;
    if ((a_mid < 0.0) == (a_low < 0.0)) {
      low = mid;
      a_low = a_mid;
    } else {
      high = mid;
    }
  }
  return 0.5 * (low + high);
}

// Mean frequency over 10 periods of a(t) starting at the first zero crossing after t, and the
// centre of that window: crossings are at φ = kπ, so 20 half-periods span exactly 10 cycles.
struct LocalFrequency {
  double frequency;  // [Hz]
  double centre;     // [s]
};
LocalFrequency local_frequency(const BaseExcitation& e, double t, double step) {
  std::vector<double> crossings;
  double previous = e.at(t).acceleration;
  for (double s = t + step; crossings.size() < 21; s += step) {
    const double current = e.at(s).acceleration;
    if ((current < 0.0) != (previous < 0.0)) crossings.push_back(zero_crossing(e, s - step, s));
    previous = current;
  }
  return {10.0 / (crossings.back() - crossings.front()),
          0.5 * (crossings.back() + crossings.front())};
}

TEST(BaseExcitation, SweepFrequencyDoublesEveryOctavePeriod) {
  const double rate = 2.0;  // octave/min, the ESA 20 Hz–2 kHz sweeps
  const BaseExcitation up = BaseExcitation::sweep(20.0, 2000.0, rate, SweepDirection::up, kG);
  EXPECT_NEAR(up.sweep_duration(), 60.0 * std::log2(100.0) / rate, 1e-12 * 200.0);
  const double octave = 60.0 / rate;  // 30 s
  for (double t : {5.0, 50.0, 120.0}) {
    const LocalFrequency first = local_frequency(up, t, 1e-4);
    const LocalFrequency second = local_frequency(up, t + octave, 1e-5);
    // One octave later the frequency has doubled: the rate measured from the zero crossings,
    // 60·log2(f₂/f₁)/(t₂ − t₁), equals R. The window mean stands for the frequency at the
    // window centre to (βτ)²/24 < 5e-6, hence the 1e-4 tolerance.
    const double measured_rate =
        60.0 * std::log2(second.frequency / first.frequency) / (second.centre - first.centre);
    EXPECT_NEAR(measured_rate, rate, 1e-4 * rate) << "t = " << t;
    EXPECT_NEAR(second.centre - first.centre, octave, 0.5);  // windows last 0.45 s or less
    // And f itself follows f₀ 2^{Rt/60}.
    EXPECT_NEAR(first.frequency, 20.0 * std::exp2(rate * first.centre / 60.0),
                1e-5 * first.frequency)
        << "t = " << t;
  }
  const BaseExcitation down = BaseExcitation::sweep(2000.0, 20.0, rate, SweepDirection::down, kG);
  const LocalFrequency high = local_frequency(down, 60.0, 1e-5);
  const LocalFrequency low = local_frequency(down, 60.0 + octave, 1e-5);
  EXPECT_NEAR(60.0 * std::log2(low.frequency / high.frequency) / (low.centre - high.centre), -rate,
              1e-4 * rate);
  EXPECT_EQ(down.sweep_duration(), up.sweep_duration());
  // Ends when the sweep ends; at rest before t = 0.
  const double end = up.sweep_duration();
  EXPECT_EQ(up.at(end + 1e-6).acceleration, 0.0);
  EXPECT_EQ(up.at(end + 1e-6).velocity, 0.0);
  EXPECT_EQ(up.at(-1e-6).displacement, 0.0);
  EXPECT_NE(up.at(end - 1e-4).acceleration, 0.0);
  EXPECT_EQ(up.description(), "sweep up 20–2000 Hz at 2 octave/min (199.316 s), 1 g amplitude");
}

TEST(BaseExcitation, SweepIntegralsAreConsistent) {
  // ε = β/ω ≤ 1.8e-4 here, so the asymptotic residuals (6ε³, 44ε³) are ~1e-10.
  const double amplitude = 3.0 * kG;
  const BaseExcitation e = BaseExcitation::sweep(20.0, 2000.0, 2.0, SweepDirection::up, amplitude);
  for (double t : {0.01, 3.3, 31.0, 90.5, 150.0, 199.0}) {
    const double f = 20.0 * std::exp2(2.0 * t / 60.0);
    const double omega = 2.0 * kPi * f;
    expect_consistent(e, t, 1e-3 / omega, amplitude / omega, amplitude);
    // Amplitudes A/ω and A/ω² (the quasi-steady sine).
    const BaseMotion m = e.at(t);
    EXPECT_LE(std::hypot(m.velocity, m.displacement * omega), amplitude / omega * (1 + 1e-3));
  }
  const BaseExcitation down =
      BaseExcitation::sweep(2000.0, 20.0, 4.0, SweepDirection::down, amplitude);
  for (double t : {0.5, 40.0, 99.0}) {
    const double omega = 2.0 * kPi * 2000.0 * std::exp2(-4.0 * t / 60.0);
    expect_consistent(down, t, 1e-3 / omega, amplitude / omega, amplitude);
  }
}

TEST(BaseExcitation, SweepRejectsBadInput) {
  EXPECT_THROW(BaseExcitation::sweep(20.0, 20.0, 2.0, SweepDirection::up, kG),
               std::invalid_argument);
  EXPECT_THROW(BaseExcitation::sweep(2000.0, 20.0, 2.0, SweepDirection::up, kG),
               std::invalid_argument);
  EXPECT_THROW(BaseExcitation::sweep(20.0, 2000.0, 0.0, SweepDirection::up, kG),
               std::invalid_argument);
  EXPECT_THROW(BaseExcitation::sweep(1.0, 2000.0, 100.0, SweepDirection::up, kG),
               std::invalid_argument);  // ε = 0.18
}

// ----- random --------------------------------------------------------------------------------

// In-place radix-2 FFT (size a power of two), forward sign.
void fft(std::vector<std::complex<double>>& x) {
  const size_t n = x.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(x[i], x[j]);
  }
  for (size_t length = 2; length <= n; length <<= 1) {
    const std::complex<double> root = std::polar(1.0, -2.0 * kPi / static_cast<double>(length));
    for (size_t start = 0; start < n; start += length) {
      std::complex<double> w = 1.0;
      for (size_t k = 0; k < length / 2; ++k) {
        const std::complex<double> u = x[start + k];
        const std::complex<double> v = x[start + k + length / 2] * w;
        x[start + k] = u + v;
        x[start + k + length / 2] = u - v;
        w *= root;
      }
    }
  }
}

// One-sided Welch PSD estimate [(unit)²/Hz] with a Hann window and 50 % overlap.
std::vector<double> welch(const std::vector<double>& x, double sample_rate, size_t segment) {
  std::vector<double> window(segment);
  double window_power = 0.0;
  for (size_t i = 0; i < segment; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(i) / segment);
    window_power += window[i] * window[i];
  }
  std::vector<double> psd(segment / 2 + 1, 0.0);
  size_t count = 0;
  std::vector<std::complex<double>> buffer(segment);
  for (size_t start = 0; start + segment <= x.size(); start += segment / 2, ++count) {
    for (size_t i = 0; i < segment; ++i) buffer[i] = x[start + i] * window[i];
    fft(buffer);
    for (size_t k = 0; k <= segment / 2; ++k) psd[k] += std::norm(buffer[k]);
  }
  // S_k = 2|X_k|² / (fs Σw²), one-sided (DC and Nyquist not doubled; not used here).
  for (size_t k = 0; k <= segment / 2; ++k) psd[k] *= 2.0 / (sample_rate * window_power * count);
  return psd;
}

std::vector<double> welch_psd(const std::vector<double>& x, double fs, size_t segment) {
  return welch(x, fs, segment);
}

// A test-specification shaped PSD: +6 dB/oct from 20 to 80 Hz, flat to 350 Hz, falling to
// 1000 Hz; 32 s at 4096 Hz output. Built once (about 0.1 s).
struct RandomCase {
  std::vector<double> frequency = {20.0, 80.0, 350.0, 1000.0};
  std::vector<double> psd = {0.002 * kG * kG, 0.02 * kG* kG, 0.02 * kG* kG, 0.005 * kG* kG};
  double duration = 32.0;
  double sample_rate = 4096.0;
  BaseExcitation excitation =
      BaseExcitation::random(frequency, psd, duration, sample_rate, /*seed=*/1);
  std::vector<double> samples;  // a at the output rate over [0, duration)
  RandomCase() {
    const size_t n = static_cast<size_t>(duration * sample_rate);
    samples.resize(n);
    for (size_t i = 0; i < n; ++i) samples[i] = excitation.at(i / sample_rate).acceleration;
  }
};

const RandomCase& random_case() {
  static const RandomCase instance;
  return instance;
}

TEST(BaseExcitation, RandomRmsMatchesPsdIntegral) {
  const RandomCase& c = random_case();
  const double expected = c.excitation.rms_acceleration();
  // √∫PSD df of the table by hand: segments with slopes n = 1.661, 0, −1.320.
  double by_hand = 0.0;
  for (size_t k = 0; k + 1 < c.frequency.size(); ++k) {
    const double n =
        std::log(c.psd[k + 1] / c.psd[k]) / std::log(c.frequency[k + 1] / c.frequency[k]);
    by_hand += c.psd[k] * c.frequency[k] / (n + 1.0) *
               (std::pow(c.frequency[k + 1] / c.frequency[k], n + 1.0) - 1.0);
  }
  EXPECT_NEAR(expected, std::sqrt(by_hand), 1e-12 * expected);
  double sum = 0.0;
  double sum_squares = 0.0;
  for (double a : c.samples) {
    sum += a;
    sum_squares += a * a;
  }
  const double n = static_cast<double>(c.samples.size());
  const double mean = sum / n;
  const double rms = std::sqrt(sum_squares / n);
  // Measured (seed 1): RMS error ~0.05 %, mean ~1e-4 σ.
  EXPECT_NEAR(rms / expected, 1.0, 0.03);
  EXPECT_NEAR(c.excitation.realised_rms() / expected, 1.0, 0.03);
  EXPECT_NEAR(mean, 0.0, 0.02 * expected);
  EXPECT_NE(c.excitation.description().find("random 20–1000 Hz"), std::string::npos);
  // Block-wise synthesis (issue 14 item 2): the frame lasts ≥ 64 periods of the lowest PSD
  // frequency (64/20 Hz = 3.2 s) whatever the duration, and holds ≥ 1000 lines in the band.
  EXPECT_GE(c.excitation.random_period(), 64.0 / 20.0);
  EXPECT_LT(c.excitation.random_period(), c.duration);
  EXPECT_GE(c.excitation.random_period() * (1000.0 - 20.0), 1000.0);
}

TEST(BaseExcitation, RandomPsdMatchesTable) {
  const RandomCase& c = random_case();
  const size_t segment = 512;  // Δf = 8 Hz, 511 averages: ~5 % scatter per bin
  const std::vector<double> estimate = welch(c.samples, c.sample_rate, segment);
  const double df = c.sample_rate / segment;
  const AccelerationPsd& table = *c.excitation.psd();
  // Band powers ∫S df over bands of ≥ 5 bins inside the table (away from its edges, where the
  // Hann window leaks): estimate (sum of bins) vs the exact integral of the table.
  const double bands[][2] = {{36, 76}, {84, 164}, {164, 340}, {356, 500}, {500, 700}, {700, 980}};
  for (const auto& band : bands) {
    double power = 0.0;
    double low = 1e300;
    double high = 0.0;
    for (size_t k = 0; k < estimate.size(); ++k) {
      const double f = k * df;
      if (f < band[0] || f >= band[1]) continue;
      power += estimate[k] * df;
      low = std::min(low, f - 0.5 * df);  // bin k stands for [f − Δf/2, f + Δf/2]
      high = std::max(high, f + 0.5 * df);
    }
    const double expected = table.integral(low, high);
    EXPECT_NEAR(power / expected, 1.0, 0.10) << band[0] << "–" << band[1] << " Hz";
  }
  // Pointwise: every bin from 40 to 976 Hz within 10 % of the table (measured over seeds 1–8:
  // worst bin 5.7 %, worst band 1.2 %).
  for (size_t k = 5; k <= 122; ++k) {
    EXPECT_NEAR(estimate[k] / table.value(k * df), 1.0, 0.10) << k * df << " Hz";
  }
  // Nothing outside the band: 1400–2000 Hz holds < 0.1 % of the power.
  double outside = 0.0;
  for (size_t k = 0; k < estimate.size(); ++k) {
    if (k * df >= 1400.0) outside += estimate[k] * df;
  }
  EXPECT_LT(outside, 1e-3 * table.integral(20.0, 1000.0));
}

TEST(BaseExcitation, RandomIsGaussian) {
  const RandomCase& c = random_case();
  const double sigma = c.excitation.realised_rms();
  size_t beyond = 0;
  double fourth = 0.0;
  for (double a : c.samples) {
    if (std::abs(a) > 3.0 * sigma) ++beyond;
    fourth += std::pow(a / sigma, 4);
  }
  const double n = static_cast<double>(c.samples.size());
  const double share = beyond / n;
  // Gaussian: P(|x| > 3σ) = 0.27 %. Samples 1/4096 s apart are correlated; the number of
  // independent values is about 2·B·T = 2·980 Hz·32 s ≈ 62700, so the standard error of the
  // share is √(p(1−p)/62700) = 2.1e-4; allow 4 of them.
  const double p = 0.0026998;
  const double standard_error = std::sqrt(p * (1.0 - p) / (2.0 * 980.0 * c.duration));
  EXPECT_NEAR(share, p, 4.0 * standard_error) << "share beyond 3σ = " << share;
  // Kurtosis 3 (standard error √(24/62700) = 0.02; allow 0.1).
  EXPECT_NEAR(fourth / n, 3.0, 0.1);
}

TEST(BaseExcitation, RandomIsReproducibleBySeed) {
  const RandomCase& c = random_case();
  const BaseExcitation same =
      BaseExcitation::random(c.frequency, c.psd, c.duration, c.sample_rate, 1);
  const BaseExcitation other =
      BaseExcitation::random(c.frequency, c.psd, c.duration, c.sample_rate, 2);
  size_t differing = 0;
  for (int i = 0; i < 2000; ++i) {
    const double t = 0.01237 * i;
    const BaseMotion a = c.excitation.at(t);
    const BaseMotion b = same.at(t);
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "t = " << t;  // bit-identical
    if (other.at(t).acceleration != a.acceleration) ++differing;
  }
  EXPECT_EQ(differing, 2000u);
}

TEST(BaseExcitation, RandomIntegralsAreConsistent) {
  const RandomCase& c = random_case();
  const BaseExcitation& e = c.excitation;
  // The quintic Hermite is differentiated analytically, so d' = v and v' = a hold to the
  // finite-difference error; the overlap-add makes v and a the exact derivatives of d on the
  // grid, so this holds across the frame crossfades too. Scales: a RMS; v RMS ~ a RMS/(2π·80 Hz).
  const double a_rms = e.realised_rms();
  const double v_scale = a_rms / (2.0 * kPi * 80.0);
  for (int i = 0; i < 40; ++i) {
    const double t = 0.7919 * i + 1.3e-5;  // not on grid points
    expect_consistent(e, t, 1e-8, v_scale, a_rms);
  }
  // At rest before t = 0.
  EXPECT_EQ(e.at(-0.1).displacement, 0.0);
  // Output samples fall on grid points (h divides 1/sample_rate).
  const double ratio = (1.0 / c.sample_rate) / e.random_grid_step();
  EXPECT_NEAR(ratio, std::round(ratio), 1e-9);
  EXPECT_GE(1.0 / (e.random_grid_step() * 1000.0), 8.0);  // ≥ 8 samples per period at 1 kHz
}

// Issue 14 item 2: the same seed gives the same motion over the common span, whatever the
// duration (a 0.5 s preview is the start of the 5 s run), because frames do not depend on it.
TEST(BaseExcitation, RandomIsIndependentOfDuration) {
  const std::vector<double> f = {20.0, 2000.0};
  const std::vector<double> s = {0.04 * kG * kG, 0.04 * kG * kG};
  const BaseExcitation preview = BaseExcitation::random(f, s, 0.5, 20000.0, 1);
  const BaseExcitation longer = BaseExcitation::random(f, s, 5.0, 20000.0, 1);
  const BaseExcitation other_seed = BaseExcitation::random(f, s, 5.0, 20000.0, 2);
  size_t differing = 0;
  for (int i = 0; i < 5000; ++i) {
    const double t = 1e-4 * i + 3.7e-6;  // on and off the grid, crossing no frame end
    const BaseMotion a = preview.at(t);
    const BaseMotion b = longer.at(t);
    ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "t = " << t;  // bit-identical
    if (other_seed.at(t).acceleration != a.acceleration) ++differing;
  }
  EXPECT_EQ(differing, 5000u);
  // The 5 s run goes on past the preview's span with frames the preview never drew.
  EXPECT_GT(std::abs(longer.at(3.3).displacement), 0.0);
}

// Issue 14 item 1: over a 20 s random run the base displacement stays within 5× its steady RMS
// (no drift: d has no content below the table's lowest frequency), and its mean stays near 0.
// Base motion only (no dynamics): the 0.04 g²/Hz, 20–2000 Hz input of the ESA campaign.
TEST(BaseExcitation, RandomDisplacementStaysBoundedFor20Seconds) {
  const double duration = 20.0, sample_rate = 5000.0;
  const BaseExcitation e = BaseExcitation::random({20.0, 2000.0}, {0.04 * kG * kG, 0.04 * kG * kG},
                                                  duration, sample_rate, 1)
                               .with_fade_in(3.0 / 20.0);
  double sum = 0.0, sum_squares = 0.0, peak = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < static_cast<size_t>(duration * sample_rate); ++i) {
    const double t = static_cast<double>(i) / sample_rate;
    const double d = e.at(t).displacement;
    peak = std::max(peak, std::abs(d));
    if (t < e.fade_in()) continue;  // steady part
    sum += d;
    sum_squares += d * d;
    ++n;
  }
  const double mean = sum / static_cast<double>(n);
  const double rms = std::sqrt(sum_squares / static_cast<double>(n));
  // Expected RMS: √∫S/(2πf)⁴ df = √(S/(3(2π)⁴)(20⁻³ − 2000⁻³)) = 135 µm for S = 0.04 g²/Hz.
  const double S = 0.04 * kG * kG;
  const double expected =
      std::sqrt(S / (3.0 * std::pow(2.0 * kPi, 4)) * (std::pow(20.0, -3) - std::pow(2000.0, -3)));
  EXPECT_NEAR(rms / expected, 1.0, 0.10) << "rms " << rms;
  EXPECT_LE(peak, 5.0 * rms) << "peak " << peak << " rms " << rms;  // measured 3.84× (seed 1)
  EXPECT_LE(std::abs(mean), 0.05 * rms) << "mean " << mean;
  RecordProperty("peak_over_rms", std::to_string(peak / rms));
  RecordProperty("rms_over_expected", std::to_string(rms / expected));
}

// One-sided periodogram-based Welch estimate at `fs` with Hann segments of `segment` samples.
std::vector<double> welch_psd(const std::vector<double>& x, double fs, size_t segment);

// Worst |deviation| [dB] of the realised PSD of `duration` s of the ESA 0.04 g²/Hz 20–2000 Hz
// input (seed 1, default fade-in 3/20 Hz) from the request, over bands of ratio `band_ratio`
// from 21 Hz (one Hann main lobe, 1 Hz, inside the table's lower edge) to 1990 Hz. Welch: Hann,
// 2 s segments (Δf = 0.5 Hz), 50 % overlap; band power Σ S_k Δf against ∫S df over the bins.
double worst_psd_deviation_db(double duration, double band_ratio) {
  const double sample_rate = 8192.0;  // Nyquist 4096 Hz > 2000 Hz
  const double S = 0.04 * kG * kG;
  const BaseExcitation e = BaseExcitation::random({20.0, 2000.0}, {S, S}, duration, sample_rate, 1)
                               .with_fade_in(3.0 / 20.0);
  std::vector<double> a(static_cast<size_t>(duration * sample_rate));
  for (size_t i = 0; i < a.size(); ++i)
    a[i] = e.at(static_cast<double>(i) / sample_rate).acceleration;
  const size_t segment = 16384;
  const std::vector<double> psd = welch_psd(a, sample_rate, segment);
  const double df = sample_rate / static_cast<double>(segment);
  double worst = 0.0;
  for (double low = 21.0; low < 1990.0; low *= band_ratio) {
    const double high = std::min(low * band_ratio, 1990.0);
    double power = 0.0;
    double covered_low = 1e300, covered_high = 0.0;
    for (size_t k = 0; k < psd.size(); ++k) {
      const double f = static_cast<double>(k) * df;
      if (f < low || f >= high) continue;
      power += psd[k] * df;
      covered_low = std::min(covered_low, f - 0.5 * df);
      covered_high = std::max(covered_high, f + 0.5 * df);
    }
    const double decibels = 10.0 * std::log10(power / (S * (covered_high - covered_low)));
    EXPECT_LE(std::abs(decibels), 0.5)
        << duration << " s, " << low << "–" << high << " Hz: " << decibels << " dB";
    worst = std::max(worst, std::abs(decibels));
  }
  return worst;
}

// Issue 14 item 1: the realised input PSD after the start window matches the requested one
// within 0.5 dB over 20–2000 Hz (base motion only, no dynamics). Measured over seeds 1–12:
// 1/3-octave bands over 100 s worst 0.16 dB; octave bands over a 20 s run worst 0.30 dB. (A
// 20 s record cannot be held to 0.5 dB in 1/3-octave bands at 20 Hz by any random signal that
// is not periodic within it: B·T = 4.4 Hz · 20 s = 88 gives a 1/√(BT) = 0.45 dB scatter.)
TEST(BaseExcitation, RandomPsdAfterFadeInWithinHalfDecibel) {
  RecordProperty("third_octave_100s_worst_db",
                 std::to_string(worst_psd_deviation_db(100.0, std::cbrt(2.0))));
  RecordProperty("octave_20s_worst_db", std::to_string(worst_psd_deviation_db(20.0, 2.0)));
}

// The start window (issue 14 item 1): every kind starts at d = v = a = 0, stays consistent
// (v = d', a = v') through the window, and equals the steady motion from T_w on.
TEST(BaseExcitation, FadeInStartsEveryKindAtRest) {
  std::vector<double> time, acceleration;
  for (int i = 0; i <= 2000; ++i) {
    time.push_back(1e-4 * i);
    acceleration.push_back(3.0 * std::sin(2.0 * kPi * 50.0 * 1e-4 * i));
  }
  const BaseExcitation kinds[] = {
      BaseExcitation::sine(120.0, 2.0 * kG, 0.3),
      BaseExcitation::sweep(20.0, 2000.0, 2.0, SweepDirection::up, 9.0 * kG),
      BaseExcitation::random({20.0, 2000.0}, {0.04 * kG * kG, 0.04 * kG * kG}, 0.5, 20000.0, 1),
      BaseExcitation::samples(time, acceleration, "rig.csv")};
  const double lowest[] = {120.0, 20.0, 20.0, 50.0};
  for (int k = 0; k < 4; ++k) {
    const BaseExcitation& steady = kinds[k];
    EXPECT_NEAR(steady.lowest_frequency(), lowest[k], 1e-3 * lowest[k]) << k;
    const BaseExcitation e = steady.with_fade_in(steady.default_fade_in());
    EXPECT_NEAR(e.fade_in(), 3.0 / lowest[k], 1e-3 * 3.0 / lowest[k]) << k;
    const BaseMotion start = e.at(0.0);
    EXPECT_EQ(start.displacement, 0.0) << k;
    EXPECT_EQ(start.velocity, 0.0) << k;
    EXPECT_EQ(start.acceleration, 0.0) << k;
    // Consistent inside the window; scales from the steady motion's amplitudes.
    const double omega = 2.0 * kPi * lowest[k];
    double a_scale = 0.0;
    for (int i = 0; i < 200; ++i)
      a_scale = std::max(a_scale, std::abs(steady.at(1e-3 * i).acceleration));
    for (int i = 1; i < 20; ++i) {
      const double t = e.fade_in() * i / 20.0 + 1.1e-6;
      expect_consistent(e, t, 1e-7, a_scale / omega, a_scale, 1e-5);
      // |d_w| ≤ |d| inside the window (w ∈ [0, 1]).
      EXPECT_LE(std::abs(e.at(t).displacement), std::abs(steady.at(t).displacement) + 1e-18);
    }
    for (double t : {e.fade_in(), e.fade_in() + 0.0123}) {
      const BaseMotion a = e.at(t), b = steady.at(t);
      EXPECT_EQ(a.displacement, b.displacement) << k;
      EXPECT_EQ(a.acceleration, b.acceleration) << k;
    }
  }
  EXPECT_THROW(kinds[0].with_fade_in(-1.0), std::invalid_argument);
  EXPECT_EQ(BaseExcitation::none().with_fade_in(1.0).fade_in(), 0.0);
}

TEST(BaseExcitation, RandomRejectsBadInput) {
  // PSD reaching the Nyquist frequency of the run.
  EXPECT_THROW(BaseExcitation::random({20.0, 2000.0}, {1.0, 1.0}, 1.0, 4000.0, 1),
               std::invalid_argument);
  EXPECT_THROW(BaseExcitation::random({20.0, 10.0}, {1.0, 1.0}, 1.0, 4000.0, 1),
               std::invalid_argument);
  EXPECT_THROW(BaseExcitation::random({20.0, 100.0}, {0.0, 0.0}, 1.0, 4000.0, 1),
               std::invalid_argument);
  EXPECT_THROW(BaseExcitation::random({20.0}, {1.0}, 1.0, 4000.0, 1), std::invalid_argument);
  EXPECT_THROW(BaseExcitation::random({20.0, 100.0}, {1.0, 1.0}, 0.0, 4000.0, 1),
               std::invalid_argument);
}

TEST(BaseExcitation, PsdLogLogInterpolationAndIntegral) {
  // +3 dB/oct doubling per octave: S = 0.01 (f/20); flat; and a zero end.
  const AccelerationPsd psd({20.0, 40.0, 80.0, 160.0}, {0.01, 0.02, 0.02, 0.0});
  EXPECT_NEAR(psd.value(28.2842712474619), 0.01 * std::sqrt(2.0), 1e-15);
  EXPECT_DOUBLE_EQ(psd.value(60.0), 0.02);
  EXPECT_EQ(psd.value(100.0), 0.0);  // segment toward zero
  EXPECT_EQ(psd.value(10.0), 0.0);
  EXPECT_EQ(psd.value(200.0), 0.0);
  // ∫ 0.01 f/20 from 20 to 40 = 0.01/40·(1600 − 400) = 0.3; flat 0.02·40 = 0.8.
  EXPECT_NEAR(psd.integral(0.0, 1e4), 1.1, 1e-14);
  EXPECT_NEAR(psd.rms(), std::sqrt(1.1), 1e-14);
  // n = −1 (−3 dB/oct): ∫ S_a a/f df = S_a a ln(b/a).
  const AccelerationPsd falling({100.0, 200.0}, {0.02, 0.01});
  EXPECT_NEAR(falling.integral(100.0, 200.0), 0.02 * 100.0 * std::log(2.0), 1e-14);
}

// ----- samples -------------------------------------------------------------------------------

TEST(BaseExcitation, SamplesIntegrateWithoutDrift) {
  // 100 Hz sine, 5 m/s², 10 periods at 10 kHz, plus a 0.3 m/s² sensor offset.
  const double f = 100.0;
  const double omega = 2.0 * kPi * f;
  const double amplitude = 5.0;
  for (bool jitter : {false, true}) {
    std::vector<double> time;
    std::vector<double> acceleration;
    for (int i = 0; i <= 1000; ++i) {
      // Non-uniform variant: ±20 % spacing jitter (binary-search path).
      const double t = 1e-4 * i + (jitter && i % 1000 != 0 ? 2e-5 * std::sin(7.0 * i) : 0.0);
      time.push_back(t);
      acceleration.push_back(amplitude * std::sin(omega * t) + 0.3);
    }
    const BaseExcitation e = BaseExcitation::samples(time, acceleration, "rig.csv");
    // Cubic Hermite at 100 samples per period: interpolation error ~(ωh)³/… ≈ 2e-5 A.
    for (int i = 0; i < 300; ++i) {
      const double t = 0.003 + 0.000311 * i;
      const BaseMotion m = e.at(t);
      EXPECT_NEAR(m.acceleration, amplitude * std::sin(omega * t), 1e-4 * amplitude) << t;
      EXPECT_NEAR(m.velocity, -amplitude / omega * std::cos(omega * t), 1e-4 * amplitude / omega)
          << t;
      EXPECT_NEAR(m.displacement, -amplitude / (omega * omega) * std::sin(omega * t),
                  1e-4 * amplitude / (omega * omega))
          << t;
      expect_consistent(e, t, 1e-7, amplitude / omega, amplitude);  // exact polynomials
    }
    // No drift: v and d return to their start values.
    const BaseMotion start = e.at(time.front());
    const BaseMotion end = e.at(time.back());
    EXPECT_NEAR(end.velocity, start.velocity, 1e-10 * amplitude / omega);
    EXPECT_NEAR(end.displacement, start.displacement, 1e-10 * amplitude / (omega * omega));
    // At rest outside the record.
    EXPECT_EQ(e.at(-1e-3).velocity, 0.0);
    EXPECT_EQ(e.at(0.2).displacement, 0.0);
    EXPECT_NEAR(e.rms_acceleration(), amplitude / std::sqrt(2.0), 1e-3 * amplitude);
    EXPECT_NE(e.description().find("samples from rig.csv: 1001 points"), std::string::npos)
        << e.description();
  }
  EXPECT_THROW(BaseExcitation::samples({0.0, 1.0, 1.0}, {0.0, 1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(BaseExcitation::samples({0.0}, {0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace raceway::model
