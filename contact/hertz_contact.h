// Hertz non-linear normal contact between wheel and rail: P = (δ/G)^{3/2} for δ > 0 and
// P = 0 otherwise (loss of contact), with δ the compression at the contact point in metres
// (wheel displacement − rail displacement − irregularity, positive = bodies pressed
// together) and G the contact constant in m/N^{2/3}. G comes either from Zhai's empirical
// formula for the wheel radius (this file) or from the Hertz ellipse of the local
// curvatures (hertz_ellipse.h). No frame is involved: all quantities are scalars along the
// contact normal. SI units.
#pragma once

namespace trackbed::contact {

/// Which of Zhai's two fits for G applies to the wheel tread.
enum class TreadType {
    Conical, ///< new conical tread
    Worn,    ///< worn-profile (LM-like) tread
};

/// Zhai's wheel–rail contact constant G (m/N^{2/3}) for a wheel rolling radius in metres.
/// Throws InputError if the radius is not positive.
double zhaiContactConstant(double wheelRadius, TreadType tread);

/// The Hertz force law for one wheel–rail contact. A value type: copy freely.
struct HertzContact {
    double contactConstant = 0.0; ///< G, m/N^{2/3}; must be > 0

    /// Normal force (N) for a compression (m); 0 when compression <= 0 (contact lost).
    double force(double compression) const;
    /// dP/dδ (N/m) at a compression (m); 0 when compression <= 0.
    double stiffness(double compression) const;
    /// Compression (m) that carries a load (N); 0 for load <= 0.
    double compressionForLoad(double load) const;
    /// Linearised stiffness (N/m) at the static load P0: (3/2) P0^{1/3} / G.
    double stiffnessAtLoad(double load) const;
};

} // namespace trackbed::contact
