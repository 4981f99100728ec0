// The run loop's RK3 integrator (framework/run/fixed_step_rk3.h): third-order convergence on a
// mass–spring system, the same trajectory as Simbody's fixed-step RungeKutta3Integrator,
// quaternions kept normalized, prescribed motion honoured, exact landing on output times,
// and a non-finite state reported.
#include "framework/run/fixed_step_rk3.h"

#include "common/input_error.h"
#include "tests/unit/framework/oscillator_system.h"

#include <Simbody.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using trackbed::FixedStepRk3;
using trackbed::test::Oscillator;

namespace {

double errorAt(double step, double tEnd) {
    Oscillator o;
    FixedStepRk3 integ(o.system, step);
    integ.initialize(o.initial());
    integ.stepTo(tEnd);
    return std::abs(o.block.getOneQ(integ.getState(), 0) - o.exact(tEnd));
}

} // namespace

TEST(FixedStepRk3, ConvergesAtThirdOrder) {
    // ω h = 0.02 and 0.01: well inside the asymptotic range, so halving the step divides the
    // global error by 2³ = 8; 6.5…9.5 leaves room for the next-order term, excludes order 2 (4)
    // and order 4 (16).
    const double coarse = errorAt(1e-3, 0.5), fine = errorAt(5e-4, 0.5);
    ASSERT_GT(fine, 0.0);
    EXPECT_GT(coarse / fine, 6.5);
    EXPECT_LT(coarse / fine, 9.5);
    // And its size is RK3's: the amplification |R(iθ)| = 1 − θ⁴/24 + O(θ⁶) per step (θ = ωh)
    // makes the amplitude lose N θ⁴/24 after N steps, which dominates the error here (the
    // phase error is O(θ⁵) per step). 20 % covers the O(θ⁶) terms and the phase part.
    const double omega = std::sqrt(Oscillator::stiffness / Oscillator::mass), t = 0.5;
    const double theta = omega * 1e-3;
    const double predicted =
        Oscillator::x0 * std::abs(std::cos(omega * t)) * (t / 1e-3) * std::pow(theta, 4) / 24;
    EXPECT_NEAR(coarse / predicted, 1.0, 0.2) << coarse << " against " << predicted;
}

TEST(FixedStepRk3, SameTrajectoryAsSimbodysFixedStepRungeKutta3) {
    Oscillator a, b;
    FixedStepRk3 ours(a.system, 1e-3);
    ours.initialize(a.initial());
    SimTK::RungeKutta3Integrator theirs(b.system);
    theirs.setFixedStepSize(1e-3);
    theirs.setAllowInterpolation(false);
    theirs.initialize(b.initial());
    theirs.stepTo(0.0); // Simbody's first call only reports the start
    for (int k = 1; k <= 20; ++k) {
        const double t = 0.025 * k;
        ours.stepTo(t);
        theirs.stepTo(t);
        // Both are Kutta's third-order method: equal up to rounding (1e-15 relative of x0).
        EXPECT_NEAR(a.block.getOneQ(ours.getState(), 0), b.block.getOneQ(theirs.getState(), 0),
                    1e-15)
            << "t = " << t;
        EXPECT_NEAR(ours.getState().getTime(), t, 1e-12);
    }
    EXPECT_EQ(ours.getNumStepsTaken(), 500);
    EXPECT_EQ(ours.getNumDerivativeEvaluations(), 1 + 3 * 500);
}

TEST(FixedStepRk3, KeepsQuaternionsNormalizedAndPrescribedMotion) {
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
    FixedStepRk3 integ(system, 2e-3);
    integ.initialize(s);
    integ.stepTo(1.0);
    const SimTK::State& end = integ.getState();
    // Normalized after every step: the norm is 1 to rounding.
    const SimTK::Vec4 q = free.getQ(end).getSubVec<4>(0);
    EXPECT_NEAR(q.norm(), 1.0, 1e-14);
    // The prescribed slider: x = 2 t exactly (RK3 integrates a constant rate exactly).
    EXPECT_NEAR(carrier.getOneQ(end, 0), 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(carrier.getOneU(end, 0), 2.0);
    // Torque-free rotation conserves kinetic energy. RK3 changes a linear oscillation's
    // energy by |R(iθ)|² − 1 ≈ −θ⁴/12 per step; with θ = |ω| h = 9.1 · 2e-3 over 500 steps
    // that is 4.6e-6 at most, the bound.
    system.prescribe(s); // the carrier's 2 m/s is in the kinetic energy at the start too
    system.realize(s, SimTK::Stage::Velocity);
    EXPECT_NEAR(system.calcKineticEnergy(end) / system.calcKineticEnergy(s), 1.0, 4.6e-6);
}

TEST(FixedStepRk3, LandsOnTheRequestedTimeWithAShortLastStep) {
    Oscillator o;
    FixedStepRk3 integ(o.system, 1e-3);
    integ.initialize(o.initial());
    integ.stepTo(0.0105); // 10 whole steps and one of 0.5e-3
    EXPECT_DOUBLE_EQ(integ.getState().getTime(), 0.0105);
    EXPECT_EQ(integ.getNumStepsTaken(), 11);
    integ.stepTo(0.0105); // already there: no step
    EXPECT_EQ(integ.getNumStepsTaken(), 11);
}

TEST(FixedStepRk3, ANonFiniteStateStopsWithTheTime) {
    Oscillator o;
    SimTK::Force::MobilityConstantForce(o.forces, o.block, 0,
                                        std::numeric_limits<double>::quiet_NaN());
    o.system.realizeTopology();
    FixedStepRk3 integ(o.system, 1e-3);
    integ.initialize(o.initial());
    try {
        integ.stepTo(0.01);
        FAIL() << "expected a NumericalError";
    } catch (const trackbed::NumericalError& e) {
        EXPECT_NE(std::string(e.what()).find("non-finite state at t = 0.001 s"), std::string::npos)
            << e.what();
    }
}

TEST(FixedStepRk3, RefusesANonPositiveStep) {
    Oscillator o;
    EXPECT_THROW(FixedStepRk3(o.system, 0.0), trackbed::NumericalError);
    EXPECT_THROW(FixedStepRk3(o.system, -1e-3), trackbed::NumericalError);
}
