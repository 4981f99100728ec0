#include "track/beam_element.h"

namespace trackbed::track {

namespace {
// Local DOF indices.
enum { UX0 = 0, UY0, UZ0, RX0, RY0, RZ0, UX1, UY1, UZ1, RX1, RY1, RZ1 };

// Adds a 4×4 bending block on (w0, r0, w1, r1) where the rotation r is +dw/dx.
void addBending(BeamMatrix& m, int w0, int r0, int w1, int r1, double sign,
                const Eigen::Matrix4d& block) {
    const int idx[4] = {w0, r0, w1, r1};
    const double s[4] = {1.0, sign, 1.0, sign};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m(idx[i], idx[j]) += s[i] * s[j] * block(i, j);
}
} // namespace

BeamMatrix beamStiffness(const RailSection& r, double l) {
    BeamMatrix k = BeamMatrix::Zero();
    const double e = r.material.youngsModulus;
    const double g = e / (2.0 * (1.0 + r.material.poissonRatio));
    const double ea = e * r.area / l, gj = g * r.torsionConstant / l;
    k(UX0, UX0) = k(UX1, UX1) = ea;
    k(UX0, UX1) = k(UX1, UX0) = -ea;
    k(RX0, RX0) = k(RX1, RX1) = gj;
    k(RX0, RX1) = k(RX1, RX0) = -gj;
    auto bending = [l](double ei) {
        const double l2 = l * l;
        const double v[16] = {12, 6 * l, -12, 6 * l, 6 * l, 4 * l2, -6 * l, 2 * l2,
                              -12, -6 * l, 12, -6 * l, 6 * l, 2 * l2, -6 * l, 4 * l2};
        return Eigen::Matrix4d(Eigen::Map<const Eigen::Matrix4d>(v) * (ei / (l2 * l)));
    };
    // x–y plane: v with θz = +dv/dx; x–z plane: w with θy = −dw/dx.
    addBending(k, UY0, RZ0, UY1, RZ1, +1.0, bending(e * r.secondMomentLateral));
    addBending(k, UZ0, RY0, UZ1, RY1, -1.0, bending(e * r.secondMomentVertical));
    return k;
}

BeamMatrix beamMass(const RailSection& r, double l) {
    BeamMatrix m = BeamMatrix::Zero();
    const double rho = r.material.density;
    const double ml = rho * r.area * l;
    m(UX0, UX0) = m(UX1, UX1) = ml / 3.0;
    m(UX0, UX1) = m(UX1, UX0) = ml / 6.0;
    const double jl = rho * (r.secondMomentVertical + r.secondMomentLateral) * l;
    m(RX0, RX0) = m(RX1, RX1) = jl / 3.0;
    m(RX0, RX1) = m(RX1, RX0) = jl / 6.0;
    const double l2 = l * l;
    const double v[16] = {156, 22 * l, 54, -13 * l, 22 * l, 4 * l2, 13 * l, -3 * l2,
                          54, 13 * l, 156, -22 * l, -13 * l, -3 * l2, -22 * l, 4 * l2};
    const Eigen::Matrix4d b = Eigen::Map<const Eigen::Matrix4d>(v) * (ml / 420.0);
    addBending(m, UY0, RZ0, UY1, RZ1, +1.0, b);
    addBending(m, UZ0, RY0, UZ1, RY1, -1.0, b);
    return m;
}

Eigen::Vector4d beamHermiteVertical(double s, double l) {
    const double t = s / l, t2 = t * t, t3 = t2 * t;
    // Hermite cubics in terms of dw/dx; θy = −dw/dx flips the slope weights.
    const double h1 = 1 - 3 * t2 + 2 * t3, h2 = l * (t - 2 * t2 + t3);
    const double h3 = 3 * t2 - 2 * t3, h4 = l * (t3 - t2);
    return Eigen::Vector4d(h1, -h2, h3, -h4);
}

} // namespace trackbed::track
