// The winkler_beam coupling in Simbody, integrated with the run loop's velocity Verlet: a
// wheelset dropped onto undeflected rails settles on the closed-form static deflection; a
// slowly moving wheelset deflects the rails as the closed form says; the rails set vibrating
// in their first mode ring at the foundation frequency √(k/m) and decay at c/(2m).
#include "framework/run/fixed_step_verlet.h"
#include "winkler_test_system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace trackbed;
using namespace trackbed::winkler_beam;
using test_systems::OneWheelset;

namespace {
std::unique_ptr<FixedStepVerlet> verlet(OneWheelset& w, const SimTK::State& s, double dt) {
    auto integ = std::make_unique<FixedStepVerlet>(w.system, dt,
                                                   w.coupling.secondOrderStates()->secondOrderZ(s));
    integ->initialize(s);
    return integ;
}
} // namespace

TEST(WinklerBeamDynamics, DroppedWheelsetSettlesOnTheClosedForm) {
    // A light wheelset (100 kg) pushed down by 294.3 kN starts on undeflected rails (q = 0,
    // wheels just touching). The rails' modes (ζ₀ = 0.16 at 135 Hz: e^{−ζ₀ω₀t} = e^{−55} after
    // 0.4 s) and the wheelset on the contact (ζ ≈ 0.3 at ≈ 200 Hz) come to rest, and the rail
    // under each wheel lies at the infinite beam's −P β/(2k). What remains: the images beyond
    // the beam's ends (≤ 1e-6 by the end clearance) and the load solver's tolerance (1e-6 of
    // the load), whose jitter keeps the wheelset moving by a few 1e-6: 1e-5 relative.
    const WinklerTrack track = test_systems::heavyHaulLikeTrack();
    const double x0 = 5.0;
    OneWheelset w(track, 100.0, 294.3e3, x0, 0.0, 0.4, {});
    SimTK::State s = w.system.getDefaultState();
    w.carrier.setOneQ(s, 0, x0);
    auto integ = verlet(w, s, 2.5e-5);
    integ->stepTo(0.4);
    const SimTK::State& end = integ->getState();
    w.coupling.check(end);
    CouplingSample sample;
    w.coupling.sample(end, sample);
    ASSERT_EQ(sample.wheelLoads.size(), 2u);
    const double expectedLoad = w.wheelLoad;
    BeamEvaluation spare;
    const BeamEvaluation& e = w.coupling.force()->evaluationFor(end, spare);
    for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(sample.wheelLoads[j], expectedLoad, 1e-5 * expectedLoad) << j;
        const double closedForm = -e.load[j] * staticInfluence(track.rail, 0.0);
        EXPECT_NEAR(e.railDeflection[j], closedForm, 1e-5 * std::abs(closedForm)) << j;
    }
}

TEST(WinklerBeamDynamics, SlowlyMovingWheelsetDeflectsTheRailAsTheClosedForm) {
    // A 147 kN wheel load per rail at 2 m/s (v/v_cr ≈ 3e-3) passes a probe between the rails.
    // Its history is the static closed form −P G(x_p − x(t)) but for the foundation damper's
    // lag: c ẇ = c v w' against k w is c v β/k ≈ 8e-4 of the deflection. Tolerance: 3 times
    // that, of the largest deflection.
    const WinklerTrack track = test_systems::heavyHaulLikeTrack();
    const double x0 = 2.0, v = 2.0, duration = 4.0, xp = 6.0;
    const double mass = 1200.0, load = 147.15e3;
    OneWheelset w(track, mass, 2 * load - mass * test_systems::kGravity, x0, v, duration,
                  {{0.0, 0.0, xp, "between the rails"}, {3.0, 0.7525, xp, "deep, under the left rail"}});
    SimTK::State s = w.equilibrium(x0);
    auto integ = verlet(w, s, 2.5e-4);
    const WinklerBeamProperties& r = track.rail;
    const double peak = load * staticInfluence(r, 0.0);
    const double tolerance = 3.0 * r.foundationDamping * v * r.beta() / r.foundationStiffness * peak;
    double worst = 0.0, deepest = 0.0;
    CouplingSample sample;
    for (int k = 1; k <= 400; ++k) {
        const double t = duration * k / 400;
        integ->stepTo(t);
        w.coupling.check(integ->getState());
        w.coupling.sample(integ->getState(), sample);
        const double x = x0 + v * t;
        const double closedForm = -sample.wheelLoads[0] * staticInfluence(r, xp - x);
        worst = std::max(worst, std::abs(sample.probeUz[0] - closedForm));
        deepest = std::min(deepest, sample.probeUz[0]);
        // Both probes read the rails; no stress or acceleration is made up.
        EXPECT_NEAR(sample.probeUz[1], sample.probeUz[0], 1e-9 * peak);
        EXPECT_TRUE(std::isnan(sample.probeSigmaZZ[0]) && std::isnan(sample.probeAz[1]));
    }
    EXPECT_LT(worst, tolerance) << "largest deviation " << worst << " m of " << peak << " m";
    EXPECT_NEAR(-deepest, peak, tolerance); // the wheel passed the probe
}

