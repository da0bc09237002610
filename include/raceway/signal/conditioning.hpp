// Conditioning of a vibration record before envelope analysis: cepstrum pre-whitening and the
// removal of shaft-synchronous (discrete) components.
//
// Cepstrum pre-whitening (CPW; Sawalhi & Randall 2011, Borghesani et al. 2013 MSSP 36; Randall &
// Antoni 2011 §4): setting the whole real cepstrum to zero except at zero quefrency is the same
// as dividing the spectrum by its own magnitude, x_w = IFFT(X_k / |X_k|). Every discrete line and
// every resonance is flattened to unit magnitude with its phase kept, so the impulses of a
// bearing fault (a broadband, phase-coherent event) stand out of the gear/shaft tones, and the
// squared envelope of the whole band becomes a diagnostic without choosing a band.
//
// Synchronous removal: time-synchronous averaging over shaft revolutions (Braun 1975; McFadden
// 1987): at a constant shaft speed f_shaft the record is resampled at an integer number of
// samples per revolution (Catmull–Rom), the revolutions are averaged into one period, and that
// period, interpolated back to the sample times, is subtracted. What remains is the part of the
// signal that is not locked to the shaft (bearing faults are not: slip makes them random in
// phase from one revolution to the next).
#pragma once

#include <span>
#include <vector>

namespace raceway::signal {

/// Cepstrum-pre-whitened record (dim N ≥ 2): X_k/|X_k| for every bin with |X_k| > 0 (0 elsewhere,
/// the mean removed), inverse transformed. Every bin of the result has unit magnitude (Parseval:
/// RMS = √(N − 1)/N); only the shape matters to the envelope. std::invalid_argument for N < 2.
std::vector<double> cepstrum_prewhiten(std::span<const double> samples);

/// The record minus its time-synchronous average at the constant shaft speed shaft_hz [Hz]
/// (dim N, same sampling). std::invalid_argument for a speed ≤ 0 or < 4 revolutions.
std::vector<double> remove_synchronous(std::span<const double> samples, double sample_rate,
                                       double shaft_hz);

}  // namespace raceway::signal
