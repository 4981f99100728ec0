#include "contact/welch_psd.h"

#include "contact/fft.h"

#include <cassert>
#include <cmath>
#include <complex>

namespace trackbed::contact {

PsdEstimate welchPsd(const std::vector<double>& x, double dx, std::size_t m) {
    assert(m >= 8 && (m & (m - 1)) == 0 && m <= x.size());
    std::vector<double> w(m);
    double u = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
        // periodic Hann window
        w[j] = 0.5 - 0.5 * std::cos(2.0 * M_PI * static_cast<double>(j) / static_cast<double>(m));
        u += w[j] * w[j];
    }
    PsdEstimate r;
    r.deltaOmega = 2.0 * M_PI / (static_cast<double>(m) * dx);
    const std::size_t bins = m / 2 - 1;
    r.omega.resize(bins);
    r.psd.assign(bins, 0.0);
    for (std::size_t k = 0; k < bins; ++k) r.omega[k] = r.deltaOmega * static_cast<double>(k + 1);
    std::vector<std::complex<double>> seg(m);
    std::size_t count = 0;
    for (std::size_t start = 0; start + m <= x.size(); start += m / 2) {
        double mean = 0.0;
        for (std::size_t j = 0; j < m; ++j) mean += x[start + j];
        mean /= static_cast<double>(m);
        for (std::size_t j = 0; j < m; ++j) seg[j] = w[j] * (x[start + j] - mean);
        fftInPlace(seg, -1);
        for (std::size_t k = 0; k < bins; ++k) r.psd[k] += std::norm(seg[k + 1]);
        ++count;
    }
    // one-sided, per rad/m: G_k = 2 |X_k|² dx / (2π Σw²)  (Parseval: Σ G ΔΩ = mean square)
    const double scale = 2.0 * dx / (2.0 * M_PI * u * static_cast<double>(count));
    for (double& g : r.psd) g *= scale;
    return r;
}

} // namespace trackbed::contact
