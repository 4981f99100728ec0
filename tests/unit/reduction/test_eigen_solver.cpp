// Shift-invert eigenpairs against a dense generalized eigensolver on a small model.
#include "track/eigen_solver.h"

#include "common/input_error.h"
#include "small_track_model.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

namespace trackbed::track {
namespace {

TEST(EigenSolver, LowestPairsMatchDenseSolver) {
    testing::SmallTrackSettings s;
    s.length = 3.6;
    s.latticeWidth = 5;
    s.latticeDepth = 3;
    const FullModel full = testing::makeSmallTrackModel(s);
    const int count = 12;
    const EigenPairs pairs = lowestEigenpairs(full.stiffness, full.mass, count);
    ASSERT_EQ(pairs.omegaSquared.size(), count);

    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(
        Eigen::MatrixXd(full.stiffness), Eigen::MatrixXd(full.mass));
    for (int i = 0; i < count; ++i) {
        // Lanczos tolerance 1e-10 on 1/(λ − σ); dense LAPACK-style solve ~1e-13: 1e-8
        // relative on λ is well inside both and far below the ~1 % spacing of the
        // (randomised-mass) eigenvalues, so a skipped or duplicated pair fails.
        EXPECT_NEAR(pairs.omegaSquared[i], dense.eigenvalues()[i], 1e-8 * dense.eigenvalues()[i])
            << "pair " << i;
        const Eigen::VectorXd phi = pairs.vectors.col(i);
        // M-normalised and an eigenvector: residual small against ‖K φ‖.
        EXPECT_NEAR(phi.dot(full.mass * phi), 1.0, 1e-8);
        const Eigen::VectorXd res = full.stiffness * phi - pairs.omegaSquared[i] * (full.mass * phi);
        EXPECT_LT(res.norm(), 1e-6 * (full.stiffness * phi).norm());
    }
    EXPECT_GT(pairs.frequenciesHz()[0], 0.0);
}

TEST(EigenSolver, RefusesAShiftAboveTheSpectrumBottom) {
    testing::SmallTrackSettings s;
    s.length = 2.4;
    s.latticeWidth = 3;
    s.latticeDepth = 2;
    const FullModel full = testing::makeSmallTrackModel(s);
    EigenSettings settings;
    settings.shift = lowestEigenpairs(full.stiffness, full.mass, 3).omegaSquared[2];
    settings.shift *= 1.01; // K − σM now has negative pivots
    EXPECT_THROW(lowestEigenpairs(full.stiffness, full.mass, 3, settings), NumericalError);
}

} // namespace
} // namespace trackbed::track
