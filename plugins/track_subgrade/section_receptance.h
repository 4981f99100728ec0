// Vertical point receptance of the reduced track–subgrade model at points on the rails: the
// rail's vertical displacement per unit vertical force applied at the same point, H(ω) = w/F
// (m/N; w and F both up positive, so a downward wheel load P deflects the rail by −H P).
//
// With the reduced model's equations (track/reduced_model.h), dynamic coordinates q_d driven by
// g = h_d F and the quasi-static coordinates algebraic:
//     H(ω) = h_dᵀ (Λ_d − ω² I + iω D)⁻¹ h_d + pᵀ R_qs p,
// h the rail point's row (Hermite interpolation of the rail-node rows), p its Hermite weights on
// the rail-node DOFs, R_qs the quasi-static rail flexibility. H(0) is the model's exact static
// compliance.
//
// Method for a dense damping block D: the first-order form ż = S z + b F, w = cᵀ z with
// z = [Ω q_d; q̇_d], Ω = Λ_d^{1/2}, S = [[0, Ω], [−Ω, −D]], b = [0; h_d], c = [Ω⁻¹ h_d; 0], is
// reduced once to upper Hessenberg form S = Q Hs Qᵀ (LAPACK dgehrd); then each frequency costs
// one O(n²) elimination of (iω I − Hs), H = (Qᵀc)ᵀ (iω I − Hs)⁻¹ (Qᵀb) (Laub, "Efficient
// multivariable frequency response computations", IEEE Trans. Automatic Control 26(2), 1981).
// For 840 dynamic coordinates: about 1 s for the reduction, a few ms per frequency, against
// ~0.2 s per frequency for a dense complex LU of Λ_d − ω² I + iω D. A diagonal D is summed
// mode by mode.
//
// Frame: track frame (x along the track, rail 0 left, 1 right); SI units, ω in rad/s.
#pragma once

#include "track/reduced_model.h"

#include <Eigen/Dense>

#include <complex>
#include <vector>

namespace trackbed::track_subgrade {

struct RailPoint {
    int rail = 0;   ///< 0 left (+y), 1 right (−y)
    double x = 0.0; ///< m, inside the rail's node range
};

/// H(ω) of each point (rows) at each angular frequency ω ≥ 0 (columns), m/N.
/// `diagonalDamping`: use only the diagonal of the reduced damping (as a run with modal track
/// damping does). Throws std::runtime_error if iω I − S is singular at a requested ω (an
/// undamped coordinate at exactly that frequency).
Eigen::MatrixXcd calcPointReceptance(const track::ReducedModel& model,
                                     const std::vector<RailPoint>& points,
                                     const std::vector<double>& omega, bool diagonalDamping);

} // namespace trackbed::track_subgrade
