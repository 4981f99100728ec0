// Two-node 3D Euler–Bernoulli beam along the global x axis (the rails): 12 DOF, per node
// ux, uy, uz, θx, θy, θz (right-hand rotations about the track-frame axes).
// Sign convention (full_model.h): in the x–z plane dw/dx = −θy; in the x–y plane dv/dx = +θz.
// Consistent mass without rotary inertia of bending; torsional inertia ρ (I_y + I_z).
#pragma once

#include "track/track_description.h"

#include <Eigen/Dense>

namespace trackbed::track {

using BeamMatrix = Eigen::Matrix<double, 12, 12>;

/// Stiffness of an element of length L (Przemieniecki, Theory of Matrix Structural
/// Analysis, 1968, eq. 5.116, axes along the track frame).
BeamMatrix beamStiffness(const RailSection& rail, double length);
/// Consistent mass (Przemieniecki eq. 11.44 without shear and rotary-inertia terms).
BeamMatrix beamMass(const RailSection& rail, double length);
/// Cubic Hermite weights for the deflection w at s ∈ [0, L] from (w0, θy0, w1, θy1) with
/// dw/dx = −θy: w(s) = h[0] w0 + h[1] θy0 + h[2] w1 + h[3] θy1. The lateral (v, θz) weights
/// are the same with h[1], h[3] negated.
Eigen::Vector4d beamHermiteVertical(double s, double length);

} // namespace trackbed::track
