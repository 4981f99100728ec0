// SparseCholesky: sparse symmetric positive-definite factorisation A = L Lᵀ (CHOLMOD,
// supernodal, fill-reducing ordering chosen by CHOLMOD among AMD and METIS) and solves
// with it. Used for static responses, shifted solves in the eigen solver, the model
// reduction and the full-order Newmark reference.
//
// No coordinates: pure linear algebra (matrices in the FullModel's free-DOF numbering).
//
// Ownership: the object owns its CHOLMOD workspace and factor; it is movable, not
// copyable. solve() is const but reuses CHOLMOD's workspace, so one object must not be
// used by two threads at the same time (give each thread its own factor).
#pragma once

#include "track/full_model.h"

#include <Eigen/Dense>

#include <cstddef>
#include <memory>

namespace trackbed::track {

class SparseCholesky {
public:
    /// How the matrix is factorised.
    enum class Kind {
        /// Supernodal L Lᵀ (BLAS-3, fast); refuses a matrix that is not positive definite.
        positiveDefinite,
        /// Simplicial L D Lᵀ without pivoting (CHOLMOD's indefinite path): accepts a
        /// symmetric indefinite matrix such as K − σM with σ inside the spectrum, provided
        /// no pivot is exactly zero (σ not an eigenvalue). Slower (no BLAS-3) and without
        /// pivoting less stable; the model reduction checks its residuals.
        indefinite
    };
    explicit SparseCholesky(Kind kind = Kind::positiveDefinite);
    ~SparseCholesky();
    SparseCholesky(SparseCholesky&&) noexcept;
    SparseCholesky& operator=(SparseCholesky&&) noexcept;
    SparseCholesky(const SparseCholesky&) = delete;
    SparseCholesky& operator=(const SparseCholesky&) = delete;

    /// Factorises A (square, symmetric, both triangles stored; only the lower triangle is
    /// read). Throws trackbed::NumericalError if A is not positive definite, naming the
    /// column (in A's own numbering) where the factorisation broke down. A previous factor
    /// is discarded.
    void factorize(const SparseMatrix& A);

    /// X = A⁻¹ B for a block of right-hand sides (B: size() × k). Solved internally in
    /// column blocks so that CHOLMOD's workspace stays bounded for any k.
    Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;
    /// x = A⁻¹ b.
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    /// X = A⁻¹ B written into X (resized); avoids a copy for large blocks.
    void solveInto(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const;
    /// BX ← A⁻¹ BX in place (no second size() × k matrix is held).
    void solveInPlace(Eigen::MatrixXd& BX) const;

    bool isFactorized() const;
    int size() const;
    /// Memory held by the numerical factor L (values and supernode index arrays), bytes.
    std::size_t factorBytes() const;
    /// Number of nonzeros of L (including the dense supernode blocks).
    double factorNonzeros() const;
    /// Negative pivots of the last indefinite factorisation: by Sylvester's law of inertia,
    /// the number of eigenvalues of (K, M) below σ when the factored matrix is K − σM.
    int negativePivots() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace trackbed::track
