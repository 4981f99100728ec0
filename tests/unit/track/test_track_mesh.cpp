// The mesher and assembly on a small track: named sets and quality, the rail-seat nodes,
// static equilibrium (base reactions carry the whole load), symmetry of the response to a
// symmetric axle, and the probe on a layer interface averaging both sides.
#include "track/assembly.h"
#include "track/embankment_mesher.h"
#include "track/hexahedron_element.h"
#include "track/isotropic_elasticity.h"
#include "track/probe_recovery.h"
#include "track/static_response.h"
#include "track/track_description.h"
#include "track_text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>

using namespace trackbed::track;
using namespace trackbed::track::testing;

namespace {
TrackDescription smallTrack() { return parseTrackDescription(smallTrackText(6.0), "small.toml"); }
} // namespace

TEST(TrackMesh, SetsAndQuality) {
    const TrackDescription d = smallTrack();
    const TrackMesh mesh = buildTrackMesh(d);
    EXPECT_GT(mesh.minScaledJacobian, 0.05);
    for (const char* name : {"ballast", "bedding_surface", "bedding_underlayer", "subgrade_body",
                             "foundation", "sleeper"})
        EXPECT_FALSE(mesh.elementSets.at(name).empty()) << name;
    EXPECT_EQ(mesh.fasteners.size(), size_t(2 * d.sleeperCount()));
    // Base nodes sit at the base level; every rail seat is a sleeper-top node under its rail.
    for (int b : mesh.baseNodes) EXPECT_NEAR(mesh.nodes[b].z(), d.baseLevel(), 1e-12);
    const std::set<int> sleeperNodes(mesh.sleeperNodes.begin(), mesh.sleeperNodes.end());
    for (const auto& f : mesh.fasteners) {
        const Eigen::Vector3d seat = mesh.nodes[f.seatNode], rail = mesh.nodes[f.railNode];
        EXPECT_TRUE(sleeperNodes.count(f.seatNode));
        // Coordinates are built from the same decimal inputs: 1e-12 m is round-off.
        EXPECT_LT((seat - rail).norm(), 1e-12);
        EXPECT_NEAR(seat.x(), (f.sleeper + 0.5) * d.fastener.spacing, 1e-12);
    }
    // Rail nodes at every sleeper centre and mid-bay.
    EXPECT_EQ(mesh.rails[0].x.size(), size_t(2 * d.sleeperCount() + 1));
}

TEST(TrackMesh, StaticAxleIsInEquilibriumAndSymmetric) {
    const TrackDescription d = smallTrack();
    const double x = 3.3, wheel = 150e3;
    std::vector<ProbePoint> probes = {{0.0, 0.0, x, "c"},
                                      {0.7, d.rail.lateralPosition, x, "l"},
                                      {0.7, -d.rail.lateralPosition, x, "r"}};
    const TrackMesh mesh = buildTrackMesh(d);
    const FullModel model = assembleFullModel(mesh, d, probes);
    const Eigen::VectorXd f = wheelLoadVector(model, {{0, x, wheel}, {1, x, wheel}});
    const Eigen::VectorXd u = solveStatic(model, f);
    // Residual of the solve, relative to the load.
    EXPECT_LT((model.stiffness * u - f).norm(), 1e-8 * f.norm());
    // Symmetric axle: the two rails deflect alike (round-off of a 1e4-DOF solve).
    const double wl = railVerticalDisplacement(model, 0, x, u);
    const double wr = railVerticalDisplacement(model, 1, x, u);
    EXPECT_LT(wl, 0.0);
    EXPECT_NEAR(wl, wr, 1e-8 * std::fabs(wl));
    const Eigen::VectorXd s = model.probeStressZZ * u;
    EXPECT_LT(s[0], 0.0); // compression under the track
    EXPECT_NEAR(s[1], s[2], 1e-7 * std::fabs(s[1]));
    // Equilibrium: the fixed base carries the whole load. The base reactions are the element
    // forces K_e u_e of the hexahedra touching the base, summed at the base nodes' z DOFs.
    const DofMap dofs = numberDofs(mesh);
    std::vector<char> isBase(mesh.nodes.size(), 0);
    for (int n : mesh.baseNodes) isBase[n] = 1;
    double reaction = 0.0;
    for (const auto& h : mesh.hexahedra) {
        bool touches = false;
        for (int v : h.nodes) touches = touches || isBase[v];
        if (!touches) continue;
        HexNodes xe;
        Eigen::Matrix<double, 24, 1> ue;
        for (int a = 0; a < 8; ++a) {
            xe.row(a) = mesh.nodes[h.nodes[a]].transpose();
            for (int c = 0; c < 3; ++c) {
                const int dof = dofs.nodeDofs[h.nodes[a]][c];
                ue[3 * a + c] = dof < 0 ? 0.0 : u[dof];
            }
        }
        const Eigen::Matrix<double, 24, 1> fe =
            hexStiffness(xe, isotropicElasticity(layerMaterial(d, h.layer))) * ue;
        for (int a = 0; a < 8; ++a)
            if (isBase[h.nodes[a]]) reaction += fe[3 * a + 2];
    }
    // K u at the base DOFs is the support's force on the model: upward, equal to the applied
    // 2P (gravity is not modelled). 1e-6 relative: round-off of the solve and of summing
    // ~1e3 element forces.
    EXPECT_NEAR(reaction, 2 * wheel, 1e-6 * wheel);
}

