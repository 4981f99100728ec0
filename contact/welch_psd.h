// Welch estimate of a one-sided spatial PSD (Welch 1967, IEEE Trans. Audio Electroacoust.
// 15:70–73): Hann-windowed segments with 50 % overlap, averaged periodograms. Used by the
// irregularity command's --psd output and by the tests that check generated samples.
// Units: input in m at spacing dx (m); output Ω in rad/m and G in m²/(rad/m), normalised so
// that Σ G ΔΩ over the bins equals the mean square of the (windowed) signal.
#pragma once

#include <vector>

namespace trackbed::contact {

struct PsdEstimate {
    double deltaOmega = 0.0;   ///< bin spacing, rad/m
    std::vector<double> omega; ///< Ω_k = k ΔΩ, k = 1 … M/2 − 1
    std::vector<double> psd;   ///< one-sided G(Ω_k), m²/(rad/m)
};

/// segmentLength: points per segment, a power of two <= series size.
PsdEstimate welchPsd(const std::vector<double>& series, double dx, std::size_t segmentLength);

} // namespace trackbed::contact
