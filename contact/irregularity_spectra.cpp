#include "contact/irregularity_spectra.h"

#include <cassert>
#include <cmath>

namespace trackbed::contact {
namespace {

// docs/reference/irregularity-spectra.md §2.2 (cm²·rad/m and rad/m), k = 0.25, Ω_c = 0.8245 for
// all classes.
constexpr double kFactor = 0.25;
constexpr double kOmegaC = 0.8245;
constexpr double kAv[6] = {1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};
constexpr double kAa[6] = {3.3634, 1.2107, 0.4128, 0.3027, 0.0762, 0.0339};
constexpr double kOmegaS[6] = {0.6046, 0.9308, 0.8520, 1.1312, 0.8209, 0.4380};
constexpr double kCm2ToM2 = 1e-4;

} // namespace

const char* componentName(IrregularityComponent c) {
    switch (c) {
    case IrregularityComponent::VerticalProfile: return "vertical";
    case IrregularityComponent::Alignment: return "alignment";
    case IrregularityComponent::CrossLevel: return "cross_level";
    case IrregularityComponent::Gauge: return "gauge";
    }
    return "?";
}

FraSpectrum::FraSpectrum(int trackClass, IrregularityComponent component)
    : component_(component) {
    assert(trackClass >= 1 && trackClass <= 6);
    const int i = trackClass - 1;
    // Gauge uses A_v and Ω_s as cross-level does in the Chinese tables
    // (docs/reference/irregularity-spectra.md §2.1).
    roughness_ = (component == IrregularityComponent::Alignment ? kAa[i] : kAv[i]) * kCm2ToM2;
    omegaC_ = kOmegaC;
    omegaS_ = kOmegaS[i];
}

double FraSpectrum::psd(double w) const {
    const double w2 = w * w, c2 = omegaC_ * omegaC_;
    switch (component_) {
    case IrregularityComponent::VerticalProfile:
    case IrregularityComponent::Alignment:
        // S = k A Ω_c² / [Ω² (Ω² + Ω_c²)]
        return kFactor * roughness_ * c2 / (w2 * (w2 + c2));
    case IrregularityComponent::CrossLevel:
    case IrregularityComponent::Gauge:
        // S = 4 k A_v Ω_c² / [(Ω² + Ω_c²)(Ω² + Ω_s²)]
        return 4.0 * kFactor * roughness_ * c2 / ((w2 + c2) * (w2 + omegaS_ * omegaS_));
    }
    return 0.0;
}

double FraSpectrum::bandVariance(double w1, double w2) const {
    assert(w1 > 0.0 && w2 >= w1);
    const double c = omegaC_, s = omegaS_;
    switch (component_) {
    case IrregularityComponent::VerticalProfile:
    case IrregularityComponent::Alignment: {
        // partial fractions: Ω_c²/[Ω²(Ω²+Ω_c²)] = 1/Ω² − 1/(Ω²+Ω_c²);
        // difference of antiderivatives written so that no large terms cancel
        const double inv = 1.0 / w1 - 1.0 / w2;
        const double at = std::atan((w2 - w1) * c / (c * c + w1 * w2)) / c; // atan(w2/c) − atan(w1/c)
        return kFactor * roughness_ * (inv - at);
    }
    case IrregularityComponent::CrossLevel:
    case IrregularityComponent::Gauge: {
        // 1/[(Ω²+c²)(Ω²+s²)] = [1/(Ω²+c²) − 1/(Ω²+s²)]/(s² − c²)
        const double ac = std::atan((w2 - w1) * c / (c * c + w1 * w2)) / c;
        const double as = std::atan((w2 - w1) * s / (s * s + w1 * w2)) / s;
        return 4.0 * kFactor * roughness_ * c * c * (ac - as) / (s * s - c * c);
    }
    }
    return 0.0;
}

double fraRailTopPsd(int trackClass, double omega) {
    // vertical(L/R) = v ± c/2 with v, c independent (irregularity.h): G_v + G_c/4.
    return FraSpectrum(trackClass, IrregularityComponent::VerticalProfile).psd(omega) +
           0.25 * FraSpectrum(trackClass, IrregularityComponent::CrossLevel).psd(omega);
}

double satoCoefficientContinuousAt(int trackClass, double lambdaSwitch) {
    const double omega = 2.0 * M_PI / lambdaSwitch;
    // Sato G = A/Ω³ (Zhai 2020, as in SatoSpectrum) equal to the FRA rail-top PSD at Ω_s.
    return fraRailTopPsd(trackClass, omega) * omega * omega * omega;
}

double SatoSpectrum::bandVariance(double w1, double w2) const {
    assert(w1 > 0.0 && w2 >= w1);
    // ∫ A/Ω³ dΩ = A/2 (1/Ω1² − 1/Ω2²)
    return 0.5 * a_ * (1.0 / (w1 * w1) - 1.0 / (w2 * w2));
}

} // namespace trackbed::contact
