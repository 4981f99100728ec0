// Lowest eigenpairs of the generalized problem K φ = λ M φ (λ = ω²) by shift-invert Lanczos
// (Spectra SymGEigsShiftSolver) with the shifted solves done by a CHOLMOD factor of
// K − σM: DEPENDENCIES.md measured Spectra's own sparse shift-solve 8× slower.
//
// No coordinates: matrices in the FullModel's free-DOF numbering, SI (K in N/m, M in kg).
#pragma once

#include "track/full_model.h"

#include <Eigen/Dense>

namespace trackbed::track {

struct EigenSettings {
    /// Shift σ (rad²/s²). Must lie below the lowest eigenvalue so that K − σM stays positive
    /// definite (the factor is a Cholesky factor). Negative by default: works also for a
    /// model whose lowest frequency is very small.
    double shift = -1.0;
    /// Lanczos subspace size = max(2·count + 1, count + subspaceExtra), capped at n.
    int subspaceExtra = 20;
    int maxIterations = 1000;
    double tolerance = 1e-10; ///< relative, on the shift-inverted eigenvalues
    bool computeVectors = true;
};

struct EigenPairs {
    Eigen::VectorXd omegaSquared; ///< λ_i = ω_i² (rad²/s²), increasing
    Eigen::MatrixXd vectors;      ///< n × count, M-normalised (φᵀ M φ = 1); empty if not asked
    Eigen::VectorXd frequenciesHz() const; ///< ω_i / 2π (Hz); negative λ give −√|λ|/2π
    int iterations = 0;
    double factorSeconds = 0.0;
    double solveSeconds = 0.0;
};

/// The `count` lowest eigenpairs of (K, M). Throws NumericalError if Lanczos does not
/// converge or K − σM is not positive definite (σ above an eigenvalue, or a free rigid-body
/// motion with σ ≥ 0).
EigenPairs lowestEigenpairs(const SparseMatrix& K, const SparseMatrix& M, int count,
                            const EigenSettings& settings = {});

} // namespace trackbed::track
