// SparseCholesky against a dense Cholesky solve, and its refusal of indefinite matrices.
#include "track/sparse_solver.h"

#include "common/input_error.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace trackbed::track {
namespace {

// A 2D five-point Laplacian on an nx × ny grid plus a random symmetric perturbation that
// keeps diagonal dominance: SPD, sparse, with fill, and not trivially structured.
SparseMatrix makeSpdMatrix(int nx, int ny, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coupling(0.2, 1.0);
    const int n = nx * ny;
    std::vector<Eigen::Triplet<double>> t;
    std::vector<double> diag(n, 0.1);
    auto link = [&](int a, int b) {
        const double c = coupling(rng);
        t.emplace_back(a, b, -c);
        t.emplace_back(b, a, -c);
        diag[a] += c;
        diag[b] += c;
    };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int k = j * nx + i;
            if (i + 1 < nx) link(k, k + 1);
            if (j + 1 < ny) link(k, k + nx);
        }
    for (int k = 0; k < n; ++k) t.emplace_back(k, k, diag[k]);
    SparseMatrix A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    return A;
}

TEST(SparseCholesky, BlockSolveMatchesDenseSolve) {
    const SparseMatrix A = makeSpdMatrix(23, 17, 1);
    const int n = static_cast<int>(A.rows());
    // More columns than one internal CHOLMOD block (256) so the blocking is exercised.
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 300);
    SparseCholesky chol;
    chol.factorize(A);
    EXPECT_EQ(chol.size(), n);
    EXPECT_GT(chol.factorBytes(), 0u);
    const Eigen::MatrixXd X = chol.solve(B);
    const Eigen::MatrixXd Xd = Eigen::MatrixXd(A).llt().solve(B);
    // The matrix's condition number is below ~1e4 (diagonal shift 0.1, couplings ≤ 1,
    // 391 unknowns), so two backward-stable solves agree to ~1e-12 relative; 1e-10 leaves
    // margin without hiding a wrong solve (which would be O(1)).
    EXPECT_LT((X - Xd).norm() / Xd.norm(), 1e-10);
    // Residual check independent of the dense solver.
    EXPECT_LT((A * X - B).norm() / B.norm(), 1e-12);

    const Eigen::VectorXd b = B.col(5);
    const Eigen::VectorXd x = chol.solve(b);
    EXPECT_LT((x - Xd.col(5)).norm() / Xd.col(5).norm(), 1e-10);
}

TEST(SparseCholesky, ReadsOnlyTheLowerTriangleAndRefactorizes) {
    const SparseMatrix A = makeSpdMatrix(9, 8, 2);
    // Same lower triangle, strictly upper triangle scaled by 3: if the upper part were
    // read, the solution would change by O(1).
    SparseMatrix skewed = A;
    for (int c = 0; c < skewed.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(skewed, c); it; ++it)
            if (it.row() < it.col()) it.valueRef() *= 3.0;
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
    SparseCholesky chol;
    chol.factorize(A);
    const Eigen::VectorXd x1 = chol.solve(b);
    chol.factorize(skewed); // reuses the object: the old factor must be replaced cleanly
    const Eigen::VectorXd x2 = chol.solve(b);
    // Same lower triangle, same ordering, same arithmetic: equal up to round-off.
    EXPECT_LT((x1 - x2).norm() / x1.norm(), 1e-13);
    EXPECT_LT((A * x1 - b).norm() / b.norm(), 1e-12);
}

TEST(SparseCholesky, RefusesAnIndefiniteMatrixNamingTheColumn) {
    SparseMatrix A = makeSpdMatrix(10, 10, 3);
    // Make column 37's pivot negative: whatever the elimination order, its Schur
    // complement only decreases, so the breakdown happens at exactly this column.
    A.coeffRef(37, 37) = -5.0;
    SparseCholesky chol;
    try {
        chol.factorize(A);
        FAIL() << "an indefinite matrix was accepted";
    } catch (const NumericalError& e) {
        EXPECT_NE(std::string(e.what()).find("column 37 "), std::string::npos) << e.what();
    }
    EXPECT_FALSE(chol.isFactorized());
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(A.rows());
    EXPECT_THROW(chol.solve(ones), NumericalError);
}

} // namespace
} // namespace trackbed::track

namespace trackbed::track {
namespace {

// The indefinite LDLᵀ path on A − σI with σ inside A's spectrum: the solve matches a dense
// LU solve, and the negative pivots count the eigenvalues below σ (Sylvester's law of
// inertia), which is what the reduction relies on to know where a shift sits.
TEST(SparseCholesky, IndefiniteLdltSolvesAndCountsEigenvaluesBelowTheShift) {
    const SparseMatrix A = makeSpdMatrix(9, 8, 5);
    const Eigen::MatrixXd dense(A);
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense).eigenvalues();
    // Midway between two eigenvalues near the middle: far from a zero pivot.
    const int k = static_cast<int>(eig.size()) / 2;
    const double sigma = 0.5 * (eig[k - 1] + eig[k]);
    SparseMatrix I(A.rows(), A.cols());
    I.setIdentity();
    const SparseMatrix shifted = A - sigma * I;
    SparseCholesky ldlt(SparseCholesky::Kind::indefinite);
    ldlt.factorize(shifted);
    EXPECT_EQ(ldlt.negativePivots(), k);
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 3);
    const Eigen::MatrixXd X = ldlt.solve(B);
    const Eigen::MatrixXd Xd = Eigen::MatrixXd(shifted).partialPivLu().solve(B);
    // No pivoting: error ~ ε·cond(A − σI); cond here is ~1e3 (gap / spectrum width), so
    // 1e-10 relative leaves a wide margin above round-off and far below any real mistake.
    EXPECT_LT((X - Xd).norm(), 1e-10 * Xd.norm());
    // The positive-definite path refuses the same matrix.
    SparseCholesky llt;
    EXPECT_THROW(llt.factorize(shifted), NumericalError);
}

} // namespace
} // namespace trackbed::track