TEST(TrackMesh, ProbeOnLayerInterfaceAveragesBothSides) {
    const TrackDescription d = smallTrack();
    const TrackMesh mesh = buildTrackMesh(d);
    // Depth 0.7 m (top of the bedding underlayer) under the left rail, at a plane x: the
    // point is a mesh node shared by elements of two layers.
    const std::vector<double> planes = trackMeshPlanes(d);
    const double x = planes[planes.size() / 2];
    const ProbeLocation loc = locatePoint(mesh, {x, d.rail.lateralPosition, -0.7});
    std::set<int> layers;
    for (int e : loc.elements) layers.insert(mesh.hexahedra[e].layer);
    EXPECT_EQ(loc.elements.size(), 8u);
    EXPECT_EQ(layers, (std::set<int>{kBeddingSurface, kBeddingUnderlayer}));
}

namespace {
// z of the nodes on the centreline of the first cross-section, from the ballast top down.
std::vector<double> centrelineLevels(const TrackMesh& mesh) {
    std::set<double> z;
    for (int i = 0; i < mesh.solidNodeCount; ++i) {
        const Eigen::Vector3d& p = mesh.nodes[i];
        if (p.x() == 0.0 && std::fabs(p.y()) < 1e-12) z.insert(p.z());
    }
    return {z.rbegin(), z.rend()};
}

} // namespace

TEST(TrackMesh, DefaultKeysKeepTheEarlierMesh) {
    // The heavy-haul mesh of [mesh] size_under_track 0.30, size_far 5.0, growth 1.7,
    // size_along_track 0.25 without the height keys: the mesh the track had before them.
    std::string t = withoutOptionalMeshKeys(heavyHaulText());
    t = withValue(t, "mesh", "size_under_track", "0.30");
    t = withValue(t, "mesh", "size_far", "5.0");
    t = withValue(t, "mesh", "growth", "1.7");
    t = withValue(t, "mesh", "size_along_track", "0.25");
    const TrackMesh mesh = buildTrackMesh(parseTrackDescription(t, "earlier.toml"));
    EXPECT_EQ(mesh.nodes.size(), 55802u); // solid nodes and the two rails' 135 nodes each
    EXPECT_EQ(mesh.hexahedra.size(), 45024u);
    // Rows on the centreline: 2 in the ballast, then graded by 1.7 (docs/track.md, "The mesh").
    const std::vector<double> z = centrelineLevels(mesh);
    const std::vector<double> rows = {0.175, 0.175, 0.259, 0.441, 0.852, 1.448, 2.222, 3.778, 5.0};
    ASSERT_EQ(z.size(), rows.size() + 1);
    // Row heights quoted to 1 mm.
    for (size_t i = 0; i < rows.size(); ++i) EXPECT_NEAR(z[i] - z[i + 1], rows[i], 5e-4) << "row " << i;
}

