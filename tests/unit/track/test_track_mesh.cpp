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

#include <cmath>
#include <set>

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
