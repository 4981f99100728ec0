// A homogeneous elastic block under a uniform load q on a B × L rectangle of its surface:
// σzz under the centre against the Boussinesq rectangle solution
// (docs/reference/closed-forms.md §3.2, Holl's corner form superposed over four quarter
// rectangles), within 5 % at 0.5–3 m depth.
// Uses the project's hexahedra, assembly and probe rows on a hand-built box mesh.
#include "track/assembly.h"
#include "track/graded_spacing.h"
#include "track/static_response.h"
#include "track/track_description.h"
#include "track/track_mesh.h"
#include "tests/validation/boussinesq.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace trackbed::track;
using trackbed::validation::hollCorner;

namespace {
// Symmetric axis points: fine (h) over the loaded half-width a, graded out to `extent`.
std::vector<double> axisPoints(double a, double h, double extent, double growth) {
    std::vector<double> inner = uniformPoints(0.0, a, h);
    std::vector<double> outer = gradedPoints(a, extent, h * growth, growth, 4.0);
    std::vector<double> half = inner;
    half.insert(half.end(), outer.begin() + 1, outer.end());
    std::vector<double> all;
    for (auto it = half.rbegin(); it + 1 != half.rend(); ++it) all.push_back(-*it);
    all.insert(all.end(), half.begin(), half.end());
    return all;
}
} // namespace

TEST(BoussinesqBlock, CentreStressUnderUniformRectangle) {
    const double q = 100e3, b = 2.0, l = 2.0, h = 0.25;
    const double extent = 16.0, depth = 16.0;
    TrackMesh mesh;
    const std::vector<double> xs = axisPoints(0.5 * b, h, extent, 1.3);
    const std::vector<double> ys = axisPoints(0.5 * l, h, extent, 1.3);
    std::vector<double> zs = uniformPoints(-3.5, 0.0, h); // fine to the deepest probe
    const std::vector<double> deep = gradedPoints(-3.5, -depth, h * 1.3, 1.3, 4.0);
    zs.insert(zs.begin(), deep.rbegin(), deep.rend() - 1);
    const int nx = int(xs.size()), ny = int(ys.size()), nz = int(zs.size());
    auto id = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) mesh.nodes.emplace_back(xs[i], ys[j], zs[k]);
    for (int k = 0; k + 1 < nz; ++k)
        for (int j = 0; j + 1 < ny; ++j)
            for (int i = 0; i + 1 < nx; ++i)
                mesh.hexahedra.push_back({{id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k),
                                           id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1),
                                           id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)},
                                          kFoundation});
    mesh.solidNodeCount = int(mesh.nodes.size());
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) mesh.baseNodes.push_back(id(i, j, 0));

    // The block's material: the foundation of a description (only its material is used).
    TrackDescription track =
        readTrackDescription(std::string(TRACKBED_SOURCE_DIR) + "/tracks/heavy-haul.toml");
    track.foundation.material = {1.0e8, 0.25, 2000.0};
    track.boundaries.absorbingCutFaces = false;
    std::vector<ProbePoint> probes;
    const double depths[] = {0.5, 1.0, 1.5, 2.0, 3.0};
    for (double d : depths) probes.push_back({d, 0.0, 0.0, "centre"});
    const FullModel model = assembleFullModel(mesh, track, probes);

    // Consistent load of a uniform pressure on bilinear faces: q A / 4 per corner.
    const DofMap dofs = numberDofs(mesh);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofCount);
    for (int j = 0; j + 1 < ny; ++j)
        for (int i = 0; i + 1 < nx; ++i) {
            const double xc = 0.5 * (xs[i] + xs[i + 1]), yc = 0.5 * (ys[j] + ys[j + 1]);
            if (std::fabs(xc) > 0.5 * b || std::fabs(yc) > 0.5 * l) continue;
            const double area = (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]);
            for (int c : {id(i, j, nz - 1), id(i + 1, j, nz - 1), id(i + 1, j + 1, nz - 1), id(i, j + 1, nz - 1)})
                f[dofs.nodeDofs[c][2]] -= q * area / 4;
        }
    const Eigen::VectorXd u = solveStatic(model, f);
    const Eigen::VectorXd s = model.probeStressZZ * u;
    for (size_t p = 0; p < probes.size(); ++p) {
        const double exact = 4 * hollCorner(q, 0.5 * b, 0.5 * l, depths[p]);
        const double fe = -s[p];
        std::printf("z = %.2f m: FE %.3f kPa, Boussinesq %.3f kPa, ratio %.4f\n", depths[p],
                    fe / 1e3, exact / 1e3, fe / exact);
        // 5 % (docs/reference/acceptance-bounds.md §2.2). It covers the discretisation
        // (h = B/8) and the finite block (16 m deep on a rigid base, ±16 m wide) standing in
        // for the half-space.
        EXPECT_NEAR(fe / exact, 1.0, 0.05) << "depth " << depths[p];
    }
}
