// The field set and its recovery rows; see field_set.h.
#include "track/field_set.h"

#include "track/embankment_mesher.h"
#include "track/probe_recovery.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace trackbed::track {

namespace {

// Nodes closer than this (m) lie on one plane: the mesher places the nodes of a plane or a
// column at one computed coordinate, so their spread is round-off (1e-15 m), far below it.
constexpr double kOnPlane = 1e-6;

double nearestValue(const std::vector<double>& values, double target) {
    double best = values.front();
    for (double v : values)
        if (std::abs(v - target) < std::abs(best - target)) best = v;
    return best;
}

// The faces of a hexahedron in its node order (hexahedron_element.h, VTK_HEXAHEDRON), each
// cyclic.
constexpr int kHexFaces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

} // namespace

std::string FieldSetSpec::describe() const {
    std::ostringstream s;
    s.precision(17);
    s << "fields=centreline and left-rail planes, section at the first probe\nfieldHalfLength="
      << halfLength << "\n";
    return s.str();
}

FieldPoints selectFieldPoints(const TrackMesh& mesh, const TrackDescription& track,
                              const std::vector<ProbePoint>& probes, const FieldSetSpec& spec) {
    FieldPoints out;
    out.layerNames.assign(mesh.layerNames.begin(), mesh.layerNames.end());
    const double target = probes.empty() ? 0.5 * track.modelLength : probes.front().x;
    out.sectionX = nearestValue(trackMeshPlanes(track), target);
    std::vector<double> ys;
    for (int n = 0; n < mesh.solidNodeCount; ++n) ys.push_back(mesh.nodes[n].y());
    const double yCentre = nearestValue(ys, 0.0);
    const double yRail = nearestValue(ys, track.rail.lateralPosition);

    // Plane membership of every solid node: bit 0 centreline, 1 rail, 2 section.
    std::vector<int> planes(mesh.nodes.size(), 0);
    std::vector<int> index(mesh.nodes.size(), -1);
    for (int n = 0; n < mesh.solidNodeCount; ++n) {
        const Eigen::Vector3d& p = mesh.nodes[n];
        const bool window = std::abs(p.x() - out.sectionX) <= spec.halfLength + kOnPlane;
        if (window && std::abs(p.y() - yCentre) < kOnPlane) planes[n] |= 1;
        if (window && std::abs(p.y() - yRail) < kOnPlane) planes[n] |= 2;
        if (std::abs(p.x() - out.sectionX) < kOnPlane) planes[n] |= 4;
        if (planes[n] != 0) {
            index[n] = static_cast<int>(out.points.size());
            out.points.push_back(p);
        }
    }
    // The faces whose four nodes lie on one plane, each once.
    std::set<std::array<int, 4>> seen;
    for (const Hexahedron& h : mesh.hexahedra) {
        for (const auto& f : kHexFaces) {
            int common = 7;
            for (int a : f) common &= planes[h.nodes[a]];
            if (common == 0) continue;
            std::array<int, 4> quad, key;
            for (int k = 0; k < 4; ++k) quad[k] = index[h.nodes[f[k]]];
            key = quad;
            std::sort(key.begin(), key.end());
            if (!seen.insert(key).second) continue;
            out.quads.push_back(quad);
            out.quadLayer.push_back(h.layer);
        }
    }
    return out;
}

void buildFieldRows(const TrackMesh& mesh, const TrackDescription& track, const DofMap& dofs,
                    const FieldSetSpec& spec, FullModel& model) {
    model.fieldPoints = selectFieldPoints(mesh, track, model.probes, spec);
    // A probe on each node: the same recovery as the probes', so a probe that lies on a field
    // node reads what the field shows there.
    FullModel onNodes;
    for (const Eigen::Vector3d& p : model.fieldPoints.points)
        onNodes.probes.push_back({-p.z(), p.y(), p.x(), ""});
    buildProbeRows(mesh, track, dofs, onNodes);
    model.fieldDisplacement = std::move(onNodes.probeDisplacement);
    model.fieldStress = std::move(onNodes.probeStress);
    model.fieldStressZZ = std::move(onNodes.probeStressZZ);
}

FullModel buildFullModelWithFields(const TrackDescription& track,
                                   const std::vector<ProbePoint>& probes,
                                   const FieldSetSpec& spec) {
    const TrackMesh mesh = buildTrackMesh(track);
    FullModel model = assembleFullModel(mesh, track, probes);
    if (spec.enabled) buildFieldRows(mesh, track, numberDofs(mesh), spec, model);
    return model;
}

} // namespace trackbed::track
