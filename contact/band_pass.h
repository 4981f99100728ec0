// Zero-phase band-pass of a uniformly sampled record by FFT, and the RMS in a band: for
// comparing wheel-force and track-response records band by band (the off-section track
// against the FE section, the reduced track model against full order).
#pragma once

#include <vector>

namespace trackbed::contact {

/// Keeps the Fourier components of y in [lowHz, highHz] (zero phase). The record is mirrored
/// before the transform, so that the jump between its ends does not leak into the bands.
/// sampleRate in Hz; y must not be empty.
std::vector<double> bandPass(const std::vector<double>& y, double sampleRate, double lowHz,
                             double highHz);

/// RMS in [lowHz, highHz] of a stationary record, from its periodogram: mean removed, Hann
/// window (side lobes falling as 1/f³, so that a strong band does not leak into a weak one),
/// normalised by the window's power (Σw²) so that a sine of amplitude A well inside the band
/// gives A/√2. Use bandPass for a filtered time record.
double bandRms(const std::vector<double>& y, double sampleRate, double lowHz, double highHz);

} // namespace trackbed::contact
