#include "contact/wheel_load_solver.h"

#include <gtest/gtest.h>

#include <cmath>

using trackbed::contact::WheelLoadSolver;

namespace {
// Zhai's worn-tread contact constant for R = 0.42 m (docs/reference/contact-tables.md §1.3).
constexpr double kG = 4.2649e-8;
}

TEST(WheelLoadSolver, RigidTrackIsHertzItself) {
    // No track compliance: P = (δ/G)^{3/2} exactly; 30 t static approach 0.1189 mm gives
    // 147.15 kN (docs/reference/contact-tables.md §1.3, 4 significant digits, so 0.1 %
    // tolerance).
    WheelLoadSolver solver;
    Eigen::VectorXd a(1), G(1), P(1);
    a << 0.1189e-3;
    G << kG;
    P << 0.0;
    solver.solve(a, Eigen::MatrixXd::Zero(1, 1), G, P);
    EXPECT_NEAR(P[0], 147.15e3, 147.15e3 * 1e-3);
}

TEST(WheelLoadSolver, SeriesSpringMatchesScalarSolution) {
    // One wheel on a spring of compliance c: δ + c P = a. Check the residual of the scalar
    // equation to 1e-9 of a (the solver tolerance is 1e-6 N on ~1e5 N).
    WheelLoadSolver solver;
    const double c = 3e-10;
    Eigen::VectorXd a(1), G(1), P(1);
    a << 0.2e-3;
    G << kG;
    P << 1e5;
    Eigen::MatrixXd C(1, 1);
    C << c;
    solver.solve(a, C, G, P);
    const double delta = kG * std::pow(P[0], 2.0 / 3.0);
    EXPECT_NEAR(delta + c * P[0], a[0], 1e-9 * a[0]);
    EXPECT_LT(P[0], std::pow(a[0] / kG, 1.5)); // softer than the rigid track
}

TEST(WheelLoadSolver, LossOfContactAndCoupling) {
    // Two wheels sharing a track: wheel 2 lifted above the rail stays at zero load even though
    // wheel 1's load deflects the track under it (coupling term pushes the rail away).
    WheelLoadSolver solver;
    Eigen::VectorXd a(2), G(2), P = Eigen::VectorXd::Zero(2);
    a << 0.2e-3, -0.05e-3;
    G << kG, kG;
    Eigen::MatrixXd C(2, 2);
    C << 3e-10, 1e-10, 1e-10, 3e-10;
    solver.solve(a, C, G, P);
    EXPECT_GT(P[0], 0.0);
    EXPECT_EQ(P[1], 0.0);
    // Symmetric wheels carry equal loads, and the shared compliance lowers both loads.
    Eigen::VectorXd b(2), Q = Eigen::VectorXd::Zero(2), Q1 = Eigen::VectorXd::Zero(1);
    b << 0.2e-3, 0.2e-3;
    solver.solve(b, C, G, Q);
    EXPECT_NEAR(Q[0], Q[1], 1e-6);
    Eigen::VectorXd b1(1), G1(1);
    b1 << 0.2e-3;
    G1 << kG;
    Eigen::MatrixXd C1(1, 1);
    C1 << 3e-10;
    solver.solve(b1, C1, G1, Q1);
    EXPECT_LT(Q[0], Q1[0]);
}
