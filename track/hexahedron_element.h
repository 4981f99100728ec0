// Trilinear 8-node hexahedron (isoparametric, 2×2×2 Gauss): stiffness, consistent mass,
// strain–displacement matrix at a point, inverse mapping and Jacobian checks.
//
// Node order (the VTK / Abaqus C3D8 order): natural coordinates (ξ, η, ζ) of nodes 0..7 are
// (−−−), (+−−), (++−), (−+−), (−−+), (+−+), (+++), (−++). Coordinates are in any Cartesian
// frame (the track frame in trackbed); element DOFs are ux, uy, uz of node 0, then node 1 …
#pragma once

#include "track/isotropic_elasticity.h"

#include <Eigen/Dense>

namespace trackbed::track {

using HexNodes = Eigen::Matrix<double, 8, 3>;        ///< row i = coordinates of node i
using HexMatrix = Eigen::Matrix<double, 24, 24>;
using HexStrainMatrix = Eigen::Matrix<double, 6, 24>;

/// Shape functions N (8) and their natural derivatives dN (8×3) at ξ.
void hexShapeFunctions(const Eigen::Vector3d& xi, Eigen::Matrix<double, 8, 1>& n,
                       Eigen::Matrix<double, 8, 3>& dn);

/// K = ∫ Bᵀ D B dV (2×2×2 Gauss: exact for a parallelepiped).
HexMatrix hexStiffness(const HexNodes& nodes, const Matrix6d& elasticity);
/// Consistent mass M = ∫ ρ Nᵀ N dV (2×2×2 Gauss).
HexMatrix hexMass(const HexNodes& nodes, double density);
/// B (6×24) at natural coordinates ξ: ε = B u_e (strain order of isotropic_elasticity.h).
HexStrainMatrix hexStrainDisplacement(const HexNodes& nodes, const Eigen::Vector3d& xi);
/// Newton inversion of the isoparametric map; returns false if it does not converge.
bool hexNaturalCoordinates(const HexNodes& nodes, const Eigen::Vector3d& point,
                           Eigen::Vector3d& xi);
/// Smallest det J over the 8 Gauss points and the 8 corners, divided by the element's
/// mean det J (volume / 8): ≤ 0 means inverted or degenerate.
double hexScaledJacobian(const HexNodes& nodes);
/// Longest edge / shortest edge (12 edges).
double hexAspectRatio(const HexNodes& nodes);
double hexVolume(const HexNodes& nodes);

} // namespace trackbed::track
