// The run loop's velocity Verlet integrator (framework/run/fixed_step_verlet.h): second-order
// convergence with a velocity-dependent force, bounded energy error without damping (where
// RK3 loses energy steadily), auxiliary states (Z) integrated exactly like q and u, one
// evaluation per step, the Z layout checked. What it shares with RK3 is in
// test_fixed_step_common.cpp.
#include "framework/run/fixed_step_verlet.h"

#include "common/input_error.h"
#include "framework/run/fixed_step_rk3.h"
#include "tests/unit/framework/oscillator_system.h"

#include <Simbody.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using trackbed::FixedStepVerlet;
using trackbed::SecondOrderZBlock;
using trackbed::test::Oscillator;

namespace {

double errorAt(double damping, double step, double tEnd) {
    Oscillator o(damping);
    FixedStepVerlet integ(o.system, step, {});
    integ.initialize(o.initial());
    integ.stepTo(tEnd);
    return std::abs(o.block.getOneQ(integ.getState(), 0) - o.exact(tEnd));
}

// The same oscillator as Z states of a force element: z = [x, ẋ], ẍ = −(k x + c ẋ)/m.
class ZOscillator : public SimTK::Force::Custom::Implementation {
public:
    ZOscillator(const SimTK::GeneralForceSubsystem& forces, double damping)
        : subsystem_(forces.getMySubsystemIndex()), damping_(damping) {}
    void realizeTopology(SimTK::State& state) const override {
        SimTK::Vector z(2, 0.0);
        z[0] = Oscillator::x0;
        zStart_ = state.allocateZ(subsystem_, z);
    }
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        const SimTK::Vector& z = state.getZ(subsystem_);
        SimTK::Vector& zdot = state.updZDot(subsystem_);
        zdot[zStart_] = z[zStart_ + 1];
        zdot[zStart_ + 1] =
            -(Oscillator::stiffness * z[zStart_] + damping_ * z[zStart_ + 1]) / Oscillator::mass;
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    std::vector<SecondOrderZBlock> pairs(const SimTK::State& state) const {
        const int start = state.getZStart(subsystem_) + zStart_;
        return {{start, start + 1, 1}};
    }
    double x(const SimTK::State& state) const { return state.getZ(subsystem_)[zStart_]; }

private:
    SimTK::SubsystemIndex subsystem_;
    double damping_;
    mutable SimTK::ZIndex zStart_;
};

} // namespace

TEST(FixedStepVerlet, ConvergesAtSecondOrderWithAVelocityDependentForce) {
    // ζ = 0.1 (c = 8 N·s/m); ω h = 0.02 and 0.01: halving the step divides the global error
    // by 2² = 4; 3.3…4.8 leaves room for the next-order term and excludes orders 1 (2) and 3 (8).
    const double coarse = errorAt(8.0, 1e-3, 0.5), fine = errorAt(8.0, 5e-4, 0.5);
    ASSERT_GT(fine, 0.0);
    EXPECT_GT(coarse / fine, 3.3);
    EXPECT_LT(coarse / fine, 4.8);
    // The error is of Verlet's size, not of a first-order slip: Störmer–Verlet's phase error
    // is ω t (ω h)²/24 (frequency ω(1 + (ωh)²/24)), 2.5e-4 of x0 here; the velocity predictor
    // adds a share of the same order. Below 4 times that size.
    const double omega = std::sqrt(Oscillator::stiffness / Oscillator::mass);
    EXPECT_LT(coarse, 4 * Oscillator::x0 * omega * 0.5 * std::pow(omega * 1e-3, 2) / 24);
}

