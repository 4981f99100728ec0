// Vertical wheel loads of wheels that share one flexible track, with loss of contact.
//
// For wheels j = 1..n on the track model:
//     δ_j = a_j − Σ_l C_jl P_l          (compression, m)
//     P_j = (max(δ_j, 0) / G_j)^{3/2}     (Hertz, Zhai 2020 eq. of the wheel–rail normal force)
// a_j is the compression the wheel would have if the track's quasi-static part did not deflect
// (wheel, dynamic rail and irregularity positions), C (m/N) the symmetric positive
// semi-definite compliance of the quasi-static part of the track between the contact points.
// The problem is the optimality condition of a strictly convex energy, so the solution is
// unique; Newton's method on F(P) = P − h(a − C P) from the previous solution converges in
// a few iterations because diag(h')·C is small against the identity.
#pragma once

#include <Eigen/Dense>

namespace trackbed::contact {

class WheelLoadSolver {
public:
    /// Solves for P (in/out: the input is the starting guess). Returns the iterations used.
    /// Throws NumericalError if it does not converge to `tolerance` (N) in `maxIterations`.
    int solve(const Eigen::VectorXd& freeCompression, const Eigen::MatrixXd& compliance,
              const Eigen::VectorXd& contactConstant, Eigen::VectorXd& load,
              double tolerance = 1e-6, int maxIterations = 50);

private:
    Eigen::MatrixXd jacobian_;
    Eigen::VectorXd residual_, step_, compression_, trial_;
};

} // namespace trackbed::contact
