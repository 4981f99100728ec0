// Probe recovery rows: σ (full tensor), σzz and the displacement at a point, as sparse rows
// acting on the free DOF vector.
//
// The full stress tensor at a point comes from the strain–displacement matrix B of the
// hexahedron containing it, evaluated at the point's natural coordinates (σ = D B u_e); a
// point on a face, edge or node shared by several hexahedra gets the plain average over them.
// σzz, the probes' main output, is recovered differently: a trilinear hexahedron's εzz is
// constant through its height, so point values would be a staircase in depth. σzz is taken at
// the mid-height of the element holding the point and of its vertical neighbour on the
// point's side, and interpolated linearly in z between them (σzz, the traction on horizontal
// planes, is continuous across layer interfaces). Row 2 of a probe's tensor is therefore the
// point value, not the probe's σzz.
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

/// Fills model.probeStressZZ, probeStress, probeStrain and probeDisplacement for model.probes.
void buildProbeRows(const TrackMesh& mesh, const TrackDescription& track, const DofMap& dofs,
                    FullModel& model);

} // namespace trackbed::track
