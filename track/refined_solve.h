// Solves A X = B with a factor of A and refines X by iterative refinement with residuals
// accumulated in extended precision, so that X is the solution of A X = B to working precision
// whatever round-off the factorisation made (its ordering, its BLAS, the number of threads the
// BLAS ran on). The model reduction builds its basis this way: its Krylov blocks amplify an
// error in a solve by orders of magnitude (docs/reduction.md, "Reproducibility").
//
// Method: Wilkinson's iterative refinement, X ← X + A⁻¹ (B − A X), with the residual computed
// in a wider format than the data (Higham, Accuracy and Stability of Numerical Algorithms,
// 2nd ed., 2002, §12.1: the forward error then falls to the order of the unit round-off once
// cond(A)·u < 1, independently of how accurate the factor is).
//
// No coordinates: pure linear algebra (matrices in the FullModel's free-DOF numbering).
#pragma once

#include "track/full_model.h"
#include "track/sparse_solver.h"

#include <Eigen/Dense>

namespace trackbed::track {

/// R = B − A X, each entry accumulated in long double (a 64-bit significand on x86-64,
/// against 53 for double) and rounded once. A must be symmetric with both triangles stored
/// (K, M and K − σM are): row i is read as column i.
Eigen::MatrixXd extendedPrecisionResidual(const SparseMatrix& A, const Eigen::MatrixXd& X,
                                          const Eigen::MatrixXd& B);

/// X = A⁻¹ B: one solve with `factor` (a factor of A), then refinement steps until the error
/// left is estimated below `tolerance` of X's norm (Frobenius) or `maxSteps` were taken.
/// Refinement converges linearly, each step reducing the error by the factor's relative error
/// ρ, and step k's correction c_k estimates the error before it: ρ ≈ c_k / c_{k−1} (c_0 = ‖X‖),
/// so the error left after step k is about c_k² / c_{k−1}. Returns the steps taken.
int solveRefined(const SparseCholesky& factor, const SparseMatrix& A, const Eigen::MatrixXd& B,
                 Eigen::MatrixXd& X, int maxSteps = 3, double tolerance = 1e-14);

} // namespace trackbed::track
