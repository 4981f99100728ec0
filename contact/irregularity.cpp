#include "contact/irregularity.h"

#include "common/input_error.h"
#include "contact/fft.h"
#include "contact/random_stream.h"

#include <cassert>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>

namespace trackbed::contact {
namespace {

bool isFra(IrregularityChannel c) {
    return c == IrregularityChannel::VerticalProfile || c == IrregularityChannel::Alignment ||
           c == IrregularityChannel::CrossLevel || c == IrregularityChannel::Gauge;
}

IrregularityComponent fraComponent(IrregularityChannel c) {
    switch (c) {
    case IrregularityChannel::Alignment: return IrregularityComponent::Alignment;
    case IrregularityChannel::CrossLevel: return IrregularityComponent::CrossLevel;
    case IrregularityChannel::Gauge: return IrregularityComponent::Gauge;
    default: return IrregularityComponent::VerticalProfile;
    }
}

bool channelOn(const IrregularitySpec& s, IrregularityChannel c) {
    switch (c) {
    case IrregularityChannel::VerticalProfile: return s.vertical;
    case IrregularityChannel::Alignment: return s.alignment;
    case IrregularityChannel::CrossLevel: return s.crossLevel;
    case IrregularityChannel::Gauge: return s.gauge;
    case IrregularityChannel::SatoLeft:
    case IrregularityChannel::SatoRight: return s.satoA > 0.0;
    default: return false;
    }
}

using LocationOf = std::function<InputLocation(const std::string&)>;

// One set of checks for the command line and for TOML tables; `where` gives the file/line.
void validate(const IrregularitySpec& s, const LocationOf& where) {
    auto bad = [&](const LocationOf& loc, const std::string& key, double value,
                   const std::string& expected) {
        throw InputError(loc(key), formatValue(value), expected);
    };
    if (s.fraClass < 1 || s.fraClass > 6)
        bad(where, "class", s.fraClass, "an FRA track class 1, 2, 3, 4, 5 or 6");
    if (!(s.satoA >= 0.0) || !std::isfinite(s.satoA))
        bad(where, "sato_A", s.satoA, "a Sato coefficient A >= 0 in m²(rad/m)² (0 = off)");
    if (!(s.lambdaMin > 0.0) || !std::isfinite(s.lambdaMin))
        bad(where, "lambda_min", s.lambdaMin, "a positive wavelength in m");
    if (!(s.lambdaMax > s.lambdaMin) || !std::isfinite(s.lambdaMax))
        bad(where, "lambda_max", s.lambdaMax,
            "a wavelength greater than lambda_min = " + formatValue(s.lambdaMin) + " m");
    if (s.satoA > 0.0 && !(s.lambdaSwitch > s.lambdaMin && s.lambdaSwitch < s.lambdaMax))
        bad(where, "lambda_switch", s.lambdaSwitch,
            "a wavelength strictly between lambda_min = " + formatValue(s.lambdaMin) +
                " m and lambda_max = " + formatValue(s.lambdaMax) + " m");
    if (!(s.length > 0.0) || !std::isfinite(s.length))
        bad(where, "length", s.length, "a positive length in m");
    if (!(s.dx > 0.0) || !std::isfinite(s.dx))
        bad(where, "dx", s.dx, "a positive spacing in m");
    // Nyquist: Δx <= π/Ω_u = λmin/2 (docs/reference/irregularity-spectra.md §4.2)
    if (s.dx > 0.5 * s.lambdaMin)
        bad(where, "dx", s.dx,
            "a spacing <= lambda_min/2 = " + formatValue(0.5 * s.lambdaMin) +
                " m (Nyquist limit of the shortest wavelength)");
    if (s.length / s.dx > 1.0e9)
        bad(where, "length", s.length, "at most 1e9 grid points (length/dx)");
}

} // namespace

void validateIrregularitySpec(const IrregularitySpec& s, const std::string& where) {
    validate(s, [&](const std::string& key) { return InputLocation{where, 0, key}; });
}

void validateIrregularitySpec(const IrregularitySpec& s, const LocationOf& locate) {
    validate(s, locate);
}

IrregularitySpec readIrregularitySpec(TomlTable& t) {
    IrregularitySpec s;
    s.fraClass = static_cast<int>(t.integer("class", 1, 6));
    s.satoA = t.number("sato_A", 0.0, Range::nonNegative());
    s.lambdaMin = t.number("lambda_min", s.satoA > 0.0 ? 0.1 : 1.0, Range::positive());
    s.lambdaMax = t.number("lambda_max", s.lambdaMax, Range::positive());
    s.lambdaSwitch = t.number("lambda_switch", s.lambdaSwitch, Range::positive());
    s.seed = static_cast<std::uint64_t>(t.integer("seed", 1, 0, std::numeric_limits<long>::max()));
    s.length = t.number("length", s.length, Range::positive());
    s.dx = t.number("dx", s.dx, Range::positive());
    if (t.has("components")) {
        s.vertical = s.alignment = s.crossLevel = s.gauge = false;
        for (const std::string& c : t.strings("components")) {
            if (c == "vertical") s.vertical = true;
            else if (c == "alignment") s.alignment = true;
            else if (c == "cross_level") s.crossLevel = true;
            else if (c == "gauge") s.gauge = true;
            else
                t.fail("components", "\"" + c + "\"",
                       "a list of \"vertical\", \"alignment\", \"cross_level\", \"gauge\"");
        }
    }
    // Cross-field checks (λmin < λmax, Nyquist) name the file, the key's line and dotted key.
    validate(s, [&](const std::string& key) { return t.locationOf(key); });
    t.finish();
    return s;
}

std::array<double, 2> IrregularitySample::band(IrregularityChannel c) const {
    if (!channelOn(spec_, c)) return {0.0, 0.0};
    const double wMax = 2.0 * M_PI / spec_.lambdaMin;
    const double wMin = 2.0 * M_PI / spec_.lambdaMax;
    const double wSwitch = 2.0 * M_PI / spec_.lambdaSwitch;
    const bool sato = spec_.satoA > 0.0;
    if (isFra(c)) return {wMin, sato ? wSwitch : wMax};
    return {wSwitch, wMax};
}

double IrregularitySample::targetPsd(IrregularityChannel c, double w) const {
    const auto b = band(c);
    if (!(w >= b[0] && w <= b[1]) || b[1] <= 0.0) return 0.0;
    if (isFra(c)) return FraSpectrum(spec_.fraClass, fraComponent(c)).psd(w);
    return SatoSpectrum(spec_.satoA).psd(w);
}

double IrregularitySample::targetVariance(IrregularityChannel c) const {
    const auto b = band(c);
    if (b[1] <= 0.0) return 0.0;
    if (isFra(c)) return FraSpectrum(spec_.fraClass, fraComponent(c)).bandVariance(b[0], b[1]);
    return SatoSpectrum(spec_.satoA).bandVariance(b[0], b[1]);
}

IrregularitySample::IrregularitySample(const IrregularitySpec& spec) : spec_(spec) {
    validateIrregularitySpec(spec, "irregularity spec");
    dx_ = spec.dx;
    n_ = nextPowerOfTwo(static_cast<std::size_t>(std::ceil(spec.length / spec.dx)));
    if (n_ < 16) n_ = 16;
    period_ = static_cast<double>(n_) * dx_;
    const double dw = 2.0 * M_PI / period_;
    const std::size_t kMax = n_ / 2 - 1; // the Nyquist line would not have variance a²/2
    std::vector<std::complex<double>> work(n_);
    for (int ci = 0; ci < kChannels; ++ci) {
        const auto c = static_cast<IrregularityChannel>(ci);
        channels_[ci].assign(n_, 0.0);
        const auto b = band(c);
        if (b[1] <= 0.0) continue;
        auto psd = [&](double w) { return targetPsd(c, w); };
        std::fill(work.begin(), work.end(), std::complex<double>(0.0, 0.0));
        RandomStream rng(spec.seed, static_cast<std::uint64_t>(ci));
        const auto k0 = static_cast<std::size_t>(std::max(1.0, std::floor(b[0] / dw - 0.5)));
        const auto k1 = std::min(kMax, static_cast<std::size_t>(std::ceil(b[1] / dw + 0.5)));
        double sum = 0.0;
        for (std::size_t k = k0; k <= k1; ++k) {
            const double wk = dw * static_cast<double>(k);
            const double lo = std::max(b[0], wk - 0.5 * dw), hi = std::min(b[1], wk + 0.5 * dw);
            const double phase = 2.0 * M_PI * rng.uniform(); // drawn for every k: stable stream
            if (hi <= lo) continue;
            // Simpson's rule on the cell ∩ band: the PSD is smooth inside, cells are tiny.
            const double cell = (hi - lo) / 6.0 * (psd(lo) + 4.0 * psd(0.5 * (lo + hi)) + psd(hi));
            // one-sided: a_k = √(2 G ΔΩ) so that a_k²/2 is the line's variance
            // (docs/reference/irregularity-spectra.md §4.1)
            const double amp = std::sqrt(2.0 * cell);
            work[k] = std::polar(amp, phase);
            sum += cell;
        }
        lineVariance_[ci] = sum;
        // η_j = Re Σ_k a_k e^{i(Ω_k x_j + φ_k)}, Ω_k x_j = 2π kj/N: an unscaled inverse DFT.
        fftInPlace(work, +1);
        for (std::size_t j = 0; j < n_; ++j) channels_[ci][j] = work[j].real();
    }
    using C = IrregularityChannel;
    const auto& v = channels_[static_cast<int>(C::VerticalProfile)];
    const auto& a = channels_[static_cast<int>(C::Alignment)];
    const auto& cl = channels_[static_cast<int>(C::CrossLevel)];
    const auto& g = channels_[static_cast<int>(C::Gauge)];
    const auto& sl = channels_[static_cast<int>(C::SatoLeft)];
    const auto& sr = channels_[static_cast<int>(C::SatoRight)];
    for (auto& r : rails_) r.resize(n_);
    for (std::size_t j = 0; j < n_; ++j) {
        rails_[0][j] = v[j] + 0.5 * cl[j] + sl[j];
        rails_[1][j] = v[j] - 0.5 * cl[j] + sr[j];
        rails_[2][j] = a[j] + 0.5 * g[j];
        rails_[3][j] = a[j] - 0.5 * g[j];
    }
}

double IrregularitySample::interpolate(const std::vector<double>& g, double x) const {
    // periodic wrap, then Catmull–Rom on the four neighbouring grid values
    double u = x / dx_;
    const double nd = static_cast<double>(n_);
    u -= nd * std::floor(u / nd);
    auto i = static_cast<std::size_t>(u);
    if (i >= n_) i = n_ - 1; // u just below n rounds up
    const double t = u - static_cast<double>(i);
    const std::size_t mask = n_ - 1; // n is a power of two
    const double p0 = g[(i + mask) & mask], p1 = g[i], p2 = g[(i + 1) & mask],
                 p3 = g[(i + 2) & mask];
    // Catmull–Rom: tangents (p2 − p0)/2 and (p3 − p1)/2
    return p1 + 0.5 * t * (p2 - p0 + t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 +
                                          t * (3.0 * (p1 - p2) + p3 - p0)));
}

} // namespace trackbed::contact
