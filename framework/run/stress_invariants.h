// Principal values and invariants of a symmetric stress (or strain) tensor given in Voigt
// order xx, yy, zz, yz, xz, xy. Sign: whatever the caller's convention is (trackbed's probe
// outputs are compression positive); σ1 ≥ σ2 ≥ σ3 in that convention.
// Strain tensors come with engineering shear strains γ = 2ε (track/full_model.h probeStrain):
// pass engineeringShear = true to halve them before the tensor is formed.
#pragma once

#include <array>

namespace trackbed {

struct PrincipalValues {
    double first = 0.0;  ///< σ1, the largest
    double second = 0.0; ///< σ2
    double third = 0.0;  ///< σ3, the smallest
    /// σ1 − σ3: the deviator stress of soil testing (the triaxial test's q; Li & Selig 1996
    /// use it as the deviator stress of the cumulative plastic strain model).
    double deviator() const { return first - third; }
    /// τ_oct = (1/3) √((σ1−σ2)² + (σ2−σ3)² + (σ3−σ1)²) (e.g. Timoshenko & Goodier, Theory of
    /// Elasticity, 3rd ed., §77).
    double octahedralShear() const;
    /// p = (σ1 + σ2 + σ3) / 3.
    double mean() const { return (first + second + third) / 3.0; }
};

/// The eigenvalues of the tensor, sorted; `voigt` = xx, yy, zz, yz, xz, xy.
PrincipalValues principalValues(const std::array<double, 6>& voigt, bool engineeringShear = false);

} // namespace trackbed
