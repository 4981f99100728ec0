// See small_track_model.h.
#include "small_track_model.h"

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

namespace trackbed::track::testing {

namespace {

// Properties of the stand-in (orders of magnitude of the study's Table 2,
// docs/reference/study-model.md §4; exact values do not matter for a reduced-versus-full
// comparison).
constexpr double railE = 2.06e11, railI = 3.217e-5, railRhoA = 60.64; // 60 kg/m rail
constexpr double fastenerK = 6.0e7, fastenerC = 5.0e4;
constexpr double halfSleeperMass = 170.0;
constexpr double ballastK = 1.2e8;
constexpr double soilE = 1.5e8, soilNu = 0.3, soilRho = 1900.0;

struct Builder {
    std::vector<Eigen::Triplet<double>> k, m, c;
    int next = 0;
    int dof() { return next++; }
    void spring(std::vector<Eigen::Triplet<double>>& t, int a, int b, double s) {
        // b < 0: grounded.
        t.emplace_back(a, a, s);
        if (b >= 0) {
            t.emplace_back(b, b, s);
            t.emplace_back(a, b, -s);
            t.emplace_back(b, a, -s);
        }
    }
    // Spring along unit direction e between two 3-DOF nodes (−1 entries = fixed DOFs).
    void axial(const int* a, const int* b, const Eigen::Vector3d& e, double s) {
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const double v = s * e[i] * e[j];
                if (v == 0.0) continue;
                if (a[i] >= 0 && a[j] >= 0) k.emplace_back(a[i], a[j], v);
                if (b[i] >= 0 && b[j] >= 0) k.emplace_back(b[i], b[j], v);
                if (a[i] >= 0 && b[j] >= 0) k.emplace_back(a[i], b[j], -v);
                if (b[i] >= 0 && a[j] >= 0) k.emplace_back(b[i], a[j], -v);
            }
    }
};

} // namespace

