// Test systems for the winkler_beam coupling: one wheelset (a rigid body with a left and a
// right contact point) that moves along the track at a prescribed speed on an x slider and is
// free to move vertically on a z slider, pressed onto the rails by its weight and a constant
// downward force. Track frame (x along the track, y left, z up); SI units.
#pragma once

#include "framework/api/track_coupling.h"
#include "plugins/winkler_beam/winkler_beam_coupling.h"

#include <Simbody.h>

#include <cmath>
#include <memory>

namespace trackbed::winkler_beam::test_systems {

/// Rail and foundation of the size the heavy-haul track fits (docs/winkler-beam.md): CHN 75
/// rail, k = 5.4e7 N/m², c = 2.0e4 N·s/m² (ζ₀ ≈ 0.16).
inline WinklerTrack heavyHaulLikeTrack() {
    WinklerTrack t;
    t.rail.bendingStiffness = 2.11e11 * 4.489e-5;
    t.rail.massPerLength = 7791 * 96.26e-4;
    t.rail.foundationStiffness = 5.4e7;
    t.rail.foundationDamping = 2.0e4;
    t.railLateralPosition = 0.7525;
    t.modelLength = 40.2;
    return t;
}

/// Zhai's worn-tread contact constant for a 0.42 m wheel (contact/hertz_contact.h).
constexpr double kWheelRadius = 0.42;
constexpr double kGravity = 9.80665;

struct OneWheelset {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Slider carrier;  ///< along x, prescribed speed
    SimTK::MobilizedBody::Slider wheelset; ///< along z (q = upward displacement)
    WinklerBeamCoupling coupling;
    PreparedTrack prepared;
    double wheelLoad = 0.0; ///< static load per wheel (N)

    /// `mass`: the wheelset's (kg); `push`: the constant downward force on it (N); the wheelset
    /// starts at x0 and moves at `speed` (m/s) for `duration` (s); probes as given.
    OneWheelset(const WinklerTrack& track, double mass, double push, double x0, double speed,
                double duration, std::vector<ProbeSpec> probes) {
        SimTK::Force::Gravity(forces, matter, SimTK::Vec3(0, 0, -kGravity));
        const SimTK::Body::Rigid point(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(1.0)));
        carrier = SimTK::MobilizedBody::Slider(matter.Ground(), SimTK::Transform(), point, SimTK::Transform());
        SimTK::Motion::Steady(carrier, speed);
        // A slider moves along its frames' x axis: turned so that it moves along ground z.
        const SimTK::Transform alongZ(SimTK::Rotation(-M_PI / 2, SimTK::YAxis));
        const SimTK::Body::Rigid body(SimTK::MassProperties(mass, SimTK::Vec3(0), SimTK::Inertia(mass)));
        wheelset = SimTK::MobilizedBody::Slider(carrier, alongZ, body, alongZ);
        SimTK::Force::ConstantForce(forces, wheelset, SimTK::Vec3(0), SimTK::Vec3(0, 0, -push));
        wheelLoad = 0.5 * (mass * kGravity + push);

        CouplingSetup setup;
        setup.probes = std::move(probes);
        prepared = coupling.prepareWith(setup, track);
        CoupledTrain train;
        train.speed = speed;
        train.frontAxleX0 = x0;
        CoupledWheelset ws;
        ws.body = wheelset;
        ws.nominalX = 0.0;
        ws.wheelRadius = kWheelRadius;
        ws.contactHalfSpacing = track.railLateralPosition;
        ws.contactStation = {SimTK::Vec3(0, track.railLateralPosition, 0),
                             SimTK::Vec3(0, -track.railLateralPosition, 0)};
        ws.staticLoad = {wheelLoad, wheelLoad};
        train.wheelsets.push_back(ws);
        coupling.build(system, forces, train, x0 - 1.0, x0 + speed * duration + 1.0);
        system.realizeTopology();
    }

    /// The default state with the carrier at x0, the rails statically deflected and the
    /// wheelset sunk onto them (what the run loop does).
    SimTK::State equilibrium(double x0) {
        SimTK::State s = system.getDefaultState();
        carrier.setOneQ(s, 0, x0);
        const double sink = coupling.initialize(s);
        wheelset.setOneQ(s, 0, -sink);
        return s;
    }
};

} // namespace trackbed::winkler_beam::test_systems
