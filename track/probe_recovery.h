// Probe recovery rows: σ (full tensor), σzz and the displacement at a point, as sparse rows
// acting on the free DOF vector.
//
// Stress at a point comes from the strain–displacement matrix B of the hexahedron containing
// it, evaluated at the point's natural coordinates (σ = D B u_e). A point on a face, edge or
// node shared by several hexahedra (for example a probe exactly on a layer interface, such as
// depth 0 = top of the bedding surface) gets the plain average over all the hexahedra that
// contain it: for σzz on a horizontal interface that is the mean of the two sides' tractions.
//
// Frame: track frame (full_model.h); the probe's point is (x, lateral, −depth).
#pragma once

#include "track/assembly.h"
#include "track/full_model.h"
#include "track/track_description.h"
#include "track/track_mesh.h"

#include <Eigen/Dense>

#include <vector>

namespace trackbed::track {

struct ProbeLocation {
    std::vector<int> elements;           ///< hexahedra containing the point
    std::vector<Eigen::Vector3d> natural; ///< the point's (ξ, η, ζ) in each
};

/// Finds every hexahedron that contains `point` (tolerance 1e-7 in natural coordinates).
ProbeLocation locatePoint(const TrackMesh& mesh, const Eigen::Vector3d& point);

/// Fills model.probeStressZZ, probeStress and probeDisplacement for model.probes.
void buildProbeRows(const TrackMesh& mesh, const TrackDescription& track, const DofMap& dofs,
                    FullModel& model);

} // namespace trackbed::track
