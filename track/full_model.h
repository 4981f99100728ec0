// FullModel: the assembled full-order track–subgrade model, after boundary conditions.
// Built by the mesher + assembly (track/mesher.*, track/assembly.*); consumed by the
// static solver, the eigen solver, the Newmark reference integrator and the model reduction.
//
// Frame: track frame, x along the track in the running direction, y lateral (left positive),
// z vertical up; origin on the track centreline at the top of the bedding surface (the
// bottom of the ballast) at the model's first cross-section (x = 0). Units: SI.
//
// DOF numbering: "free" DOFs only (fixed DOFs eliminated). Solid nodes carry ux, uy, uz;
// rail beam nodes carry ux, uy, uz, θx, θy, θz (right-hand rotations about the axes).
// Rail bending in the x–z plane: the slope of the deflected rail is dw/dx = −θy.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <array>
#include <string>
#include <vector>

namespace trackbed::track {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// The free DOFs of one rail's beam nodes, in increasing x.
struct RailDofs {
    double y = 0.0;            ///< lateral position of the rail centre line (m)
    double zTop = 0.0;         ///< height of the rail beam axis (m) in the track frame
    std::vector<double> x;     ///< node positions along the track (m), strictly increasing
    std::vector<int> uz;       ///< free DOF index of the vertical displacement of each node
    std::vector<int> thetaY;   ///< free DOF index of the rotation about y of each node
    std::vector<int> uy;       ///< lateral displacement
    std::vector<int> thetaZ;   ///< rotation about z (lateral bending slope: dv/dx = +θz)
};

/// A point where stress and motion are recovered: depth below the bedding surface,
/// lateral offset and position along the track.
struct ProbePoint {
    double depth = 0.0;   ///< m below the top of the bedding surface layer (z = −depth)
    double lateral = 0.0; ///< y (m)
    double x = 0.0;       ///< along the track (m)
    std::string label;    ///< free text for reports ("centreline", "under left rail" …)
};

/// The nodes a run can write fields at (track/field_set.h); empty unless the model was built
/// with field output.
struct FieldPoints {
    std::vector<Eigen::Vector3d> points;   ///< track frame (m)
    std::vector<std::array<int, 4>> quads; ///< faces on the planes: indices into points, cyclic
    std::vector<int> quadLayer;            ///< track_mesh.h LayerId of each quad
    std::vector<std::string> layerNames;   ///< by LayerId
    double sectionX = 0.0;                 ///< x of the cross-section (m)
};

struct FullModel {
    int dofCount = 0;
    SparseMatrix stiffness; ///< K (N/m), symmetric, both triangles stored
    SparseMatrix mass;      ///< M (kg), consistent, symmetric, both triangles stored
    /// Viscous damping that is not Rayleigh: absorbing boundary dashpots and fastener
    /// dampers (N·s/m). Total damping C = α M + β K + this.
    SparseMatrix extraDamping;
    double rayleighAlpha = 0.0; ///< 1/s
    double rayleighBeta = 0.0;  ///< s
    /// > 0: constant-ratio damping ζ on every reduced coordinate instead of α M + β K
    /// (track_description.h RayleighDamping); full-order time stepping refuses it.
    double constantDampingRatio = 0.0;

    std::array<RailDofs, 2> rails; ///< [0] left rail (+y), [1] right rail (−y)

    std::vector<ProbePoint> probes;
    /// σzz at each probe = row · u (Pa, tension positive), rows: probes, cols: dofCount.
    SparseMatrix probeStressZZ;
    /// Full stress tensor at each probe: rows 6p..6p+5 = σxx, σyy, σzz, σyz, σxz, σxy (Pa).
    SparseMatrix probeStress;
    /// Strain tensor at each probe (the same point values as probeStress): rows 6p..6p+5 =
    /// εxx, εyy, εzz, γyz, γxz, γxy (engineering shear strains γ = 2ε).
    SparseMatrix probeStrain;
    /// Displacements at each probe: rows 3p..3p+2 = ux, uy, uz (m).
    SparseMatrix probeDisplacement;

    /// Field recovery at fieldPoints, built like the probes': rows 3i..3i+2 = ux, uy, uz (m);
    /// rows 6i..6i+5 = the stress tensor (Pa, tension positive, as probeStress); row i = σzz
    /// as the probes' (Pa). Empty without field output.
    FieldPoints fieldPoints;
    SparseMatrix fieldDisplacement, fieldStress, fieldStressZZ;

    /// Everything that defines the model, as text; the reduced model's cache key hashes it.
    std::string definition;
};

} // namespace trackbed::track
