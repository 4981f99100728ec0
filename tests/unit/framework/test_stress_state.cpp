// Principal values and invariants of a probe's tensor, and rainflow counting against the
// worked example of ASTM E1049-85 (Fig. 6 and its table of counts).
#include "framework/run/rainflow_count.h"
#include "framework/run/stress_invariants.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <map>

namespace trackbed {
namespace {

// A 3 × 3 eigenvalue problem in double precision: 1e-12 relative to values of order 1.
constexpr double kTight = 1e-12;

TEST(StressInvariants, RotatedDiagonalTensorGivesItsDiagonalBack) {
    // R diag(3, 2, −1) Rᵀ for a rotation about an oblique axis: every Voigt entry non-zero.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Matrix3d t = R * Eigen::Vector3d(3.0, 2.0, -1.0).asDiagonal() * R.transpose();
    const std::array<double, 6> v{t(0, 0), t(1, 1), t(2, 2), t(1, 2), t(0, 2), t(0, 1)};
    const PrincipalValues p = principalValues(v);
    EXPECT_NEAR(p.first, 3.0, kTight);
    EXPECT_NEAR(p.second, 2.0, kTight);
    EXPECT_NEAR(p.third, -1.0, kTight);
    EXPECT_NEAR(p.deviator(), 4.0, kTight);
    EXPECT_NEAR(p.mean(), 4.0 / 3.0, kTight);
    // τ_oct = ⅓√(1 + 9 + 16)
    EXPECT_NEAR(p.octahedralShear(), std::sqrt(26.0) / 3.0, kTight);
}

TEST(StressInvariants, PureShearAndEngineeringStrain) {
    // Pure shear τ in the x–z plane: principal values ±τ, deviator 2τ.
    const PrincipalValues s = principalValues({0, 0, 0, 0, 5.0, 0});
    EXPECT_NEAR(s.first, 5.0, kTight);
    EXPECT_NEAR(s.second, 0.0, kTight);
    EXPECT_NEAR(s.third, -5.0, kTight);
    // The same entry as an engineering shear strain γxz = 2εxz: principal strains ±γ/2.
    const PrincipalValues e = principalValues({0, 0, 0, 0, 5.0, 0}, true);
    EXPECT_NEAR(e.first, 2.5, kTight);
    EXPECT_NEAR(e.first - e.third, 5.0, kTight); // γ_max = γxz
}

TEST(StressInvariants, OedometricCompression) {
    // σzz = 100, σxx = σyy = K0·100 with K0 = ν/(1−ν) = 0.5 (ν = 1/3): deviator 50.
    const PrincipalValues p = principalValues({50.0, 50.0, 100.0, 0, 0, 0});
    EXPECT_NEAR(p.first, 100.0, 1e-12 * 100);
    EXPECT_NEAR(p.deviator(), 50.0, 1e-12 * 100);
}

TEST(Rainflow, AstmE1049WorkedExample) {
    // ASTM E1049-85 Fig. 6: A…I = −2, 1, −3, 5, −1, 3, −4, 4, −2; counts by range
    // (its table for Fig. 6(e)): 3 → 0.5, 4 → 1.5, 6 → 0.5, 8 → 1.0, 9 → 0.5.
    const std::vector<double> history{-2, 1, -3, 5, -1, 3, -4, 4, -2};
    std::map<double, double> byRange;
    double total = 0.0;
    for (const RainflowCycle& c : rainflowCount(history)) {
        byRange[c.range] += c.count;
        total += c.count;
    }
    const std::map<double, double> expected{{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
    EXPECT_EQ(byRange, expected); // small integers: exact
    EXPECT_EQ(total, 4.0);
}

TEST(Rainflow, ReversalsDropIntermediatePointsAndPlateaus) {
    // 0 → 1 → 2 (one rise), plateau, → −1, → 3: reversals 0, 2, −1, 3.
    EXPECT_EQ(reversals({0, 1, 2, 2, 0, -1, 1, 3}), (std::vector<double>{0, 2, -1, 3}));
    // A passing load sampled finely: one rise and one fall, one half cycle each way.
    std::vector<double> pass;
    for (int i = 0; i <= 100; ++i) pass.push_back(std::exp(-std::pow((i - 50) / 10.0, 2)));
    const auto c = rainflowCount(pass);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_NEAR(c[0].range, 1.0 - pass.front(), 1e-15);
    EXPECT_EQ(c[0].count, 0.5);
}

} // namespace
} // namespace trackbed
