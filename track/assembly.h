// Sparse assembly of the full-order model: DOF numbering with the fixed base eliminated,
// stiffness and consistent mass of the hexahedra and rail beams, fastener springs,
// Rayleigh coefficients, fastener dampers and Lysmer–Kuhlemeyer dashpots on the cut faces
// (in FullModel::extraDamping), the rails' DOF tables and the probe recovery rows.
//
// Frame: track frame (full_model.h). Units: SI.
#pragma once

#include "track/full_model.h"
#include "track/track_description.h"
#include "track/track_mesh.h"

#include <array>
#include <vector>

namespace trackbed::track {

/// Free DOF index of every node's components (ux, uy, uz, θx, θy, θz); −1 for a fixed DOF or
/// one the node does not have (solid nodes have no rotations). Numbered node by node in node
/// order, so the numbering is a pure function of the mesh.
struct DofMap {
    std::vector<std::array<int, 6>> nodeDofs;
    int count = 0;
};

DofMap numberDofs(const TrackMesh& mesh);

/// The material of a layer id (track_mesh.h LayerId).
ElasticMaterial layerMaterial(const TrackDescription& track, int layer);

/// Assembles the FullModel of a mesh built from `track`; `probes` get recovery rows.
/// Throws InputError if a probe lies outside the solid part of the model.
FullModel assembleFullModel(const TrackMesh& mesh, const TrackDescription& track,
                            const std::vector<ProbePoint>& probes);

/// Mesh + assembly in one call: what the reduction and the coupled run use.
FullModel buildFullModel(const TrackDescription& track, const std::vector<ProbePoint>& probes);

} // namespace trackbed::track
