// A 2 kg block on a slider with an 800 N/m spring (ω = 20 rad/s) and an optional linear
// damper: the test system of the run loop's integrators (fixed_step_rk3.h, fixed_step_verlet.h).
#pragma once

#include <Simbody.h>

#include <cmath>

namespace trackbed::test {

struct Oscillator {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Slider block;
    static constexpr double mass = 2.0, stiffness = 800.0, x0 = 0.01;
    double damping = 0.0; ///< N·s/m

    explicit Oscillator(double dampingCoefficient = 0.0) : damping(dampingCoefficient) {
        SimTK::Body::Rigid body(SimTK::MassProperties(mass, SimTK::Vec3(0), SimTK::Inertia(1)));
        block = SimTK::MobilizedBody::Slider(matter.Ground(), SimTK::Transform(), body,
                                             SimTK::Transform());
        SimTK::Force::MobilityLinearSpring(forces, block, SimTK::MobilizerQIndex(0), stiffness, 0.0);
        if (damping > 0)
            SimTK::Force::MobilityLinearDamper(forces, block, SimTK::MobilizerUIndex(0), damping);
        system.realizeTopology();
    }
    SimTK::State initial() {
        SimTK::State s = system.getDefaultState();
        block.setOneQ(s, 0, x0);
        return s;
    }
    /// x(t) from x(0) = x0, ẋ(0) = 0 (underdamped).
    double exact(double t) const {
        const double omega = std::sqrt(stiffness / mass);
        const double zeta = damping / (2 * std::sqrt(stiffness * mass));
        const double wd = omega * std::sqrt(1 - zeta * zeta);
        return x0 * std::exp(-zeta * omega * t) *
               (std::cos(wd * t) + zeta * omega / wd * std::sin(wd * t));
    }
};

} // namespace trackbed::test
