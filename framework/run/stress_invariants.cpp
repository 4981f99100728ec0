#include "framework/run/stress_invariants.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace trackbed {

double PrincipalValues::octahedralShear() const {
    const double a = first - second, b = second - third, c = third - first;
    return std::sqrt(a * a + b * b + c * c) / 3.0;
}

PrincipalValues principalValues(const std::array<double, 6>& v, bool engineeringShear) {
    const double h = engineeringShear ? 0.5 : 1.0;
    Eigen::Matrix3d t;
    t << v[0], h * v[5], h * v[4],
         h * v[5], v[1], h * v[3],
         h * v[4], h * v[3], v[2];
    // Jacobi-free: a 3 × 3 symmetric solve to working precision (Eigen's tridiagonal QR).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(t, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d e = solver.eigenvalues(); // increasing
    return {e[2], e[1], e[0]};
}

} // namespace trackbed
