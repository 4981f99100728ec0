#include "framework/run/continuous_comfort.h"

#include "contact/fft.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trackbed {

namespace {

using Complex = std::complex<double>;

/// Band limiting (second-order Butterworth high-pass at f1, low-pass at f2, Q = 1/√2), the
/// acceleration–velocity transition (f3, f4, Q4) and, for Wb, the upward step (f5, Q5, f6,
/// Q6) with gain K: the four factors of ISO 2631-1:1997 Annex A (Wb: ISO 2631-4:2001).
struct WeightingParameters {
    double f1, f2, f3, f4, q4;
    bool step;
    double f5, q5, f6, q6, k;
};

// Wb: ISO 2631-4:2001 (the vertical weighting EN 12299 uses for Cc_z).
constexpr WeightingParameters kWb{0.4, kComfortBandHighHz, 16.0, 16.0, 0.63, true, 2.5, 0.8, 4.0, 0.8, 0.4};
// Wd: ISO 2631-1:1997 (lateral and longitudinal, Cc_x and Cc_y).
constexpr WeightingParameters kWd{0.4, kComfortBandHighHz, 2.0, 2.0, 0.63, false, 0.0, 0.0, 0.0, 0.0, 1.0};

Complex transfer(const WeightingParameters& p, double f) {
    const Complex s(0.0, 2.0 * M_PI * f);
    const double q1 = 1.0 / std::sqrt(2.0);
    const double w1 = 2 * M_PI * p.f1, w2 = 2 * M_PI * p.f2, w3 = 2 * M_PI * p.f3, w4 = 2 * M_PI * p.f4;
    // ISO 2631-1:1997 Annex A, the four factors (docs/reference/running-safety.md §6).
    const Complex highPass = s * s / (s * s + s * w1 / q1 + w1 * w1);
    const Complex lowPass = w2 * w2 / (s * s + s * w2 / q1 + w2 * w2);
    const Complex transition = (1.0 + s / w3) / (1.0 + s / (p.q4 * w4) + s * s / (w4 * w4));
    Complex h = highPass * lowPass * transition;
    if (p.step) {
        const double w5 = 2 * M_PI * p.f5, w6 = 2 * M_PI * p.f6;
        h *= p.k * (1.0 + s / (p.q5 * w5) + s * s / (w5 * w5)) / (1.0 + s / (p.q6 * w6) + s * s / (w6 * w6));
    } else {
        h *= p.k;
    }
    return h;
}

} // namespace

Complex comfortWeighting(RideDirection direction, double frequencyHz) {
    return transfer(direction == RideDirection::Vertical ? kWb : kWd, frequencyHz);
}

std::vector<double> comfortWeighted(const std::vector<double>& acceleration, double timeStep,
                                    RideDirection direction) {
    const std::size_t n = acceleration.size();
    if (n == 0) return {};
    // Twice the length: the filter's response to the record's end decays into the padding
    // instead of wrapping round onto its start.
    const std::size_t m = contact::nextPowerOfTwo(2 * n);
    std::vector<Complex> x(m, Complex(0.0, 0.0));
    for (std::size_t i = 0; i < n; ++i) x[i] = acceleration[i];
    contact::fftInPlace(x, -1);
    const double df = 1.0 / (static_cast<double>(m) * timeStep);
    // The weightings vanish at 0 Hz; the Nyquist bin is dropped too, so that the weighted
    // record stays real (above 100 Hz both fall as 1/f³: Wb is 2e-4 at 1 kHz, the Nyquist
    // frequency of the default 2 kHz output).
    x[0] = 0.0;
    x[m / 2] = 0.0;
    for (std::size_t k = 1; k < m / 2; ++k) {
        const Complex h = comfortWeighting(direction, static_cast<double>(k) * df);
        x[k] *= h;
        x[m - k] *= std::conj(h);
    }
    contact::fftInPlace(x, +1);
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = x[i].real() / static_cast<double>(m);
    return out;
}

std::vector<double> runningRms(const std::vector<double>& weighted, double timeStep, double window) {
    const std::size_t length = static_cast<std::size_t>(std::llround(window / timeStep));
    std::vector<double> out;
    if (length == 0 || weighted.size() < length) return out;
    // Prefix sums of the squares in long double: the difference of two sums 5 s apart keeps
    // about 1e-19 relative of the record's total, far below the rms asked for.
    std::vector<long double> prefix(weighted.size() + 1, 0.0L);
    for (std::size_t i = 0; i < weighted.size(); ++i)
        prefix[i + 1] = prefix[i] + static_cast<long double>(weighted[i]) * weighted[i];
    for (std::size_t end = length; end <= weighted.size(); ++end) {
        const long double sum = std::max(prefix[end] - prefix[end - length], 0.0L);
        out.push_back(std::sqrt(static_cast<double>(sum) / static_cast<double>(length)));
    }
    return out;
}

double maxContinuousComfort(const std::vector<double>& acceleration, double timeStep, RideDirection direction) {
    const std::vector<double> rms = runningRms(comfortWeighted(acceleration, timeStep, direction), timeStep);
    if (rms.empty()) return std::numeric_limits<double>::quiet_NaN();
    return *std::max_element(rms.begin(), rms.end());
}

} // namespace trackbed
