// Zero-phase FFT band-pass; see band_pass.h.
#include "contact/band_pass.h"

#include "contact/fft.h"

#include <cmath>
#include <complex>
#include <stdexcept>

namespace trackbed::contact {

std::vector<double> bandPass(const std::vector<double>& y, double rate, double lowHz, double highHz) {
    if (y.empty()) throw std::invalid_argument("bandPass: empty record");
    const size_t n = y.size();
    const size_t len = nextPowerOfTwo(2 * n);
    std::vector<std::complex<double>> data(len, y[0]);
    // The mirror ends on y[0], where it also starts: padding with y[0] up to the power of two
    // keeps the periodic record continuous.
    for (size_t i = 0; i < n; ++i) {
        data[i] = y[i];
        data[2 * n - 1 - i] = y[i];
    }
    fftInPlace(data, -1);
    const double df = rate / static_cast<double>(len);
    for (size_t k = 0; k < len; ++k) {
        const double f = static_cast<double>(k <= len / 2 ? k : len - k) * df;
        if (f < lowHz || f > highHz) data[k] = 0.0;
    }
    fftInPlace(data, +1);
    std::vector<double> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = data[i].real() / static_cast<double>(len);
    return out;
}

double bandRms(const std::vector<double>& y, double rate, double lowHz, double highHz) {
    if (y.size() < 2) throw std::invalid_argument("bandRms: fewer than two samples");
    const size_t n = y.size();
    double mean = 0.0;
    for (double v : y) mean += v;
    mean /= static_cast<double>(n);
    const size_t len = nextPowerOfTwo(n);
    std::vector<std::complex<double>> data(len, 0.0);
    double windowPower = 0.0;
    constexpr double kPi = 3.14159265358979323846;
    for (size_t i = 0; i < n; ++i) {
        // Hann window (e.g. Harris 1978, Proc. IEEE 66(1), eq. 27a).
        const double w = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(n - 1)));
        data[i] = w * (y[i] - mean);
        windowPower += w * w;
    }
    fftInPlace(data, -1);
    // Parseval: Σ|x w|² = (1/len) Σ|X_k|²; the band's share, per unit window power.
    const double df = rate / static_cast<double>(len);
    double sum = 0.0;
    for (size_t k = 0; k < len; ++k) {
        const double f = static_cast<double>(k <= len / 2 ? k : len - k) * df;
        if (f >= lowHz && f <= highHz) sum += std::norm(data[k]);
    }
    return std::sqrt(sum / static_cast<double>(len) / windowPower);
}

} // namespace trackbed::contact