TEST(TrackMesh, HeightKeysSetTheRows) {
    const double hTop = 0.0875, g = 1.25, hMax = 0.5;
    std::string t = withoutOptionalMeshKeys(smallTrackText(6.0));
    t = withKey(t, "mesh", "height_under_track", std::to_string(hTop));
    t = withKey(t, "mesh", "height_growth", std::to_string(g));
    t = withKey(t, "mesh", "height_max", std::to_string(hMax));
    const TrackDescription d = parseTrackDescription(t, "heights.toml");
    const std::vector<double> z = centrelineLevels(buildTrackMesh(d));
    // Layer boundaries from the ballast top down; rows never cross them.
    std::vector<double> bounds = {d.ballastTop()};
    for (const Layer& l : d.layers) bounds.push_back(bounds.back() - l.thickness);
    bounds.push_back(d.baseLevel());
    for (double b : bounds)
        EXPECT_TRUE(std::any_of(z.begin(), z.end(), [b](double v) { return std::fabs(v - b) < 1e-9; })) << b;
    // Coordinates come from sums of a few decimal inputs: 1e-9 m is round-off.
    const double tol = 1e-9;
    for (size_t k = 0; k + 1 < bounds.size(); ++k) {
        std::vector<double> h;
        for (size_t i = 0; i + 1 < z.size(); ++i)
            if (z[i] <= bounds[k] + tol && z[i + 1] >= bounds[k + 1] - tol) h.push_back(z[i] - z[i + 1]);
        ASSERT_FALSE(h.empty());
        const double thickness = bounds[k] - bounds[k + 1];
        if (k == 0) {
            // Ballast: uniform rows of at most height_under_track (0.35 / 0.0875 = 4 rows).
            EXPECT_EQ(h.size(), 4u);
            for (double v : h) EXPECT_NEAR(v, thickness / 4, tol);
            continue;
        }
        // Lower bands: rows grow away from the track by at most height_growth per row.
        for (size_t i = 0; i + 1 < h.size(); ++i) {
            EXPECT_GE(h[i + 1], h[i] - tol) << "band " << k;
            EXPECT_LE(h[i + 1], g * h[i] + tol) << "band " << k;
        }
        // Up to height_max in the embankment layers (size_far in the foundation), the pieces
        // scaled to fill the band: gradedPoints drops a last piece s only when that brings the
        // sum S closer to the thickness T, so the scale T/S is below sqrt(1 + s/S) <=
        // sqrt(T / (T − s)).
        const bool foundation = k + 1 == bounds.size() - 1;
        const double cap = foundation ? d.mesh.sizeFar : hMax;
        const double bound = cap * std::sqrt(thickness / std::max(thickness - cap, 1e-12));
        for (double v : h) EXPECT_LE(v, std::min(bound, thickness) + tol) << "band " << k;
        if (!foundation && thickness > 2 * hMax) {
            EXPECT_GT(h.size(), 1u) << "band " << k;
        }
    }
}

