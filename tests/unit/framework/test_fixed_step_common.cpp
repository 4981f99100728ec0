// What both run-loop integrators (fixed_step_rk3.h, fixed_step_verlet.h) must do alike:
// quaternions kept normalized, prescribed motion honoured, torque-free rotation keeping its
// kinetic energy within the method's error, exact landing on output times with a short last
// step, a non-finite state reported with its time, a non-positive step refused.
#include "framework/run/fixed_step_rk3.h"
#include "framework/run/fixed_step_verlet.h"

#include "common/input_error.h"
#include "tests/unit/framework/oscillator_system.h"

#include <Simbody.h>
#include <gtest/gtest.h>

#include <limits>

using trackbed::FixedStepRk3;
using trackbed::FixedStepVerlet;
using trackbed::test::Oscillator;

namespace {

template <class I> I make(const SimTK::MultibodySystem& system, double step);
template <> FixedStepRk3 make<FixedStepRk3>(const SimTK::MultibodySystem& s, double h) {
    return FixedStepRk3(s, h);
}
template <> FixedStepVerlet make<FixedStepVerlet>(const SimTK::MultibodySystem& s, double h) {
    return FixedStepVerlet(s, h, {});
}

// Kinetic-energy bound for the spinning body below (θ = |ω| h = 9.1 · 2e-3 over 500 steps).
// RK3 changes a linear oscillation's energy by |R(iθ)|² − 1 ≈ −θ⁴/12 per step: 4.6e-6 in all.
// Verlet keeps it within O(θ²) without drift: θ² = 3.3e-4, bound 3e-4 (the energy error of a
// rotation is a fraction of θ²).
template <class I> double energyBound();
template <> double energyBound<FixedStepRk3>() { return 4.6e-6; }
template <> double energyBound<FixedStepVerlet>() { return 3e-4; }

template <class I> class FixedStepIntegrators : public ::testing::Test {};
using Integrators = ::testing::Types<FixedStepRk3, FixedStepVerlet>;
TYPED_TEST_SUITE(FixedStepIntegrators, Integrators);

} // namespace

TYPED_TEST(FixedStepIntegrators, KeepQuaternionsNormalizedAndPrescribedMotion) {
    // A free body spinning about a skew axis, carried by a slider prescribed at 2 m/s.
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::MobilizedBody::Slider carrier(matter.Ground(), SimTK::Transform(),
                                         SimTK::Body::Massless(), SimTK::Transform());
    SimTK::Motion::Steady(carrier, 2.0);
    SimTK::Body::Rigid body(SimTK::MassProperties(3.0, SimTK::Vec3(0), SimTK::Inertia(1, 2, 3)));
    SimTK::MobilizedBody::Free free(carrier, SimTK::Transform(), body, SimTK::Transform());
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    free.setUToFitAngularVelocity(s, SimTK::Vec3(3, 5, 7));
    TypeParam integ = make<TypeParam>(system, 2e-3);
    integ.initialize(s);
    integ.stepTo(1.0);
    const SimTK::State& end = integ.getState();
    // Normalized after every step: the norm is 1 to rounding.
    EXPECT_NEAR(free.getQ(end).getSubVec<4>(0).norm(), 1.0, 1e-14);
    // The prescribed slider: x = 2 t exactly (both integrate a constant rate exactly).
    EXPECT_NEAR(carrier.getOneQ(end, 0), 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(carrier.getOneU(end, 0), 2.0);
    system.prescribe(s); // the carrier's 2 m/s is in the kinetic energy at the start too
    system.realize(s, SimTK::Stage::Velocity);
    EXPECT_NEAR(system.calcKineticEnergy(end) / system.calcKineticEnergy(s), 1.0,
                energyBound<TypeParam>());
}

TYPED_TEST(FixedStepIntegrators, LandOnTheRequestedTimeWithAShortLastStep) {
    Oscillator o;
    TypeParam integ = make<TypeParam>(o.system, 1e-3);
    integ.initialize(o.initial());
    integ.stepTo(0.0105); // 10 whole steps and one of 0.5e-3
    EXPECT_DOUBLE_EQ(integ.getState().getTime(), 0.0105);
    EXPECT_EQ(integ.getNumStepsTaken(), 11);
    integ.stepTo(0.0105); // already there: no step
    EXPECT_EQ(integ.getNumStepsTaken(), 11);
}

TYPED_TEST(FixedStepIntegrators, StopOnANonFiniteStateWithTheTime) {
    Oscillator o;
    SimTK::Force::MobilityConstantForce(o.forces, o.block, 0,
                                        std::numeric_limits<double>::quiet_NaN());
    o.system.realizeTopology();
    TypeParam integ = make<TypeParam>(o.system, 1e-3);
    integ.initialize(o.initial());
    try {
        integ.stepTo(0.01);
        FAIL() << "expected a NumericalError";
    } catch (const trackbed::NumericalError& e) {
        EXPECT_NE(std::string(e.what()).find("non-finite state at t = 0.001 s"), std::string::npos)
            << e.what();
    }
}

TYPED_TEST(FixedStepIntegrators, RefuseANonPositiveStep) {
    Oscillator o;
    EXPECT_THROW(make<TypeParam>(o.system, 0.0), trackbed::NumericalError);
    EXPECT_THROW(make<TypeParam>(o.system, -1e-3), trackbed::NumericalError);
}
