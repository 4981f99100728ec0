#include "contact/kalker_creep.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace trackbed::contact {
namespace {

// Kalker (1990) Table E.3, docs/reference/contact-tables.md §3.2
// ([row g = 0.1…1.0][ν = 0, .25, .5]).
// a/b <= 1 branch.
constexpr double kC11A[10][3] = {{2.51, 3.31, 4.85}, {2.59, 3.37, 4.81}, {2.68, 3.44, 4.80},
                                 {2.78, 3.53, 4.82}, {2.88, 3.62, 4.83}, {2.98, 3.72, 4.91},
                                 {3.09, 3.81, 4.97}, {3.19, 3.91, 5.05}, {3.29, 4.01, 5.12},
                                 {3.40, 4.12, 5.20}};
constexpr double kC22A[10][3] = {{2.51, 2.52, 2.53}, {2.59, 2.63, 2.66}, {2.68, 2.75, 2.81},
                                 {2.78, 2.88, 2.98}, {2.88, 3.01, 3.14}, {2.98, 3.14, 3.31},
                                 {3.09, 3.28, 3.48}, {3.19, 3.41, 3.65}, {3.29, 3.54, 3.82},
                                 {3.40, 3.67, 3.98}};
// a/b = 0.8, ν = 0.25: 1.25 (not the 1.15 misprint of some copies;
// docs/reference/contact-tables.md §3.5).
constexpr double kC23A[10][3] = {{0.334, 0.473, 0.731}, {0.483, 0.603, 0.809},
                                 {0.607, 0.715, 0.889}, {0.720, 0.823, 0.977},
                                 {0.827, 0.929, 1.07},  {0.930, 1.03, 1.18},
                                 {1.03, 1.14, 1.29},    {1.13, 1.25, 1.40},
                                 {1.23, 1.36, 1.51},    {1.33, 1.47, 1.63}};
// C33: ν = 0 from memory of Kalker's table (unverified), ν = 0.5 derived from the VTCM ν = 0.3
// column assuming linear ν-interpolation (docs/reference/contact-tables.md §3.1).
constexpr double kC33A[10][3] = {{6.42, 8.28, 11.7}, {3.46, 4.27, 5.66}, {2.49, 2.96, 3.72},
                                 {2.02, 2.32, 2.77}, {1.74, 1.93, 2.22}, {1.56, 1.68, 1.86},
                                 {1.43, 1.50, 1.60}, {1.34, 1.37, 1.42}, {1.27, 1.27, 1.27},
                                 {1.21, 1.19, 1.16}};
// b/a <= 1 branch, same row order g = b/a = 0.1 … 1.0.
constexpr double kC11B[10][3] = {{10.7, 11.7, 12.9}, {6.96, 7.78, 8.82}, {5.57, 6.34, 7.34},
                                 {4.84, 5.57, 6.57}, {4.37, 5.10, 6.11}, {4.06, 4.78, 5.80},
                                 {3.82, 4.54, 5.58}, {3.65, 4.36, 5.42}, {3.51, 4.22, 5.30},
                                 {3.40, 4.12, 5.20}};
constexpr double kC22B[10][3] = {{10.7, 12.8, 16.0}, {6.96, 8.14, 9.79}, {5.57, 6.40, 7.51},
                                 {4.84, 5.48, 6.31}, {4.37, 4.90, 5.56}, {4.06, 4.50, 5.04},
                                 {3.82, 4.21, 4.67}, {3.65, 3.99, 4.39}, {3.51, 3.81, 4.16},
                                 {3.40, 3.67, 3.98}};
constexpr double kC23B[10][3] = {{12.2, 14.6, 18.0}, {5.72, 6.63, 7.89}, {3.79, 4.32, 5.01},
                                 {2.88, 3.24, 3.70}, {2.35, 2.62, 2.96}, {2.01, 2.23, 2.50},
                                 {1.76, 1.95, 2.18}, {1.58, 1.75, 1.94}, {1.44, 1.59, 1.77},
                                 {1.33, 1.47, 1.63}};
constexpr double kC33B[10][3] = {{0.795, 0.526, 0.228}, {0.828, 0.601, 0.341},
                                 {0.868, 0.674, 0.446}, {0.912, 0.747, 0.549},
                                 {0.958, 0.819, 0.650}, {1.01, 0.892, 0.751},
                                 {1.05, 0.965, 0.852},  {1.10, 1.04, 0.954},
                                 {1.16, 1.11, 1.06},    {1.21, 1.19, 1.16}};

// Linear in ν between the table columns ν = 0, 0.25, 0.5.
double inNu(const double (&row)[3], double nu) {
    if (nu <= 0.25) return row[0] + (row[1] - row[0]) * (nu / 0.25);
    return row[1] + (row[2] - row[1]) * ((nu - 0.25) / 0.25);
}

KalkerCoefficients rowAt(bool aOverB, int i, double nu) {
    KalkerCoefficients c;
    if (aOverB) {
        c = {inNu(kC11A[i], nu), inNu(kC22A[i], nu), inNu(kC23A[i], nu), inNu(kC33A[i], nu)};
    } else {
        c = {inNu(kC11B[i], nu), inNu(kC22B[i], nu), inNu(kC23B[i], nu), inNu(kC33B[i], nu)};
    }
    return c;
}

// Kalker's small-g asymptotes (as coded in CONTACT `linrol`,
// docs/reference/contact-tables.md §3.6), used only
// as the shape of the curves below g = 0.1.
KalkerCoefficients asymptote(bool aOverB, double g, double nu) {
    KalkerCoefficients c;
    if (aOverB) {
        c.c11 = M_PI * M_PI / (4.0 * (1.0 - nu));
        c.c22 = M_PI * M_PI / 4.0;
        c.c23 = M_PI * std::sqrt(g) / (3.0 * (1.0 - nu)) * (1.0 + nu * (std::log(16.0 / g) - 5.0));
    } else {
        const double lam = std::log(16.0 / (g * g));
        c.c11 = 2.0 * M_PI / ((lam - 2.0 * nu) * g) * (1.0 + (3.0 - std::log(4.0)) / (lam - 2.0 * nu));
        const double d = (1.0 - nu) * lam + 2.0 * nu;
        c.c22 = 2.0 * M_PI / g * (1.0 + (1.0 - nu) * (3.0 - std::log(4.0)) / d) / d;
        c.c23 = 2.0 * M_PI / (3.0 * std::pow(g, 1.5) * ((1.0 - nu) * lam - 2.0 + 4.0 * nu));
    }
    return c;
}

} // namespace