TEST(FixedStepVerlet, EnergyStaysBoundedWithoutDamping) {
    // 100 periods at ω h = 0.1. Störmer–Verlet conserves a modified energy, so the energy error
    // stays within O((ωh)²) = 1e-2 · ¼ for ever; RK3 loses θ⁴/12 per step, 5 % here.
    const double h = 5e-3, periods = 100;
    const double omega = std::sqrt(Oscillator::stiffness / Oscillator::mass);
    const double tEnd = periods * 2 * M_PI / omega;
    Oscillator o;
    FixedStepVerlet verlet(o.system, h, {});
    verlet.initialize(o.initial());
    const double e0 = 0.5 * Oscillator::stiffness * Oscillator::x0 * Oscillator::x0;
    double worst = 0;
    for (int k = 1; k <= 400; ++k) {
        verlet.stepTo(tEnd * k / 400);
        const double x = o.block.getOneQ(verlet.getState(), 0), v = verlet.getU()[0];
        const double e = 0.5 * Oscillator::stiffness * x * x + 0.5 * Oscillator::mass * v * v;
        worst = std::max(worst, std::abs(e / e0 - 1));
    }
    EXPECT_LT(worst, 0.25 * std::pow(omega * h, 2)) << worst;
    Oscillator r;
    trackbed::FixedStepRk3 rk3(r.system, h);
    rk3.initialize(r.initial());
    rk3.stepTo(tEnd);
    r.system.realize(rk3.getState(), SimTK::Stage::Velocity);
    const double eRk3 = r.system.calcEnergy(rk3.getState());
    EXPECT_LT(eRk3 / e0, 1 - 0.03) << "RK3 was expected to lose energy on this problem";
}

TEST(FixedStepVerlet, IntegratesZPairsExactlyLikeQAndU) {
    // Two copies of the damped oscillator, one a Simbody slider (q, u), one a force element's
    // Z pair: the method treats both alike, so their trajectories agree to rounding.
    Oscillator o(8.0);
    ZOscillator* zo = new ZOscillator(o.forces, 8.0);
    SimTK::Force::Custom(o.forces, zo);
    o.system.realizeTopology();
    SimTK::State s = o.initial();
    o.system.realize(s, SimTK::Stage::Model);
    FixedStepVerlet integ(o.system, 1e-3, zo->pairs(s));
    integ.initialize(s);
    for (int k = 1; k <= 50; ++k) {
        integ.stepTo(0.01 * k);
        // 1e-16 m: a few rounding units of x0 = 0.01 m.
        EXPECT_NEAR(o.block.getOneQ(integ.getState(), 0), zo->x(integ.getState()), 1e-16);
        EXPECT_NEAR(integ.getU()[0], integ.getZ()[1], 1e-15);
    }
    EXPECT_EQ(integ.getNumStepsTaken(), 500);
    EXPECT_EQ(integ.getNumDerivativeEvaluations(), 1 + 500); // one per step
}

TEST(FixedStepVerlet, RefusesZThatAreNotAllInPairs) {
    Oscillator o;
    ZOscillator* zo = new ZOscillator(o.forces, 0.0);
    SimTK::Force::Custom(o.forces, zo);
    o.system.realizeTopology();
    SimTK::State s = o.initial();
    FixedStepVerlet none(o.system, 1e-3, {});
    try {
        none.initialize(s);
        FAIL() << "expected std::logic_error";
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("Z 0 is in 0 position/velocity pairs"),
                  std::string::npos)
            << e.what();
    }
    FixedStepVerlet twice(o.system, 1e-3, {{0, 1, 1}, {0, 1, 1}});
    EXPECT_THROW(twice.initialize(s), std::logic_error);
    FixedStepVerlet outside(o.system, 1e-3, {{0, 1, 2}});
    EXPECT_THROW(outside.initialize(s), std::logic_error);
}

TEST(FixedStepVerlet, CorrectedVelocitiesKeepPrescribedValues) {
    // A block on a slider whose velocity is prescribed, u(t) = 0.5 sin(20 t) m/s: the method's
    // own u (getU) is the prescribed value after every step, not the kicked one (the kicks'
    // trapezoid of u̇ drifts from it by a few 1e-6 m/s here).
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Body::Rigid body(SimTK::MassProperties(2.0, SimTK::Vec3(0), SimTK::Inertia(1)));
    SimTK::MobilizedBody::Slider slider(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    SimTK::Motion::Sinusoid(slider, SimTK::Motion::Velocity, 0.5, 20.0, 0.0);
    system.realizeTopology();
    FixedStepVerlet integ(system, 1e-3, {});
    integ.initialize(system.getDefaultState());
    for (int k = 1; k <= 10; ++k) {
        const double t = 0.0137 * k;
        integ.stepTo(t);
        // 1e-15 m/s: rounding of sin.
        EXPECT_NEAR(integ.getU()[slider.getFirstUIndex(integ.getState())], 0.5 * std::sin(20 * t), 1e-15);
    }
}
