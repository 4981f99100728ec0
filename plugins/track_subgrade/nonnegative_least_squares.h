// Non-negative least squares: minimise ‖A x − b‖₂ subject to x ≥ 0, by the active-set algorithm
// NNLS of Lawson & Hanson, Solving Least Squares Problems (Prentice-Hall 1974), ch. 23. Columns
// enter the solution one at a time (the one whose gradient component is largest), so stopping
// early gives a sparse x that is the exact least-squares solution on its own columns.
#pragma once

#include <Eigen/Dense>

#include <functional>

namespace trackbed::track_subgrade {

struct NonNegativeLeastSquaresResult {
    Eigen::VectorXd x;
    int columnsEntered = 0; ///< outer iterations (columns brought in)
    bool stoppedEarly = false;
};

/// `stop(x)`, called with every feasible iterate after a column has entered, may end the
/// iteration early (return true). Without it (or if it never fires) the result is the NNLS
/// optimum, up to `maxColumnsEntered` outer iterations (default 3 × columns).
NonNegativeLeastSquaresResult solveNonNegativeLeastSquares(
    const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
    const std::function<bool(const Eigen::VectorXd&)>& stop = {}, int maxColumnsEntered = 0);

} // namespace trackbed::track_subgrade
