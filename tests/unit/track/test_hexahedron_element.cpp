// The trilinear hexahedron: rigid-body modes carry no stress, consistent mass sums to ρV,
// and the patch test — a mesh of distorted elements reproduces a linear displacement field
// (constant strain) exactly at its interior nodes and in its stresses.
#include "track/hexahedron_element.h"

#include <Eigen/Sparse>
#include <gtest/gtest.h>

#include <array>
#include <map>

using namespace trackbed::track;

namespace {
const ElasticMaterial kSoil{1.6e8, 0.25, 2100.0};

HexNodes distortedBrick() {
    HexNodes x;
    x << 0, 0, 0, 1.1, 0.05, -0.02, 1.0, 0.9, 0.1, -0.05, 1.0, 0.0, 0.02, -0.03, 0.8, 1.05, 0.0,
        1.1, 0.95, 1.05, 0.9, 0.0, 0.95, 1.0;
    return x;
}
} // namespace

TEST(HexahedronElement, RigidBodyModesHaveNoForce) {
    const HexNodes x = distortedBrick();
    const HexMatrix k = hexStiffness(x, isotropicElasticity(kSoil));
    Eigen::Matrix<double, 24, 6> rigid = Eigen::Matrix<double, 24, 6>::Zero();
    for (int a = 0; a < 8; ++a) {
        for (int c = 0; c < 3; ++c) rigid(3 * a + c, c) = 1.0;
        const Eigen::Vector3d p = x.row(a).transpose();
        // Small rotations about x, y, z: u = θ × p.
        rigid.block<3, 1>(3 * a, 3) = Eigen::Vector3d(1, 0, 0).cross(p);
        rigid.block<3, 1>(3 * a, 4) = Eigen::Vector3d(0, 1, 0).cross(p);
        rigid.block<3, 1>(3 * a, 5) = Eigen::Vector3d(0, 0, 1).cross(p);
    }
    // Relative to ‖K‖: round-off of a 24×24 product of O(E) entries is ~1e-15 ‖K‖.
    EXPECT_LT((k * rigid).cwiseAbs().maxCoeff(), 1e-10 * k.cwiseAbs().maxCoeff());
}

TEST(HexahedronElement, ConsistentMassSumsToElementMass) {
    const HexNodes x = distortedBrick();
    const HexMatrix m = hexMass(x, kSoil.density);
    Eigen::VectorXd ux = Eigen::VectorXd::Zero(24);
    for (int a = 0; a < 8; ++a) ux[3 * a] = 1.0;
    // 2×2×2 Gauss integrates det J (a cubic in ξ) exactly, so ρV matches to round-off.
    EXPECT_NEAR(ux.dot(m * ux), kSoil.density * hexVolume(x), 1e-9 * kSoil.density);
}

TEST(HexahedronElement, PatchTestReproducesConstantStrainExactly) {
    // 2×2×2 elements on the unit cube; the interior node is moved off-centre so every element
    // is a general (non-parallelepiped) hexahedron.
    std::vector<Eigen::Vector3d> nodes;
    auto id = [](int i, int j, int k) { return i + 3 * (j + 3 * k); };
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) nodes.emplace_back(0.5 * i, 0.5 * j, 0.5 * k);
    nodes[id(1, 1, 1)] += Eigen::Vector3d(0.11, -0.07, 0.05);
    nodes[id(1, 1, 0)] += Eigen::Vector3d(0.06, 0.04, 0.0);
    std::vector<std::array<int, 8>> hexes;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i)
                hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                 id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                                 id(i, j + 1, k + 1)});
    const Matrix6d d = isotropicElasticity(kSoil);
    const int n = static_cast<int>(nodes.size()) * 3;
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
    for (const auto& h : hexes) {
        HexNodes x;
        for (int a = 0; a < 8; ++a) x.row(a) = nodes[h[a]].transpose();
        const HexMatrix ke = hexStiffness(x, d);
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b) k.block<3, 3>(3 * h[a], 3 * h[b]) += ke.block<3, 3>(3 * a, 3 * b);
    }
    // Linear field u = u0 + G p with a general (non-symmetric) gradient G.
    Eigen::Matrix3d g;
    g << 1e-3, 2e-4, -3e-4, 5e-4, -2e-3, 1e-4, -4e-4, 3e-4, 1.5e-3;
    const Eigen::Vector3d u0(1e-4, -2e-4, 3e-4);
    Eigen::VectorXd exact(n);
    for (size_t p = 0; p < nodes.size(); ++p) exact.segment<3>(3 * p) = u0 + g * nodes[p];
    // Prescribe the boundary nodes, solve for the interior one: K_ii u_i = −K_ib u_b.
    const int interior = id(1, 1, 1);
    std::vector<int> free{3 * interior, 3 * interior + 1, 3 * interior + 2};
    Eigen::Matrix3d kii;
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) kii(r, c) = k(free[r], free[c]);
        for (int c = 0; c < n; ++c)
            if (c / 3 != interior) rhs[r] -= k(free[r], c) * exact[c];
    }
    const Eigen::Vector3d ui = kii.lu().solve(rhs);
    // Exact to round-off: displacements 1e-3 m, a few digits lost in the solve.
    EXPECT_LT((ui - exact.segment<3>(3 * interior)).cwiseAbs().maxCoeff(), 1e-14);
    Eigen::VectorXd u = exact;
    u.segment<3>(3 * interior) = ui;
    // Constant stress everywhere: D times the symmetric part of G.
    Eigen::Matrix<double, 6, 1> eps;
    eps << g(0, 0), g(1, 1), g(2, 2), g(1, 2) + g(2, 1), g(0, 2) + g(2, 0), g(0, 1) + g(1, 0);
    const Eigen::Matrix<double, 6, 1> sigma = d * eps;
    for (const auto& h : hexes) {
        HexNodes x;
        Eigen::Matrix<double, 24, 1> ue;
        for (int a = 0; a < 8; ++a) {
            x.row(a) = nodes[h[a]].transpose();
            ue.segment<3>(3 * a) = u.segment<3>(3 * h[a]);
        }
        for (const Eigen::Vector3d& xi : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.7, -0.3, 0.9),
                                          Eigen::Vector3d(-1, 1, -1)}) {
            const Eigen::Matrix<double, 6, 1> s = d * hexStrainDisplacement(x, xi) * ue;
            // Stresses ~3e5 Pa; 1e-6 Pa is round-off level for these magnitudes.
            EXPECT_LT((s - sigma).cwiseAbs().maxCoeff(), 1e-6) << xi.transpose();
        }
    }
}

TEST(HexahedronElement, NaturalCoordinatesInvertTheMap) {
    const HexNodes x = distortedBrick();
    const Eigen::Vector3d xi0(0.3, -0.6, 0.45);
    Eigen::Matrix<double, 8, 1> n;
    Eigen::Matrix<double, 8, 3> dn;
    hexShapeFunctions(xi0, n, dn);
    const Eigen::Vector3d p = x.transpose() * n;
    Eigen::Vector3d xi;
    ASSERT_TRUE(hexNaturalCoordinates(x, p, xi));
    // Newton converges to 1e-12 of the element size.
    EXPECT_LT((xi - xi0).norm(), 1e-10);
}

TEST(HexahedronElement, InvertedElementHasNegativeScaledJacobian) {
    HexNodes x = distortedBrick();
    x.row(6) = Eigen::RowVector3d(0.2, 0.2, 0.1); // pushes a top corner below the bottom face
    EXPECT_LT(hexScaledJacobian(x), 0.0);
}