FullModel makeSmallTrackModel(const SmallTrackSettings& s) {
    Builder b;
    std::mt19937 rng(s.seed);
    std::uniform_real_distribution<double> jitter(0.95, 1.05);
    const double h = s.sleeperSpacing;
    const int nx = static_cast<int>(std::lround(s.length / h)) + 1;
    const int ny = s.latticeWidth, nz = s.latticeDepth;
    const double y0 = -0.5 * (ny - 1) * h;

    // Lattice nodes (i, j, l): l = 0 surface … nz − 1, base layer l = nz fixed.
    std::vector<std::array<int, 3>> node(nx * ny * (nz + 1), {-1, -1, -1});
    auto id = [&](int i, int j, int l) { return (l * ny + j) * nx + i; };
    for (int l = 0; l < nz; ++l)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                auto& d = node[id(i, j, l)];
                for (int c = 0; c < 3; ++c) d[c] = b.dof();
                const double mass = soilRho * h * h * h * jitter(rng);
                for (int c = 0; c < 3; ++c) b.m.emplace_back(d[c], d[c], mass);
            }
    // Axial springs k = E h (a cube of side h under uniaxial strain), face diagonals give
    // shear stiffness; ν only enters through this split (a lattice is not a continuum).
    const double kAxial = soilE * h * (1.0 - soilNu);
    const double kDiag = 0.5 * soilE * h * soilNu * 2.0;
    const int dirs[9][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {-1, 0, 1},
                            {0, 1, 1}, {0, -1, 1}, {1, 1, 0}, {-1, 1, 0}};
    for (int l = 0; l <= nz; ++l)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                for (int d = 0; d < 9; ++d) {
                    const int i2 = i + dirs[d][0], j2 = j + dirs[d][1], l2 = l + dirs[d][2];
                    if (i2 < 0 || i2 >= nx || j2 < 0 || j2 >= ny || l2 > nz) continue;
                    if (l == nz && l2 == nz) continue; // both fixed
                    Eigen::Vector3d e(dirs[d][0], dirs[d][1], -dirs[d][2]);
                    const double len = e.norm();
                    e /= len;
                    b.axial(node[id(i, j, l)].data(), node[id(i2, j2, l2)].data(), e,
                            d < 3 ? kAxial : kDiag / len);
                }
    // Absorbing dashpots (Lysmer–Kuhlemeyer: c = ρ c_p A normal, ρ c_s A tangential) on the
    // cut faces x = 0, x = L, y = ±.
    if (s.absorbingFaces) {
        const double G = soilE / (2 * (1 + soilNu));
        const double lam = soilE * soilNu / ((1 + soilNu) * (1 - 2 * soilNu));
        const double cp = std::sqrt((lam + 2 * G) / soilRho), cs = std::sqrt(G / soilRho);
        for (int l = 0; l < nz; ++l)
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i) {
                    const auto& d = node[id(i, j, l)];
                    const bool xFace = (i == 0 || i == nx - 1), yFace = (j == 0 || j == ny - 1);
                    if (!xFace && !yFace) continue;
                    const double A = h * h;
                    b.c.emplace_back(d[0], d[0], soilRho * (xFace ? cp : cs) * A);
                    b.c.emplace_back(d[1], d[1], soilRho * (yFace ? cp : cs) * A);
                    b.c.emplace_back(d[2], d[2], soilRho * cs * A);
                }
    }

    FullModel full;
    const double railY[2] = {0.75, -0.75};
    const int ne = (nx - 1) * s.railElementsPerSpacing;
    const double le = s.length / ne;
    for (int r = 0; r < 2; ++r) {
        RailDofs& rail = full.rails[r];
        rail.y = railY[r];
        rail.zTop = 0.55;
        for (int e = 0; e <= ne; ++e) {
            rail.x.push_back(e * le);
            rail.uz.push_back(b.dof());
            rail.thetaY.push_back(b.dof());
        }
        // Euler–Bernoulli element in (w, w'); θy = −w' flips the sign of rotation rows.
        // Przemieniecki eq. 5.80 (stiffness) and 11.x consistent mass.
        Eigen::Matrix4d ke, me;
        const double L = le;
        ke << 12, 6 * L, -12, 6 * L, 6 * L, 4 * L * L, -6 * L, 2 * L * L, -12, -6 * L, 12, -6 * L,
            6 * L, 2 * L * L, -6 * L, 4 * L * L;
        ke *= railE * railI / (L * L * L);
        me << 156, 22 * L, 54, -13 * L, 22 * L, 4 * L * L, 13 * L, -3 * L * L, 54, 13 * L, 156,
            -22 * L, -13 * L, -3 * L * L, -22 * L, 4 * L * L;
        me *= railRhoA * L / 420.0;
        const Eigen::Vector4d sign(1, -1, 1, -1);
        ke = sign.asDiagonal() * ke * sign.asDiagonal();
        me = sign.asDiagonal() * me * sign.asDiagonal();
        for (int e = 0; e < ne; ++e) {
            const int d[4] = {rail.uz[e], rail.thetaY[e], rail.uz[e + 1], rail.thetaY[e + 1]};
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) {
                    b.k.emplace_back(d[i], d[j], ke(i, j));
                    b.m.emplace_back(d[i], d[j], me(i, j));
                }
        }
        // Sleeper seats at every sleeper spacing: fastener → half sleeper → ballast → lattice.
        const int j = static_cast<int>(std::lround((railY[r] - y0) / h));
        for (int i = 0; i < nx; ++i) {
            const int railNode = i * s.railElementsPerSpacing;
            const int sleeper = b.dof();
            b.m.emplace_back(sleeper, sleeper, halfSleeperMass);
            b.spring(b.k, rail.uz[railNode], sleeper, fastenerK);
            b.spring(b.c, rail.uz[railNode], sleeper, fastenerC);
            b.spring(b.k, sleeper, node[id(i, j, 0)][2], ballastK);
        }
    }

    const int n = b.next;
    full.dofCount = n;
    full.stiffness.resize(n, n);
    full.stiffness.setFromTriplets(b.k.begin(), b.k.end());
    full.mass.resize(n, n);
    full.mass.setFromTriplets(b.m.begin(), b.m.end());
    full.extraDamping.resize(n, n);
    full.extraDamping.setFromTriplets(b.c.begin(), b.c.end());
    // Rayleigh damping of about 2 % at 10 and 100 Hz.
    const double w1 = 2 * M_PI * 10, w2 = 2 * M_PI * 100, zeta = 0.02;
    full.rayleighAlpha = 2 * zeta * w1 * w2 / (w1 + w2);
    full.rayleighBeta = 2 * zeta / (w1 + w2);

    // Probes: stress of the vertical spring below lattice layer l (between l and l + 1),
    // σ = k (u_lower − u_upper)·(−1)… tension positive: stretched when the upper node moves
    // up relative to the lower: σ = kAxial (uz_upper − uz_lower) / h².
    const int iMid = nx / 2;
    const int jLeft = static_cast<int>(std::lround((railY[0] - y0) / h)), jCentre = ny / 2;
    std::vector<Eigen::Triplet<double>> ts, tst, tstrain, td;
    int p = 0;
    for (int j : {jLeft, jCentre})
        for (int l = 0; l < nz; ++l) {
            ProbePoint probe;
            probe.depth = (l + 0.5) * h;
            probe.lateral = y0 + j * h;
            probe.x = iMid * h;
            probe.label = (j == jLeft ? "under left rail" : "centreline");
            full.probes.push_back(probe);
            const int up = node[id(iMid, j, l)][2], down = node[id(iMid, j, l + 1)][2];
            const double f = kAxial / (h * h);
            // Its strain: the spring's elongation over the layer height.
            ts.emplace_back(p, up, f);
            tst.emplace_back(6 * p + 2, up, f);
            tstrain.emplace_back(6 * p + 2, up, 1.0 / h);
            if (down >= 0) {
                ts.emplace_back(p, down, -f);
                tst.emplace_back(6 * p + 2, down, -f);
                tstrain.emplace_back(6 * p + 2, down, -1.0 / h);
            }
            for (int c = 0; c < 3; ++c) td.emplace_back(3 * p + c, node[id(iMid, j, l)][c], 1.0);
            ++p;
        }
    full.probeStressZZ.resize(p, n);
    full.probeStressZZ.setFromTriplets(ts.begin(), ts.end());
    full.probeStress.resize(6 * p, n);
    full.probeStress.setFromTriplets(tst.begin(), tst.end());
    full.probeStrain.resize(6 * p, n);
    full.probeStrain.setFromTriplets(tstrain.begin(), tstrain.end());
    full.probeDisplacement.resize(3 * p, n);
    full.probeDisplacement.setFromTriplets(td.begin(), td.end());

    std::ostringstream def;
    def << "small-track-test length=" << s.length << " spacing=" << h
        << " railElements=" << s.railElementsPerSpacing << " width=" << ny << " depth=" << nz
        << " absorbing=" << s.absorbingFaces << " seed=" << s.seed;
    full.definition = def.str();
    return full;
}

} // namespace trackbed::track::testing
