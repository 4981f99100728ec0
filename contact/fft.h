// In-place radix-2 complex FFT (iterative Cooley–Tukey), used to synthesise irregularity
// samples and to estimate their PSD. Length must be a power of two.
#pragma once

#include <complex>
#include <vector>

namespace trackbed::contact {

/// sign = +1: X_j ← Σ_k X_k e^{+2πi jk/N} (unscaled synthesis); sign = −1: analysis.
void fftInPlace(std::vector<std::complex<double>>& data, int sign);

/// Smallest power of two >= n (n >= 1).
std::size_t nextPowerOfTwo(std::size_t n);

} // namespace trackbed::contact
