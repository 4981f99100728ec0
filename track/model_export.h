// Export of the track mesh for other programs:
//  - VTK XML unstructured grid (.vtu) for ParaView: hexahedra and rail beams (lines), cell
//    data "layer" (track_mesh.h LayerId; rails 6), and on request the static displacement
//    (point data, m), the stress at each hexahedron's centre (cell data, Pa, tension +) and
//    mode shapes (point data "mode_<i>_<f>Hz", translations of each node);
//  - Abaqus-format input (.inp) that CalculiX (ccx) runs as is: nodes, C3D8 elements by
//    layer, B31 rails, SPRING2 fasteners, materials, named sets, the fixed base and a static
//    step with the given wheel loads.
// Coordinates: track frame (full_model.h), metres; node and element numbers in the .inp are
// the mesh's indices + 1.
#pragma once

#include "track/assembly.h"
#include "track/static_response.h"
#include "track/track_description.h"
#include "track/track_mesh.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace trackbed::track {

/// Optional fields of a .vtu, all in the free-DOF numbering of `dofs`.
struct VtkFields {
    Eigen::VectorXd displacement;     ///< static solution (empty: no static fields)
    Eigen::MatrixXd modes;            ///< mode shapes, one per column (M-normalised)
    Eigen::VectorXd modeFrequenciesHz; ///< their frequencies, named in the array names
};

/// Writes a .vtu (to a temporary name, then renamed).
void writeVtk(const std::string& path, const TrackMesh& mesh, const TrackDescription& track,
              const DofMap& dofs, const VtkFields& fields = {});

/// Differences of the .inp from the trackbed model, stated in the file's header: the rails are
/// B31 beams with a rectangular section of the same I_y and I_z (CalculiX expands beams into
/// solids and has no general section), the rail roll is held (fastener torsion has no
/// CalculiX spring on rotations), dampers and dashpots are left out (static step).
struct InpOptions {
    std::vector<int> printElements; ///< hexahedra whose stresses go to the .dat (*EL PRINT)
};

void writeAbaqusInput(const std::string& path, const TrackMesh& mesh,
                      const TrackDescription& track, const std::vector<WheelLoad>& loads,
                      const InpOptions& options = {});

} // namespace trackbed::track
