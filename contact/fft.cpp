#include "contact/fft.h"

#include <cassert>
#include <cmath>

namespace trackbed::contact {

std::size_t nextPowerOfTwo(std::size_t n) {
    std::size_t p = 1;
    while (p < n) p <<= 1;
    return p;
}

void fftInPlace(std::vector<std::complex<double>>& x, int sign) {
    const std::size_t n = x.size();
    assert(n > 0 && (n & (n - 1)) == 0);
    // bit-reversal permutation
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(x[i], x[j]);
    }
    for (std::size_t len = 2; len <= n; len <<= 1) {
        const double angle = sign * 2.0 * M_PI / static_cast<double>(len);
        const std::size_t half = len / 2;
        // Twiddles computed directly per index (not by repeated multiplication) so the
        // rounding error does not grow with the length.
        std::vector<std::complex<double>> w(half);
        for (std::size_t k = 0; k < half; ++k) w[k] = std::polar(1.0, angle * static_cast<double>(k));
        for (std::size_t i = 0; i < n; i += len) {
            for (std::size_t k = 0; k < half; ++k) {
                const std::complex<double> u = x[i + k];
                const std::complex<double> v = x[i + k + half] * w[k];
                x[i + k] = u + v;
                x[i + k + half] = u - v;
            }
        }
    }
}

} // namespace trackbed::contact
