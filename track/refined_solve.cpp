// Iterative refinement with extended-precision residuals; see refined_solve.h.
#include "track/refined_solve.h"

#include "common/input_error.h"

#include <algorithm>
#include <string>

namespace trackbed::track {

Eigen::MatrixXd extendedPrecisionResidual(const SparseMatrix& A, const Eigen::MatrixXd& X,
                                          const Eigen::MatrixXd& B) {
    if (A.rows() != A.cols() || X.rows() != A.cols() || B.rows() != A.rows() ||
        B.cols() != X.cols())
        throw NumericalError("extendedPrecisionResidual: A is " + std::to_string(A.rows()) + " x " +
                             std::to_string(A.cols()) + ", X " + std::to_string(X.rows()) +
                             " x " + std::to_string(X.cols()) + ", B " +
                             std::to_string(B.rows()) + " x " + std::to_string(B.cols()));
    // Columns of X side by side per row, so one pass over A serves a block of right-hand sides.
    constexpr Eigen::Index block = 16;
    Eigen::MatrixXd R(B.rows(), B.cols());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Xr;
    for (Eigen::Index c0 = 0; c0 < X.cols(); c0 += block) {
        const Eigen::Index k = std::min(block, X.cols() - c0);
        Xr = X.middleCols(c0, k);
        long double acc[block];
        for (Eigen::Index i = 0; i < A.outerSize(); ++i) {
            for (Eigen::Index c = 0; c < k; ++c) acc[c] = B(i, c0 + c);
            // A symmetric: column i holds row i.
            for (SparseMatrix::InnerIterator it(A, i); it; ++it) {
                const long double a = it.value();
                const double* x = Xr.data() + it.index() * k;
                for (Eigen::Index c = 0; c < k; ++c) acc[c] -= a * x[c];
            }
            for (Eigen::Index c = 0; c < k; ++c) R(i, c0 + c) = static_cast<double>(acc[c]);
        }
    }
    return R;
}

int solveRefined(const SparseCholesky& factor, const SparseMatrix& A, const Eigen::MatrixXd& B,
                 Eigen::MatrixXd& X, int maxSteps, double tolerance) {
    factor.solveInto(B, X);
    double previous = X.norm();
    Eigen::MatrixXd correction;
    int steps = 0;
    while (steps < maxSteps && previous > 0.0) {
        factor.solveInto(extendedPrecisionResidual(A, X, B), correction);
        X += correction;
        ++steps;
        const double c = correction.norm();
        if (c * c <= tolerance * X.norm() * previous) break;
        previous = c;
    }
    return steps;
}

} // namespace trackbed::track
