// Track irregularity spectra: the FRA six-class spectra (vertical profile, alignment,
// cross-level, gauge) in the form used by Zhai and Lei, and Sato's short-wave spectrum.
//
// Reading: ONE-SIDED. Every psd() here is G(Ω) with σ² = ∫₀^∞ G(Ω) dΩ, Ω the spatial
// angular frequency in rad/m, G in m²/(rad/m). Band variances are the closed forms of that
// integral. Cross-level and gauge are length differences between the rails in metres
// (not angles): cross-level = left rail top − right rail top, gauge = widening.
// Sources: Zhai 2020; Lei 2017; FRA DOT/FRA/ORD-83/03.1; restated in
// docs/reference/irregularity-spectra.md §2 (FRA) and §3 (Sato).
// Values marked [M] there (A_a for classes 1–4, all Ω_s) are the recalled book values.
#pragma once

namespace trackbed::contact {

enum class IrregularityComponent { VerticalProfile, Alignment, CrossLevel, Gauge };

const char* componentName(IrregularityComponent c);

/// One FRA class (1 … 6) and component.
class FraSpectrum {
public:
    /// Asserts 1 <= trackClass <= 6 (input is checked by the callers).
    FraSpectrum(int trackClass, IrregularityComponent component);
    /// One-sided PSD, m²/(rad/m), at Ω > 0 rad/m.
    double psd(double omega) const;
    /// ∫_{Ω1}^{Ω2} psd dΩ in closed form, m² (0 < Ω1 <= Ω2).
    double bandVariance(double omega1, double omega2) const;

private:
    IrregularityComponent component_;
    double roughness_; ///< A_v or A_a, m²·rad/m
    double omegaC_, omegaS_;
};

/// PSD of one rail's top from the FRA components, m²/(rad/m): the rail-top height is
/// v ± c/2 (irregularity.h: profile v and cross-level c independent), so G = G_v + G_c/4.
double fraRailTopPsd(int trackClass, double omega);

/// The Sato coefficient A (m²·(rad/m)²) for which the rail-top PSD is continuous where the
/// sample switches from FRA to Sato (wavelength `lambdaSwitch`, m): A/Ω_s³ = fraRailTopPsd at
/// Ω_s = 2π/λ_switch. Class 6 at 1 m: 1.80e-7, inside the published 4.15e-8 … 5e-7.
double satoCoefficientContinuousAt(int trackClass, double lambdaSwitch);

/// Sato: G(Ω) = A/Ω³, A in m²·(rad/m)² (printed as "m·rad" in Zhai).
class SatoSpectrum {
public:
    explicit SatoSpectrum(double roughnessCoefficient) : a_(roughnessCoefficient) {}
    double psd(double omega) const { return a_ / (omega * omega * omega); }
    double bandVariance(double omega1, double omega2) const;

private:
    double a_;
};

} // namespace trackbed::contact
