// FieldSnapshots: the optional capability of a coupling that reconstructs whole fields from
// its state, for the VTK time series of a case (--set field_output; docs/fields.md). The
// coupling states its points and cells once (fieldGeometry) and fills a FieldSample for a
// state (sampleField), after sample() at the same output time.
//
// Frame: track frame (x along the track in the running direction, y left, z up); SI units.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace SimTK {
class State;
}

namespace trackbed {

/// Where the field values lie: points and quadrilateral cells over them.
struct FieldGeometry {
    std::vector<std::array<double, 3>> points; ///< m, track frame
    std::vector<std::array<int, 4>> quads;     ///< indices into points, in cyclic order
    std::vector<int> quadLayer;                ///< the coupling's layer id of each cell
    std::vector<std::string> layerNames;       ///< names of the layer ids, by id
    std::string description;                   ///< which points, in words
};

/// The field at one time, per point of the geometry; signs as the probes' (CouplingSample).
struct FieldSample {
    double time = 0.0;
    std::vector<double> displacement; ///< 3 per point: ux, uy, uz (m), up positive
    std::vector<double> velocity;     ///< 3 per point (m/s)
    std::vector<double> acceleration; ///< 3 per point (m/s²)
    /// 6 per point (Pa), compression positive, Voigt order xx, yy, zz, yz, xz, xy.
    std::vector<double> stress;
    std::vector<double> sigmaZZ;      ///< 1 per point (Pa), compression positive: the probes' σzz
};

class FieldSnapshots {
public:
    virtual ~FieldSnapshots() = default;
    virtual FieldGeometry fieldGeometry() const = 0;
    /// The field of `state` (the state last sampled).
    virtual void sampleField(const SimTK::State& state, FieldSample& out) const = 0;
};

} // namespace trackbed