TEST(WinklerBeamDynamics, FirstModeRingsAtTheFoundationFrequency) {
    // No wheels; the left rail's first mode displaced by 1 mm on a 100 m beam. Its frequency
    // is ω₁ = √((EI κ₁⁴ + k)/m) = ω₀ (1 + 1.7e-7), damped: ω_d = ω₁ √(1 − ζ₁²), the envelope
    // e^{−ct/(2m)}. Read at mid-span through a probe under the left rail, zero crossings
    // linearly interpolated: with ω h = 0.0085 Verlet's phase error (ωh)²/24 ≈ 3e-6 and the
    // interpolation's about as small, so 1e-4 relative on the frequency; peaks are sampled
    // within ω h/2 of the crest (amplitude error (ωh)²/8 ≈ 1e-5), 1e-3 on the decay rate.
    WinklerTrack track = test_systems::heavyHaulLikeTrack();
    track.rail.foundationDamping = 0.04 * 2 * std::sqrt(track.rail.foundationStiffness * track.rail.massPerLength);
    const WinklerBeamProperties& r = track.rail;
    WinklerBeamCoupling coupling;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    CouplingSetup setup;
    setup.probes = {{0.0, track.railLateralPosition, 50.0, "left rail, mid-span"}};
    coupling.prepareWith(setup, track);
    CoupledTrain none;
    // The beam spans the run plus the end clearance on both sides; a 100 m run gives ~114 m.
    coupling.build(system, forces, none, 0.0, 100.0);
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    coupling.initialize(s);
    const std::vector<SecondOrderZBlock> pairs = coupling.secondOrderStates()->secondOrderZ(s);
    ASSERT_EQ(pairs.size(), 1u);
    const ModalWinklerBeam& beam = coupling.force()->beam();
    const double amplitude = 1e-3;
    s.updZ()[pairs[0].position] = amplitude; // q_1 of the left rail
    const double dt = 1e-5;
    FixedStepVerlet integ(system, dt, pairs);
    integ.initialize(s);
    const double w1 = std::sqrt(beam.omegaSquared()[0]);
    const double rate = r.foundationDamping / (2 * r.massPerLength);
    const double wd = std::sqrt(w1 * w1 - rate * rate);
    const double shape = std::sin(M_PI * (50.0 - beam.start()) / beam.length());
    CouplingSample sample;
    std::vector<double> crossings, peakTimes, peaks;
    double previous = amplitude * shape, previousT = 0.0, beforePrevious = previous;
    const int steps = static_cast<int>(20 * 2 * M_PI / wd / dt);
    for (int k = 1; k <= steps; ++k) {
        const double t = k * dt;
        integ.stepTo(t);
        coupling.sample(integ.getState(), sample);
        const double u = sample.probeUz[0];
        if ((previous > 0) != (u > 0)) crossings.push_back(previousT + dt * previous / (previous - u));
        if (k >= 2 && previous > beforePrevious && previous >= u && previous > 0) {
            peakTimes.push_back(previousT);
            peaks.push_back(previous);
        }
        beforePrevious = previous;
        previous = u;
        previousT = t;
    }
    ASSERT_GE(crossings.size(), 20u);
    const double halfPeriod = (crossings.back() - crossings.front()) / (crossings.size() - 1);
    EXPECT_NEAR(M_PI / halfPeriod, wd, 1e-4 * wd);
    EXPECT_NEAR(w1, r.naturalFrequency(), 1e-6 * r.naturalFrequency());
    ASSERT_GE(peaks.size(), 10u);
    const double measuredRate = std::log(peaks.front() / peaks.back()) / (peakTimes.back() - peakTimes.front());
    EXPECT_NEAR(measuredRate, rate, 1e-3 * rate);
}
