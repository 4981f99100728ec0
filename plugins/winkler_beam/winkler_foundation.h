// One rail as an infinite Euler–Bernoulli beam on a Winkler–Kelvin foundation, and the closed
// forms the winkler_beam coupling uses or is tested against:
//     EI w'''' + m ẅ + c ẇ + k w = −q(x, t),
// w the rail deflection (m, up positive), q the vertical load per length (N/m, downward
// positive). No frame beyond the rail's own axis x (m, along the track); SI units.
#pragma once

namespace trackbed::winkler_beam {

struct WinklerBeamProperties {
    double bendingStiffness = 0.0;    ///< EI of the rail (N·m²)
    double massPerLength = 0.0;       ///< m of the rail (kg/m)
    double foundationStiffness = 0.0; ///< k (N/m per m of rail = N/m²)
    double foundationDamping = 0.0;   ///< c (N·s/m per m of rail = N·s/m²)

    /// β = (k / 4EI)^{1/4} (1/m): the inverse of the deflection's decay length.
    double beta() const;
    /// Static point stiffness 2k/β (N/m): a downward load over the deflection under it.
    double pointStiffness() const;
    /// ω₀ = √(k/m) (rad/s): the frequency of the rail bouncing on the foundation.
    double naturalFrequency() const;
    /// ζ₀ = c / (2√(k m)): the damping ratio of that motion.
    double dampingRatio() const;
    /// Speed (m/s) at which the undamped steady response to a moving load grows without bound.
    double criticalSpeed() const;
};

/// The foundation stiffness k (N/m²) whose point stiffness 2k/β is `pointStiffness` (N/m) on
/// a rail of bending stiffness `bendingStiffness` (N·m²).
double foundationStiffnessFor(double pointStiffness, double bendingStiffness);

/// Static influence function G(x) (m/N): downward deflection at distance x (m, either sign)
/// from a unit downward point load on the infinite beam.
double staticInfluence(const WinklerBeamProperties& beam, double distance);

} // namespace trackbed::winkler_beam
