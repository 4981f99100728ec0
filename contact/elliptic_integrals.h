// Complete elliptic integrals of the first and second kind, K and E, by the
// arithmetic–geometric mean (exact to round-off; no tables). Used by the Hertz ellipse.
#pragma once

namespace trackbed::contact {

struct CompleteEllipticIntegrals {
    double K = 0.0; ///< ∫₀^{π/2} dφ / √(1 − e² sin²φ)
    double E = 0.0; ///< ∫₀^{π/2} √(1 − e² sin²φ) dφ
};

/// K and E for the complementary modulus k' = √(1 − e²), 0 < k' <= 1.
/// Taking k' (not e) keeps K − E accurate when the ellipse is nearly a circle.
CompleteEllipticIntegrals completeEllipticIntegrals(double complementaryModulus);

} // namespace trackbed::contact
