// The run loop's RK3 integrator (framework/run/fixed_step_rk3.h): third-order convergence on a
// mass–spring system and the same trajectory as Simbody's fixed-step RungeKutta3Integrator.
// What it shares with Verlet (quaternions, prescribed motion, landing on output times,
// non-finite states) is in test_fixed_step_common.cpp.
#include "framework/run/fixed_step_rk3.h"

#include "common/input_error.h"
#include "tests/unit/framework/oscillator_system.h"

#include <Simbody.h>
#include <gtest/gtest.h>

#include <cmath>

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
