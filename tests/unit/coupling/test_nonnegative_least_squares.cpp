// Lawson–Hanson NNLS (plugins/track_subgrade/nonnegative_least_squares.h) against exhaustive
// search over active sets, the KKT conditions, and its early stop.
#include "plugins/track_subgrade/nonnegative_least_squares.h"

#include <gtest/gtest.h>

#include <random>

using trackbed::track_subgrade::solveNonNegativeLeastSquares;

namespace {

Eigen::MatrixXd randomMatrix(int rows, int cols, unsigned seed) {
    std::mt19937 gen(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::MatrixXd a(rows, cols);
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j) a(i, j) = n(gen);
    return a;
}

// The NNLS optimum by trying every set of free columns (2^n least-squares problems).
Eigen::VectorXd bruteForce(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
    const int n = static_cast<int>(a.cols());
    Eigen::VectorXd best = Eigen::VectorXd::Zero(n);
    double bestResidual = b.squaredNorm();
    for (int mask = 1; mask < (1 << n); ++mask) {
        std::vector<int> cols;
        for (int j = 0; j < n; ++j)
            if (mask & (1 << j)) cols.push_back(j);
        Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(cols.size()));
        for (size_t k = 0; k < cols.size(); ++k) sub.col(k) = a.col(cols[k]);
        const Eigen::VectorXd z = sub.colPivHouseholderQr().solve(b);
        if (z.minCoeff() < 0.0) continue;
        Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
        for (size_t k = 0; k < cols.size(); ++k) x[cols[k]] = z[k];
        const double r = (a * x - b).squaredNorm();
        if (r < bestResidual) {
            bestResidual = r;
            best = x;
        }
    }
    return best;
}

} // namespace

TEST(NonNegativeLeastSquares, EqualsExhaustiveSearch) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const Eigen::MatrixXd a = randomMatrix(15, 7, seed);
        const Eigen::VectorXd b = randomMatrix(15, 1, 100 + seed);
        const auto r = solveNonNegativeLeastSquares(a, b);
        const Eigen::VectorXd ref = bruteForce(a, b);
        // Both are least-squares solutions on the same free columns of a well-conditioned
        // random matrix: they agree to round-off (1e-10 of unit-size data).
        EXPECT_LE((r.x - ref).cwiseAbs().maxCoeff(), 1e-10) << "seed " << seed;
        EXPECT_GE(r.x.minCoeff(), 0.0);
        // KKT: the gradient Aᵀ(b − A x) vanishes on the free columns, is ≤ 0 on the others.
        const Eigen::VectorXd w = a.transpose() * (b - a * r.x);
        for (int j = 0; j < a.cols(); ++j) {
            if (r.x[j] > 0.0)
                EXPECT_NEAR(w[j], 0.0, 1e-10) << "seed " << seed;
            else
                EXPECT_LE(w[j], 1e-10) << "seed " << seed;
        }
    }
}

TEST(NonNegativeLeastSquares, RecoversANonNegativeSparseSolution) {
    const Eigen::MatrixXd a = randomMatrix(40, 12, 7);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
    x[1] = 2.0;
    x[5] = 0.5;
    x[9] = 3.0;
    const auto r = solveNonNegativeLeastSquares(a, a * x);
    EXPECT_LE((r.x - x).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(NonNegativeLeastSquares, StopsEarlyWithFewColumns) {
    const Eigen::MatrixXd a = randomMatrix(40, 12, 3);
    const Eigen::VectorXd b = randomMatrix(40, 1, 4);
    int calls = 0;
    const auto r = solveNonNegativeLeastSquares(a, b, [&](const Eigen::VectorXd&) { return ++calls == 2; });
    EXPECT_TRUE(r.stoppedEarly);
    EXPECT_EQ(r.columnsEntered, 2);
    EXPECT_LE((r.x.array() > 0.0).count(), 2);
    EXPECT_GE(r.x.minCoeff(), 0.0);
}
