// The field set: the mesh nodes whose displacement and stress a coupled run can write as
// snapshots (docs/fields.md), and their full-order recovery rows.
//
// Which nodes: three planes of solid nodes (embankment, foundation, sleepers; not the rail
// beams), chosen so that the passing stress bulb can be seen from the side and in section at
// a bearable size (every node costs 10 recovery rows of the reduced model):
//   - the longitudinal vertical plane of the mesh column nearest the track centreline (y = 0),
//   - the longitudinal vertical plane of the mesh column nearest the left rail (+y),
//     both over |x − x_s| ≤ halfLength,
//   - the whole cross-section of the mesh plane x_s nearest the first probe's x (the model's
//     mid-length without probes).
// Cells: the hexahedron faces that lie on one of the planes (quadrilaterals).
//
// Recovery at a node: exactly the probe recovery (track/probe_recovery.h) of a probe placed
// on the node, so a probe that lies on a field node reads the same values: the displacement,
// the stress tensor (the mean over the hexahedra sharing the node) and σzz interpolated
// between element mid-heights (the probes' σzz).
//
// Frame: track frame (full_model.h); metres, Pa (tension positive, as FullModel).
#pragma once

#include "track/assembly.h"
#include "track/full_model.h"
#include "track/track_description.h"
#include "track/track_mesh.h"

#include <string>
#include <vector>

namespace trackbed::track {

/// Whether a model carries field rows, and the extent of the longitudinal planes. Part of
/// ReductionSettings (and so of the cache key) only when enabled.
struct FieldSetSpec {
    bool enabled = false;
    /// Half the length (m) of the longitudinal planes about the section. 6 m: the 12 m window
    /// holds the four wheelsets of two neighbouring wagons' bogies (5.6 m from first to last on
    /// the 30 t wagon) with 3 m to spare on each side, at 2 052 nodes on the default track
    /// (docs/fields.md, sizes); the whole 40 m planes would be three times that.
    double halfLength = 6.0;

    /// Canonical text (appended to ReductionSettings::describe when enabled).
    std::string describe() const;
};

/// The field nodes of `mesh` (FieldPoints), for probes `probes` (the section's x from the
/// first; mid-length when there is none).
FieldPoints selectFieldPoints(const TrackMesh& mesh, const TrackDescription& track,
                              const std::vector<ProbePoint>& probes, const FieldSetSpec& spec);

/// Fills model.fieldPoints, fieldDisplacement, fieldStress and fieldStressZZ.
void buildFieldRows(const TrackMesh& mesh, const TrackDescription& track, const DofMap& dofs,
                    const FieldSetSpec& spec, FullModel& model);

/// Mesh, assembly and, when spec.enabled, the field rows: what a reduction with field output
/// is built from.
FullModel buildFullModelWithFields(const TrackDescription& track,
                                   const std::vector<ProbePoint>& probes,
                                   const FieldSetSpec& spec);

} // namespace trackbed::track
