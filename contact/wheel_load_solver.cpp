#include "contact/wheel_load_solver.h"

#include "common/input_error.h"

#include <cmath>
#include <string>

namespace trackbed::contact {

namespace {
// Hertz law and its derivative dP/dδ = (3/2) δ^{1/2} / G^{3/2}.
inline double hertz(double delta, double G) { return delta > 0 ? std::pow(delta / G, 1.5) : 0.0; }
inline double hertzSlope(double delta, double G) {
    return delta > 0 ? 1.5 * std::sqrt(delta) / std::pow(G, 1.5) : 0.0;
}
} // namespace

int WheelLoadSolver::solve(const Eigen::VectorXd& a, const Eigen::MatrixXd& C,
                           const Eigen::VectorXd& G, Eigen::VectorXd& P, double tolerance,
                           int maxIterations) {
    const Eigen::Index n = a.size();
    if (n == 0) return 0;
    if (P.size() != n) P = Eigen::VectorXd::Zero(n);
    residual_.resize(n);
    compression_.resize(n);
    auto evaluate = [&](const Eigen::VectorXd& loads, Eigen::VectorXd& res) {
        compression_.noalias() = a - C * loads;
        for (Eigen::Index j = 0; j < n; ++j) res[j] = loads[j] - hertz(compression_[j], G[j]);
        return res.lpNorm<Eigen::Infinity>();
    };
    double norm = evaluate(P, residual_);
    for (int it = 0; it < maxIterations; ++it) {
        if (norm <= tolerance) return it;
        jacobian_ = Eigen::MatrixXd::Identity(n, n);
        for (Eigen::Index j = 0; j < n; ++j) {
            const double s = hertzSlope(compression_[j], G[j]);
            if (s != 0.0) jacobian_.row(j) += s * C.row(j);
        }
        step_ = jacobian_.partialPivLu().solve(residual_);
        // Backtracking keeps the loads non-negative and the residual decreasing.
        double t = 1.0;
        for (int k = 0; k < 30; ++k) {
            trial_ = (P - t * step_).cwiseMax(0.0);
            Eigen::VectorXd trialResidual(n);
            const double trialNorm = evaluate(trial_, trialResidual);
            if (trialNorm < norm || k == 29) {
                P = trial_;
                residual_ = trialResidual;
                norm = trialNorm;
                break;
            }
            t *= 0.5;
        }
    }
    if (norm <= tolerance) return maxIterations;
    throw NumericalError("wheel–rail normal contact: Newton iteration did not converge (residual " +
                         std::to_string(norm) + " N)");
}

} // namespace trackbed::contact
