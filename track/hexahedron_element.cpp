#include "track/hexahedron_element.h"

#include <algorithm>
#include <cmath>

namespace trackbed::track {

namespace {
const double kCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                              {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
// Two-point Gauss–Legendre abscissa 1/√3 (weights 1).
const double kGauss = 0.57735026918962576451;

template <class F> void forEachGaussPoint(F&& f) {
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i)
                f(Eigen::Vector3d((2 * i - 1) * kGauss, (2 * j - 1) * kGauss, (2 * k - 1) * kGauss));
}

// Cartesian derivatives dN/dx (8×3) and det J at ξ.
double cartesianDerivatives(const HexNodes& x, const Eigen::Vector3d& xi,
                            Eigen::Matrix<double, 8, 3>& dndx) {
    Eigen::Matrix<double, 8, 1> n;
    Eigen::Matrix<double, 8, 3> dn;
    hexShapeFunctions(xi, n, dn);
    const Eigen::Matrix3d jac = dn.transpose() * x; // J(i,j) = ∂x_j/∂ξ_i
    const double det = jac.determinant();
    dndx = dn * jac.inverse().transpose();
    return det;
}

HexStrainMatrix strainMatrix(const Eigen::Matrix<double, 8, 3>& d) {
    HexStrainMatrix b = HexStrainMatrix::Zero();
    for (int a = 0; a < 8; ++a) {
        const double dx = d(a, 0), dy = d(a, 1), dz = d(a, 2);
        b(0, 3 * a) = dx;
        b(1, 3 * a + 1) = dy;
        b(2, 3 * a + 2) = dz;
        b(3, 3 * a + 1) = dz; // γyz = ∂uy/∂z + ∂uz/∂y
        b(3, 3 * a + 2) = dy;
        b(4, 3 * a) = dz;     // γxz
        b(4, 3 * a + 2) = dx;
        b(5, 3 * a) = dy;     // γxy
        b(5, 3 * a + 1) = dx;
    }
    return b;
}
} // namespace

void hexShapeFunctions(const Eigen::Vector3d& xi, Eigen::Matrix<double, 8, 1>& n,
                       Eigen::Matrix<double, 8, 3>& dn) {
    for (int a = 0; a < 8; ++a) {
        const double fx = 1 + kCorner[a][0] * xi[0];
        const double fy = 1 + kCorner[a][1] * xi[1];
        const double fz = 1 + kCorner[a][2] * xi[2];
        n[a] = 0.125 * fx * fy * fz;
        dn(a, 0) = 0.125 * kCorner[a][0] * fy * fz;
        dn(a, 1) = 0.125 * kCorner[a][1] * fx * fz;
        dn(a, 2) = 0.125 * kCorner[a][2] * fx * fy;
    }
}

HexMatrix hexStiffness(const HexNodes& x, const Matrix6d& d) {
    HexMatrix k = HexMatrix::Zero();
    forEachGaussPoint([&](const Eigen::Vector3d& xi) {
        Eigen::Matrix<double, 8, 3> dndx;
        const double det = cartesianDerivatives(x, xi, dndx);
        const HexStrainMatrix b = strainMatrix(dndx);
        k.noalias() += b.transpose() * (d * b) * det;
    });
    return k;
}

HexMatrix hexMass(const HexNodes& x, double rho) {
    HexMatrix m = HexMatrix::Zero();
    forEachGaussPoint([&](const Eigen::Vector3d& xi) {
        Eigen::Matrix<double, 8, 1> n;
        Eigen::Matrix<double, 8, 3> dn;
        hexShapeFunctions(xi, n, dn);
        const double det = (dn.transpose() * x).determinant();
        const Eigen::Matrix<double, 8, 8> nn = n * n.transpose() * (rho * det);
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b)
                for (int c = 0; c < 3; ++c) m(3 * a + c, 3 * b + c) += nn(a, b);
    });
    return m;
}

HexStrainMatrix hexStrainDisplacement(const HexNodes& x, const Eigen::Vector3d& xi) {
    Eigen::Matrix<double, 8, 3> dndx;
    cartesianDerivatives(x, xi, dndx);
    return strainMatrix(dndx);
}

bool hexNaturalCoordinates(const HexNodes& x, const Eigen::Vector3d& p, Eigen::Vector3d& xi) {
    xi.setZero();
    const double scale = (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm();
    for (int it = 0; it < 30; ++it) {
        Eigen::Matrix<double, 8, 1> n;
        Eigen::Matrix<double, 8, 3> dn;
        hexShapeFunctions(xi, n, dn);
        const Eigen::Vector3d r = x.transpose() * n - p;
        if (r.norm() < 1e-12 * scale) return true;
        const Eigen::Matrix3d jac = dn.transpose() * x;
        xi -= jac.transpose().fullPivLu().solve(r);
        if (!xi.allFinite() || xi.cwiseAbs().maxCoeff() > 10) return false;
    }
    return false;
}

double hexVolume(const HexNodes& x) {
    double v = 0;
    forEachGaussPoint([&](const Eigen::Vector3d& xi) {
        Eigen::Matrix<double, 8, 1> n;
        Eigen::Matrix<double, 8, 3> dn;
        hexShapeFunctions(xi, n, dn);
        v += (dn.transpose() * x).determinant();
    });
    return v;
}

double hexScaledJacobian(const HexNodes& x) {
    double minDet = 1e308;
    auto check = [&](const Eigen::Vector3d& xi) {
        Eigen::Matrix<double, 8, 1> n;
        Eigen::Matrix<double, 8, 3> dn;
        hexShapeFunctions(xi, n, dn);
        minDet = std::min(minDet, (dn.transpose() * x).determinant());
    };
    forEachGaussPoint(check);
    for (const auto& c : kCorner) check(Eigen::Vector3d(c[0], c[1], c[2]));
    const double mean = hexVolume(x) / 8.0;
    if (!(mean > 0)) return std::min(minDet, 0.0);
    return minDet / mean;
}

double hexAspectRatio(const HexNodes& x) {
    static const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                     {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    double lo = 1e308, hi = 0;
    for (const auto& e : edges) {
        const double l = (x.row(e[0]) - x.row(e[1])).norm();
        lo = std::min(lo, l);
        hi = std::max(hi, l);
    }
    return lo > 0 ? hi / lo : 1e308;
}

} // namespace trackbed::track
