// Kalker linear creep forces on the two wheels of a wheelset (contact/ library), from the
// wheelset's motion in the track frame and the wheel loads of this evaluation.
//
// Geometry, as the track description's [contact] table chooses (contact_model_spec.h):
// - an equivalent conical tread (conicity λ, contact angle atan λ on both wheels, rolling
//   radii r0 ± λy) on a rail head of crown radius R; the Hertz ellipse is solved once for 1 N
//   and scaled with the load (a, b ∝ P^{1/3});
// - or wheel and rail profiles: rolling radius, contact angle, contact position and
//   curvatures of each wheel looked up at the wheelset's lateral displacement
//   (contact_geometry.h), the ellipse solved at every evaluation from those curvatures.
// Frames: track frame (x along the track, y left, z up); the forces are returned in the
// track frame, applied at the contact points.
// Limits (docs/coupling.md): the normal force stays vertical, the lateral creep reactions on
// the rails are not passed to the track model (its reduced rows are vertical only), the
// alignment irregularity is not applied, and the forces act at the wheelset's fixed contact
// stations (with profiles the contact point moves by a few mm, which is not followed).
#pragma once

#include "contact/contact_geometry.h"
#include "contact/contact_model_spec.h"
#include "contact/hertz_ellipse.h"
#include "contact/kalker_creep.h"

#include <Simbody.h>

#include <memory>

namespace trackbed::track_subgrade {

/// The creep part of a [contact] table (contact_model_spec.h). Default-constructed: that
/// table's defaults (an equivalent 1:20 cone on an R300 crown, G = 8.24e10 Pa, ν = 0.25).
struct CreepSettings {
    bool enabled = true;
    double conicity = 0.0;        ///< equivalent conicity λ
    double railCrownRadius = 0.0; ///< m
    double shearModulus = 0.0;    ///< Pa, Kalker's G
    double poissonRatio = 0.0;    ///< Kalker's table column used
    contact::ElasticMaterial steel; ///< wheel and rail, for the Hertz ellipse
    contact::CreepSaturation saturation; ///< off by default
    /// The wheelset's contact geometry from profiles (built for its radius and contact
    /// spacing); null: the equivalent cone above.
    std::shared_ptr<const contact::ContactGeometryTable> profiles;

    CreepSettings() : CreepSettings(contact::ContactModelSpec{}) {}
    /// From a spec: everything but `enabled` (the caller compares the speed) and `profiles`
    /// (built per wheelset).
    explicit CreepSettings(const contact::ContactModelSpec& spec)
        : conicity(spec.conicity), railCrownRadius(spec.railCrownRadius),
          shearModulus(spec.shearModulus), poissonRatio(spec.creepPoissonRatio),
          steel(spec.steel()), saturation(spec.saturation) {}
};

/// Precomputed per wheelset: the unit-load ellipse of its wheels.
struct WheelsetCreepModel {
    CreepSettings settings;
    /// Rolling radius of the centred wheelset (m): the wheelset spins at V over it.
    double nominalRadius = 0.0;
    double halfSpacing = 0.0; ///< lateral offset of each contact point from the axle centre (m)
    contact::HertzEllipseShape ellipse; ///< equivalent cone only
};

WheelsetCreepModel makeWheelsetCreepModel(const CreepSettings& settings, double nominalRadius,
                                          double halfSpacing);

/// Creep forces and moments (track frame) on the left and right wheel.
struct WheelsetCreepForces {
    SimTK::Vec3 force[2];
    SimTK::Vec3 moment[2];
};

WheelsetCreepForces calcWheelsetCreepForces(const WheelsetCreepModel& model,
                                            const SimTK::MobilizedBody& wheelset,
                                            const SimTK::State& state, double speed,
                                            double loadLeft, double loadRight);

} // namespace trackbed::track_subgrade