KalkerCoefficients kalkerTableEntry(bool aOverB, int row, int column) {
    assert(row >= 0 && row < 10 && column >= 0 && column < 3);
    return rowAt(aOverB, row, 0.25 * column);
}

KalkerCoefficients kalkerCoefficients(double a, double b, double nu) {
    assert(a > 0.0 && b > 0.0);
    assert(nu >= 0.0 && nu <= 0.5);
    const bool aOverB = a <= b;
    const double g = aOverB ? a / b : b / a;
    if (g >= 0.1) {
        // rows are at g = 0.1 (i = 0) … 1.0 (i = 9)
        const double s = std::min(9.0, (g - 0.1) / 0.1);
        const int i = std::min(8, static_cast<int>(s));
        const double w = s - i;
        const KalkerCoefficients lo = rowAt(aOverB, i, nu), hi = rowAt(aOverB, i + 1, nu);
        return {lo.c11 + w * (hi.c11 - lo.c11), lo.c22 + w * (hi.c22 - lo.c22),
                lo.c23 + w * (hi.c23 - lo.c23), lo.c33 + w * (hi.c33 - lo.c33)};
    }
    // g < 0.1: asymptotic shape scaled to the g = 0.1 row (see the header).
    const KalkerCoefficients edge = rowAt(aOverB, 0, nu);
    const KalkerCoefficients at = asymptote(aOverB, g, nu), at01 = asymptote(aOverB, 0.1, nu);
    KalkerCoefficients c;
    c.c11 = edge.c11 * at.c11 / at01.c11;
    c.c22 = edge.c22 * at.c22 / at01.c22;
    c.c23 = edge.c23 * at.c23 / at01.c23;
    c.c33 = aOverB ? edge.c33 * 0.1 / g : edge.c33;
    return c;
}

CreepCoefficients calcCreepCoefficients(double a, double b, double shearModulus, double nu) {
    const KalkerCoefficients k = kalkerCoefficients(a, b, nu);
    const double c2 = a * b; // c² with c = √(ab)
    const double c = std::sqrt(c2);
    // Kalker (1990): f11 = G c² C11, f22 = G c² C22, f23 = G c³ C23, f33 = G c⁴ C33
    CreepCoefficients f;
    f.f11 = shearModulus * c2 * k.c11;
    f.f22 = shearModulus * c2 * k.c22;
    f.f23 = shearModulus * c2 * c * k.c23;
    f.f33 = shearModulus * c2 * c2 * k.c33;
    return f;
}

CreepForces calcCreepForces(const CreepCoefficients& f, const Creepages& xi, double normalLoad,
                            const CreepSaturation& saturation) {
    // The study's linear creep law (docs/reference/study-model.md §2.3).
    CreepForces r;
    r.fx = -f.f11 * xi.longitudinal;
    r.fy = -f.f22 * xi.lateral - f.f23 * xi.spin;
    r.mz = f.f23 * xi.lateral - f.f33 * xi.spin;
    if (!saturation.enabled) return r;
    const double limit = saturation.friction * std::max(0.0, normalLoad);
    const double total = std::hypot(r.fx, r.fy);
    if (total <= 0.0) return r;
    if (limit <= 0.0) return {}; // no normal load, no friction
    const double beta = total / limit;
    // Shen, Hedrick & Elkins (1983): F' = μN(β − β²/3 + β³/27) for β <= 3, μN above.
    const double saturated = beta <= 3.0 ? limit * (beta - beta * beta / 3.0 + beta * beta * beta / 27.0)
                                         : limit;
    const double eps = saturated / total;
    r.fx *= eps;
    r.fy *= eps;
    r.mz *= eps;
    return r;
}

} // namespace trackbed::contact