namespace {
// Points looked up to a tolerance: sorted by x, then scanned over the nodes within tol in x.
class PointSet {
public:
    PointSet(std::vector<Eigen::Vector3d> points, double tol) : p_(std::move(points)), tol_(tol) {
        std::sort(p_.begin(), p_.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
    }
    bool contains(const Eigen::Vector3d& q) const {
        auto it = std::lower_bound(p_.begin(), p_.end(), q.x() - tol_,
                                   [](const Eigen::Vector3d& a, double x) { return a.x() < x; });
        for (; it != p_.end() && it->x() <= q.x() + tol_; ++it)
            if ((*it - q).lpNorm<Eigen::Infinity>() <= tol_) return true;
        return false;
    }

private:
    std::vector<Eigen::Vector3d> p_;
    double tol_;
};

// The points at natural coordinates {−1, 0, 1}³ of every hexahedron: the nodes of the mesh
// each hexahedron split in two along each of its directions would have.
std::vector<Eigen::Vector3d> halvingPoints(const TrackMesh& mesh) {
    std::vector<Eigen::Vector3d> out;
    Eigen::Matrix<double, 8, 1> n;
    Eigen::Matrix<double, 8, 3> dn;
    for (const Hexahedron& h : mesh.hexahedra) {
        HexNodes x;
        for (int a = 0; a < 8; ++a) x.row(a) = mesh.nodes[h.nodes[a]].transpose();
        for (int i = -1; i <= 1; ++i)
            for (int j = -1; j <= 1; ++j)
                for (int k = -1; k <= 1; ++k) {
                    hexShapeFunctions(Eigen::Vector3d(i, j, k), n, dn);
                    out.push_back(x.transpose() * n);
                }
    }
    return out;
}
} // namespace

TEST(TrackMesh, SubdivisionNestsTheMesh) {
    // The small track, and one with a narrow ballast top whose vertical core (0.45 × 2.8 =
    // 1.26 m < the sleeper's half-length 1.3 m) ends inside a column, where the side-slope map
    // has its kink.
    const std::string small = withoutOptionalMeshKeys(smallTrackText(6.0));
    for (const std::string& base : {small, withValue(small, "layers.ballast", "top_width", "2.8")}) {
        const TrackMesh coarse = buildTrackMesh(parseTrackDescription(base, "coarse.toml"));
        const TrackMesh fine =
            buildTrackMesh(parseTrackDescription(withKey(base, "mesh", "subdivide", "2"), "fine.toml"));
        const TrackMesh rows = buildTrackMesh(
            parseTrackDescription(withKey(base, "mesh", "subdivide", "[1, 1, 2]"), "rows.toml"));
        // Every hexahedron split in two along each direction (x, y, z), or along z only.
        EXPECT_EQ(fine.hexahedra.size(), 8 * coarse.hexahedra.size());
        EXPECT_EQ(rows.hexahedra.size(), 2 * coarse.hexahedra.size());
        for (const char* layer : {"ballast", "foundation", "sleeper"})
            EXPECT_EQ(fine.elementSets.at(layer).size(), 8 * coarse.elementSets.at(layer).size()) << layer;
        // Nested exactly: the fine mesh's solid nodes are the coarse hexahedra's halving
        // points, no more and no fewer, so every coarse trilinear field is a fine one.
        // Coordinates are sums of a few decimal inputs below 40 m: 1e-9 m is round-off.
        const double tol = 1e-9;
        const std::vector<Eigen::Vector3d> halves = halvingPoints(coarse);
        const PointSet fineNodes({fine.nodes.begin(), fine.nodes.begin() + fine.solidNodeCount}, tol);
        const PointSet halfPoints(halves, tol);
        int missing = 0, extra = 0;
        for (const auto& q : halves) missing += !fineNodes.contains(q);
        for (int i = 0; i < fine.solidNodeCount; ++i) extra += !halfPoints.contains(fine.nodes[i]);
        EXPECT_EQ(missing, 0);
        EXPECT_EQ(extra, 0);
        // Rails, fasteners and rail seats are those of the coarse mesh.
        EXPECT_EQ(fine.fasteners.size(), coarse.fasteners.size());
        EXPECT_EQ(fine.rails[0].x, coarse.rails[0].x);
        for (size_t f = 0; f < fine.fasteners.size(); ++f)
            EXPECT_LT((fine.nodes[fine.fasteners[f].seatNode] - coarse.nodes[coarse.fasteners[f].seatNode]).norm(),
                      tol);
        EXPECT_GT(fine.minScaledJacobian, 0.05);
    }
}
