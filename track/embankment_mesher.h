// The mesher: builds the TrackMesh (track_mesh.h) of a TrackDescription — the layered
// embankment with its side slopes on a wider foundation block, the sleepers as solid blocks
// on the ballast at the fastener spacing, the two rails' beam nodes at every sleeper centre and
// mid-bay, the fastener links and the named sets — and checks element quality.
//
// Frame: track frame (x along the track, y left, z up), origin on the centreline at the top
// of the bedding surface at x = 0. Sleeper i is centred at x = (i + ½)·spacing.
#pragma once

#include "track/track_description.h"
#include "track/track_mesh.h"

namespace trackbed::track {

/// Builds and checks the mesh. Throws InputError (naming the description file) if an element
/// is inverted or degenerate (scaled Jacobian ≤ 0.05 or aspect ratio > 100).
TrackMesh buildTrackMesh(const TrackDescription& track);

/// The x positions of the mesh's cross-section planes (sleeper edges and centres, and the
/// subdivided gaps), increasing from 0 to the model length.
std::vector<double> trackMeshPlanes(const TrackDescription& track);

} // namespace trackbed::track
