// A small stand-in for the mesher's FullModel, built by hand so the reduction can be tested
// on its own: two Euler–Bernoulli rails (uz, θy per node, consistent mass) on fastener
// spring–dampers over half-sleeper masses, resting on ballast springs on a 3D lattice of
// point masses joined by axial and face-diagonal springs (an elastic "soil" with a dense
// spectrum), fixed at the base, with viscous dashpots on the cut faces.
//
// Frame: track frame (x along the track, y left, z up; z = 0 at the top of the lattice, the
// "bedding surface"). SI units.
#pragma once

#include "track/full_model.h"

namespace trackbed::track::testing {

struct SmallTrackSettings {
    double length = 9.6;          ///< m (multiple of the sleeper spacing)
    double sleeperSpacing = 0.6;  ///< m; also the lattice spacing
    int railElementsPerSpacing = 2;
    int latticeWidth = 7;         ///< nodes across (spacing = sleeperSpacing)
    int latticeDepth = 4;         ///< free node layers below the surface (base layer fixed)
    bool absorbingFaces = true;
    unsigned seed = 7;            ///< ±5 % random lattice masses: no repeated eigenvalues
};

/// Probes: under the left rail and on the centreline at mid-length, at the depths of the
/// lattice's vertical springs (stress = spring force / tributary area).
FullModel makeSmallTrackModel(const SmallTrackSettings& settings = {});

} // namespace trackbed::track::testing
