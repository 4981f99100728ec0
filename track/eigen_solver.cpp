// Lowest eigenpairs by shift-invert Lanczos; see eigen_solver.h.
#include "track/eigen_solver.h"

#include "common/input_error.h"
#include "track/sparse_solver.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace trackbed::track {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The shifted-solve operator Spectra's shift-invert generalized mode asks for:
// y = (K − σM)⁻¹ x, with the factor computed once in set_shift.
class CholmodShiftSolve {
public:
    using Scalar = double;
    CholmodShiftSolve(const SparseMatrix& K, const SparseMatrix& M) : K_(K), M_(M) {}
    Eigen::Index rows() const { return K_.rows(); }
    Eigen::Index cols() const { return K_.cols(); }
    void set_shift(double sigma) {
        const auto t0 = Clock::now();
        const SparseMatrix shifted = K_ - sigma * M_;
        factor_.factorize(shifted);
        factorSeconds = secondsSince(t0);
    }
    void perform_op(const double* xIn, double* yOut) const {
        const Eigen::Map<const Eigen::VectorXd> x(xIn, rows());
        Eigen::Map<Eigen::VectorXd>(yOut, rows()) = factor_.solve(Eigen::VectorXd(x));
    }
    double factorSeconds = 0.0;

private:
    const SparseMatrix& K_;
    const SparseMatrix& M_;
    SparseCholesky factor_;
};

} // namespace

Eigen::VectorXd EigenPairs::frequenciesHz() const {
    Eigen::VectorXd f(omegaSquared.size());
    for (Eigen::Index i = 0; i < f.size(); ++i) {
        const double l = omegaSquared[i];
        f[i] = (l >= 0 ? std::sqrt(l) : -std::sqrt(-l)) / (2.0 * M_PI);
    }
    return f;
}

EigenPairs lowestEigenpairs(const SparseMatrix& K, const SparseMatrix& M, int count,
                            const EigenSettings& settings) {
    const int n = static_cast<int>(K.rows());
    if (count < 1 || count >= n)
        throw NumericalError("lowestEigenpairs: asked for " + std::to_string(count) +
                             " eigenpairs of a " + std::to_string(n) +
                             "-unknown model; expected 1 ≤ count < unknowns");
    const auto t0 = Clock::now();
    CholmodShiftSolve op(K, M);
    Spectra::SparseSymMatProd<double, Eigen::Lower, Eigen::ColMajor, int> massOp(M);
    const int ncv = std::min(n, std::max(2 * count + 1, count + settings.subspaceExtra));
    Spectra::SymGEigsShiftSolver<CholmodShiftSolve, decltype(massOp),
                                 Spectra::GEigsMode::ShiftInvert>
        solver(op, massOp, count, ncv, settings.shift);
    solver.init();
    // Largest |1/(λ − σ)| are the λ nearest σ; σ below the spectrum makes them the lowest.
    const Eigen::Index converged =
        solver.compute(Spectra::SortRule::LargestMagn, settings.maxIterations, settings.tolerance,
                       Spectra::SortRule::SmallestAlge);
    if (solver.info() != Spectra::CompInfo::Successful || converged < count)
        throw NumericalError("lowestEigenpairs: shift-invert Lanczos converged " +
                             std::to_string(converged) + " of " + std::to_string(count) +
                             " eigenpairs in " + std::to_string(solver.num_iterations()) +
                             " restarts (subspace " + std::to_string(ncv) + ")");
    EigenPairs out;
    out.omegaSquared = solver.eigenvalues();
    if (settings.computeVectors) out.vectors = solver.eigenvectors();
    out.iterations = static_cast<int>(solver.num_iterations());
    out.factorSeconds = op.factorSeconds;
    out.solveSeconds = secondsSince(t0);
    return out;
}

} // namespace trackbed::track
