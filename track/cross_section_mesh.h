// CrossSectionMesh: the 2D quadrilateral mesh of the embankment's cross-section in the y–z
// plane (track frame: y left, z up, z = 0 at the top of the bedding surface), which the
// mesher extrudes along x; and the sleeper's own cross-section on top of the ballast.
//
// Structure: each layer is a band of rows × columns. Columns near the centreline stay
// vertical; the outer ones fan out to follow the side slope (1:n). The next layer down
// inherits the columns of the band above and adds shoulder columns out to its own top edge,
// graded coarser away from the track; the foundation adds columns out to its full width.
#pragma once

#include "track/track_description.h"

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace trackbed::track {

struct CrossSectionQuad {
    /// a (y−, z−), b (y+, z−), c (y+, z+), d (y−, z+): counter-clockwise seen from +x.
    std::array<int, 4> nodes;
    int layer = 0;
};

struct CrossSectionMesh {
    std::vector<Eigen::Vector2d> nodes; ///< (y, z)
    std::vector<CrossSectionQuad> quads;
    std::vector<int> baseNodes;         ///< bottom row of the foundation
    std::vector<int> leftEdgeQuads;     ///< foundation quads whose a–d edge is at y = −W/2
    std::vector<int> rightEdgeQuads;    ///< foundation quads whose b–c edge is at y = +W/2

    // The sleeper's cross-section: its nodes are either ballast-top nodes of this mesh
    // (sleeperShared[i] ≥ 0, the node id) or its own (−1).
    std::vector<Eigen::Vector2d> sleeperNodes;
    std::vector<int> sleeperShared;
    std::vector<CrossSectionQuad> sleeperQuads; ///< node indices into sleeperNodes
    std::vector<int> sleeperTopRow;             ///< sleeperNodes indices along the top, y ascending
};

CrossSectionMesh buildCrossSectionMesh(const TrackDescription& track);

} // namespace trackbed::track
