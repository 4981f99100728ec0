// ModalWinklerBeam: one rail as a simply supported Euler–Bernoulli beam on the Winkler–Kelvin
// foundation of WinklerBeamProperties, between x = start and x = start + length (track frame
// x, m), in two parts:
//   - dynamic: the sine modes φ_n(x) = sin(κ_n (x − start)), κ_n = nπ/length, n = 1 … N, of
//     frequency ω_n = √((EI κ_n⁴ + k)/m) up to a cut-off; their amplitudes q_n are states;
//   - quasi-static: the static response of every mode above the cut-off, without mass, as the
//     residual compliance R(x, ξ) = G(x − ξ) − Σ_n φ_n(x) φ_n(ξ)/K_n between two points, with
//     K_n = M ω_n² the modal stiffness, M = m·length/2 the modal mass and G the infinite
//     beam's static influence function (winkler_foundation.h).
// Modal equations (the sine modes are orthogonal under uniform EI, m, c and k):
//     M q̈_n + (c/m) M q̇_n + K_n q_n = −Σ_j φ_n(x_j) P_j       (P_j: downward point loads)
// Rail deflection (m, up positive): w(x) = Σ_n φ_n(x) q_n − Σ_j R(x, x_j) P_j, so that at
// rest (q̇ = 0) it is −Σ_j G(x − x_j) P_j, the infinite beam's closed form.
// The simply supported beam's own static response differs from the infinite beam's by the
// images of each load beyond the ends, of relative size e^{−2βd} for a load at distance d from
// an end: loads and probes must keep endClearance() from the ends (covers()).
#pragma once

#include "plugins/winkler_beam/winkler_foundation.h"

#include <Eigen/Dense>

namespace trackbed::winkler_beam {

class ModalWinklerBeam {
public:
    /// `cutoffFrequency` (rad/s): the modes with ω_n up to it are dynamic (none if ω₀ is above).
    ModalWinklerBeam(const WinklerBeamProperties& properties, double start, double length,
                     double cutoffFrequency);

    const WinklerBeamProperties& properties() const { return properties_; }
    double start() const { return start_; }
    double length() const { return length_; }
    int modeCount() const { return static_cast<int>(omegaSquared_.size()); }
    /// ω_n² (rad²/s²), n = 1 … N in entries 0 … N−1.
    const Eigen::VectorXd& omegaSquared() const { return omegaSquared_; }
    /// 1/K_n (m/N): the static compliance of each mode.
    const Eigen::VectorXd& modalCompliance() const { return modalCompliance_; }
    double modalMass() const { return modalMass_; }
    /// c/m (1/s): every mode's damping rate.
    double dampingRate() const { return properties_.foundationDamping / properties_.massPerLength; }
    /// The highest dynamic frequency ω_N (rad/s), 0 without modes.
    double maxFrequency() const;

    /// The distance (m) a load or probe keeps from either end: images of relative size
    /// e^{−2β d} ≤ 1e-6.
    static double endClearance(const WinklerBeamProperties& properties);
    double endClearance() const { return endClearance_; }
    /// true if x is at least endClearance() inside the ends.
    bool covers(double x) const;

    /// φ_n(x), n = 1 … N, into `phi` (N values).
    void modeShapes(double x, double* phi) const;
    /// Σ_n φ_n(x₁) φ_n(x₂)/K_n (m/N) from the two points' mode shapes.
    double modalStaticCompliance(const double* phi1, const double* phi2) const;
    /// The same from a table, in O(1): with θ = π(x − start)/length, the sum is
    /// ½ [S(θ₁ − θ₂) − S(θ₁ + θ₂)], S(θ) = Σ_n cos(nθ)/K_n (even, 2π-periodic), tabulated with
    /// its derivative over [0, π] at 64 points per period of the highest mode and read by cubic
    /// Hermite interpolation: error (π/32)⁴/384 ≈ 2e-7 of the highest mode's share, less for
    /// the others.
    double modalStaticCompliance(double x1, double x2) const;
    double beta() const { return beta_; }
    /// G(Δx) (m/N), winkler_foundation.h's staticInfluence with β computed once.
    double staticInfluence(double distance) const;
    /// R(x₁, x₂) (m/N): the static compliance of the modes above the cut-off.
    double residualCompliance(double x1, const double* phi1, double x2, const double* phi2) const;

private:
    WinklerBeamProperties properties_;
    double start_ = 0.0, length_ = 0.0, modalMass_ = 0.0;
    double beta_ = 0.0, influenceScale_ = 0.0, endClearance_ = 0.0; ///< β, β/(2k), m
    Eigen::VectorXd omegaSquared_, modalCompliance_;
    double tableStep_ = 0.0;                 ///< θ between table points
    Eigen::VectorXd cosineSum_, cosineSumSlope_; ///< S(θ_i), S'(θ_i), θ_i = i·tableStep_
    /// S(θ) for any θ (interpolated).
    double cosineSum(double theta) const;
};

} // namespace trackbed::winkler_beam
