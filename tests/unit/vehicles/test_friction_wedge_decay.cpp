// Free decay of a friction-damped bounce: a block on a vertical spring with a constant-damping
// wedge element (vehicles/friction_wedge_force.h) between it and the ground, integrated by the
// run loop's two fixed-step integrators (framework/run/fixed_step_verlet.h, fixed_step_rk3.h)
// and by Simbody's fixed-step RungeKutta3Integrator (the one the vehicle tests use), against
// the closed-form Coulomb decay (docs/reference/closed-forms.md §6.1). Also: the step limit of
// the stick-band damper (vehicles/friction_wedge_stability.h) against those integrators.
#include "framework/run/fixed_step_rk3.h"
#include "framework/run/fixed_step_verlet.h"
#include "framework/run/integrator_stability.h"
#include "vehicles/friction_wedge_force.h"
#include "vehicles/friction_wedge_stability.h"

#include <Simbody.h>
#include <gtest/gtest.h>
#include <simmath/RungeKutta3Integrator.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

namespace tv = trackbed::vehicles;

namespace {

// A 28 t block (a quarter of a loaded 30 t wagon's car body) on a 7e6 N/m spring (about a
// secondary spring nest): ω = 15.8 rad/s, 2.5 Hz. Its wedges: constant damping, two control
// springs of 5e5 N/m preloaded by 20 mm (P = 20 kN), 45°, μ = 0.3 on both faces. The block is
// the bolster side (parent), the ground the side frame (child); no gravity: the static
// equilibrium is x = 0. v_s = 1e-4 m/s keeps the regularisation's error far below the
// tolerances (below) and the stick-band damper within Verlet's limit (c h / m = 0.64).
struct Bounce {
    static constexpr double mass = 28000.0, stiffness = 7.0e6, slipVelocity = 1e-4;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Slider block;
    tv::FrictionWedgeParameters parameters;

    explicit Bounce(double slip = slipVelocity, double blockMass = mass, double springStiffness = stiffness) {
        // The slider translates along its x axis; turned so that x is Ground's z.
        const SimTK::Rotation xToZ(-SimTK::Pi / 2, SimTK::YAxis);
        SimTK::Body::Rigid body(SimTK::MassProperties(blockMass, SimTK::Vec3(0), SimTK::Inertia(1)));
        block = SimTK::MobilizedBody::Slider(matter.Ground(), SimTK::Transform(xToZ), body, SimTK::Transform(xToZ));
        if (springStiffness > 0)
            SimTK::Force::MobilityLinearSpring(forces, block, SimTK::MobilizerQIndex(0), springStiffness, 0.0);
        parameters.damping = tv::WedgeDamping::Constant;
        parameters.count = 2;
        parameters.wedgeAngle = 45.0 * M_PI / 180.0;
        parameters.columnFriction = 0.3;
        parameters.slopeFriction = 0.3;
        parameters.springStiffness = 5e5;
        parameters.springDeflection = 0.02;
        parameters.slipVelocity = slip;
        std::vector<tv::FrictionWedgeElement> e{{block, matter.Ground(), SimTK::Vec3(0), SimTK::Vec3(0),
                                                 tv::FrictionWedge(parameters)}};
        SimTK::Force::Custom(forces, new tv::FrictionWedgeForce(std::move(e)));
        system.realizeTopology();
    }
    SimTK::State initial(double x0, double v0 = 0.0) {
        SimTK::State s = system.getDefaultState();
        block.setOneQ(s, 0, x0);
        block.setOneU(s, 0, v0);
        return s;
    }
    tv::FrictionWedge wedge() const { return tv::FrictionWedge(parameters); }
};

// The closed-form Coulomb decay from rest at x0 (closed-forms.md §6.1): moving down (block
// down = compression, friction F_c up) it swings about +F_c/k, moving up about −F_e/k, each
// half cycle lasting π/ω; it stops at the first turning point where the spring force no longer
// exceeds the friction of the next direction.
struct Extremum {
    double time, position;
};
std::vector<Extremum> coulombDecay(double x0, double fc, double fe, double k, double omega) {
    std::vector<Extremum> out{{0.0, x0}};
    double x = x0;
    for (int n = 1; n < 100; ++n) {
        const bool down = x > 0; // the spring pushes towards 0
        const double f = down ? fc : fe;
        if (std::abs(k * x) <= f) break;
        const double centre = down ? f / k : -f / k;
        x = 2 * centre - x;
        out.push_back({n * M_PI / omega, x});
    }
    return out;
}

constexpr double kStep = 2.5e-4; // the run's default step (docs/coupling.md)
constexpr double kDuration = 2.5; // 8 half cycles of 0.199 s, then 0.9 s of creep

struct Sample {
    double t, x, v;
};

// Positions and velocities at every step, from an integrator advanced one step at a time.
std::vector<Sample> run(Bounce& b, const std::function<const SimTK::State&(double)>& stepTo, double h, double tEnd) {
    std::vector<Sample> out;
    for (int i = 1; i * h <= tEnd + 1e-12; ++i) {
        const SimTK::State& s = stepTo(i * h);
        out.push_back({s.getTime(), b.block.getOneQ(s, 0), b.block.getOneU(s, 0)});
    }
    return out;
}

// Turning points: where the velocity changes sign between samples, the extreme sample (the
// parabola through it and its neighbours would move it by a h² / 8 ≈ 2e-8 m here, below the
// tolerance). A sign change inside the stick band is the creep's and is not a turning point.
std::vector<Extremum> turningPoints(const std::vector<Sample>& s, double band) {
    std::vector<Extremum> out;
    for (size_t i = 1; i + 1 < s.size(); ++i) {
        const bool peak = s[i].x >= s[i - 1].x && s[i].x > s[i + 1].x;
        const bool trough = s[i].x <= s[i - 1].x && s[i].x < s[i + 1].x;
        if ((peak || trough) && std::abs(s[i].x) > 1e-3 * band) out.push_back({s[i].t, s[i].x});
    }
    return out;
}

void checkDecay(const std::string& integrator, Bounce& b, const std::vector<Sample>& samples) {
    const tv::FrictionWedge w = b.wedge();
    const double fc = w.calcCoulombFriction(0.0, true), fe = w.calcCoulombFriction(0.0, false);
    const double k = Bounce::stiffness, omega = std::sqrt(k / Bounce::mass), x0 = 0.012;
    const std::vector<Extremum> expected = coulombDecay(x0, fc, fe, k, omega);
    // 12 mm → 8 half cycles, each amplitude 2 F / k smaller (F = 3.85 kN down, 7.16 kN up:
    // 3.15 mm per cycle), stopping at −0.58 mm, inside the stick band −F_e/k … F_c/k
    // (the worked example of closed-forms.md §6.1).
    ASSERT_EQ(expected.size(), 9u);
    // The swings reverse seven times; the eighth swing ends where the Coulomb block would
    // stop, and the regularised one goes on creeping the same way (below).
    const std::vector<Extremum> found = turningPoints(samples, fe / k);
    ASSERT_EQ(found.size(), expected.size() - 2) << integrator << ": the number of reversals";
    for (size_t n = 1; n + 1 < expected.size(); ++n) {
        // 2e-7 m: the regularisation makes a swing that starts X from its centre go further by
        // F v_s² m π² / (12 k² X²) (vehicle-parameters.md §5.2), at most 5e-9 m for these seven
        // (X ≥ 2 mm); the step errs by O(Δa h²) ≈ 2.5e-8 m where the friction switches, Δa =
        // (F_c + F_e)/m; seven switches accumulate it (measured: under 2e-8 m). Against a
        // decrement of 2.2 to 4.1 mm per half cycle.
        EXPECT_NEAR(found[n - 1].position, expected[n].position, 2e-7) << integrator << ", turning point " << n;
        // Every half cycle lasts π/ω: within two steps (the extremum is a sampled one).
        EXPECT_NEAR(found[n - 1].time, expected[n].time, 5e-4) << integrator << ", turning point " << n;
    }
    double worst = 0.0;
    for (size_t n = 1; n + 1 < expected.size(); ++n)
        worst = std::max(worst, std::abs(found[n - 1].position - expected[n].position));
    // Where the Coulomb block stops, the regularised one has slowed to its creep. The last
    // swing starts 0.44 mm from its centre, so the regularisation takes it 1.8e-7 m further
    // (as above); 5e-7 m adds the switches' error. Then it creeps on at
    // |v| = v_s atanh(k|x| / F_e) ≈ 0.65 v_s, 1.6e-8 m per step.
    const Extremum stop = expected.back();
    bool sampled = false;
    for (const Sample& s : samples) {
        if (std::abs(s.t - stop.time) > 0.5 * kStep) continue;
        sampled = true;
        EXPECT_NEAR(s.x, stop.position, 5e-7) << integrator << ": where the motion stops";
        std::printf("%s: turning points within %.2g m of the closed form; at the stop (t = %.4f s) x = %.7g m "
                    "against %.7g m\n", integrator.c_str(), worst, s.t, s.x, stop.position);
    }
    EXPECT_TRUE(sampled);
    // After the last turning point the block stays inside the stick band and only creeps (the
    // regularised law has no true stiction: the spring force k|x| < F is balanced at
    // |v| = v_s atanh(k|x| / F) < v_s), towards x = 0 without reversing.
    const Extremum last = expected.back();
    const double bandLow = -fe / k, bandHigh = fc / k;
    double previous = last.position;
    for (const Sample& s : samples) {
        if (s.t < last.time + 0.05) continue;
        EXPECT_GT(s.x, bandLow) << integrator << " at t = " << s.t;
        EXPECT_LT(s.x, bandHigh) << integrator << " at t = " << s.t;
        EXPECT_LT(std::abs(s.v), Bounce::slipVelocity) << integrator << " at t = " << s.t;
        EXPECT_LE(std::abs(s.x), std::abs(previous) + 1e-12) << integrator << " at t = " << s.t;
        previous = s.x;
    }
}

} // namespace

TEST(FrictionWedgeDecay, VelocityVerletFollowsTheCoulombDecay) {
    Bounce b;
    trackbed::FixedStepVerlet integ(b.system, kStep, {});
    integ.initialize(b.initial(0.012));
    const auto samples = run(b, [&](double t) -> const SimTK::State& { integ.stepTo(t); return integ.getState(); },
                             kStep, kDuration);
    checkDecay("verlet", b, samples);
}

TEST(FrictionWedgeDecay, Rk3FollowsTheCoulombDecay) {
    Bounce b;
    trackbed::FixedStepRk3 integ(b.system, kStep);
    integ.initialize(b.initial(0.012));
    const auto samples = run(b, [&](double t) -> const SimTK::State& { integ.stepTo(t); return integ.getState(); },
                             kStep, kDuration);
    checkDecay("rk3", b, samples);
}

TEST(FrictionWedgeDecay, SimbodysRungeKutta3FollowsTheCoulombDecay) {
    Bounce b;
    SimTK::RungeKutta3Integrator integ(b.system);
    integ.setFixedStepSize(kStep);
    integ.setAllowInterpolation(false);
    SimTK::TimeStepper ts(b.system, integ);
    ts.initialize(b.initial(0.012));
    const auto samples = run(b, [&](double t) -> const SimTK::State& { ts.stepTo(t); return integ.getState(); },
                             kStep, kDuration);
    checkDecay("simbody rk3", b, samples);
}

// The limit the vehicle files are checked at (friction_wedge_stability.h): at 1.1 times the
// run's step, a damping rate of 0.9 / (1.1 h) is inside velocity Verlet's stability region for
// every frequency up to ω h = 0.63 (and so inside RK3's), and the same rate with 30 % more is
// outside it. Checked with the run loop's own stability model of the two integrators.
TEST(FrictionWedgeDecay, TheCheckedLimitIsInsideTheIntegratorsStabilityRegions) {
    const double h = tv::kFrictionCheckMargin * tv::kFrictionCheckStep;
    const double rate = tv::kLargestFrictionDampingRate, omega = 0.63 / h;
    EXPECT_NEAR(rate * h, 0.9, 1e-12);
    EXPECT_TRUE(trackbed::stableOnBox(trackbed::StepMethod::Verlet, h, omega, rate));
    EXPECT_TRUE(trackbed::stableOnBox(trackbed::StepMethod::Rk3, h, omega, rate));
    EXPECT_FALSE(trackbed::stableOnBox(trackbed::StepMethod::Verlet, h, omega, 1.3 * rate));
    EXPECT_FALSE(trackbed::stableOnBox(trackbed::StepMethod::Verlet, h, 0.7 / h, rate));
}

// And the limit is real for the element: a sliding block (no spring) started inside the
// stick band comes to rest under Verlet when its stick-band damping rate μ_c N / (v_s m) is
// below 1/h, and keeps chattering at the slip velocity's scale when it is above.
TEST(FrictionWedgeDecay, StickBandDamperBeyondTheLimitMakesVerletChatter) {
    auto finalSpeed = [](double rateTimesStep) {
        // The slope at rest μ_c P ḡ / v_s; the mass that gives the requested c h.
        const tv::FrictionWedge w = Bounce(1e-3, 1000.0, 0.0).wedge();
        const double slope = 0.3 * w.calcSpringForce(0.0) * 0.5 * (w.getCompressionFactor() + w.getExtensionFactor()) / 1e-3;
        const double m = slope * kStep / rateTimesStep;
        Bounce b(1e-3, m, 0.0);
        trackbed::FixedStepVerlet integ(b.system, kStep, {});
        integ.initialize(b.initial(0.0, 0.5e-3));
        integ.stepTo(400 * kStep);
        return std::abs(b.block.getOneU(integ.getState(), 0));
    };
    // c h = 0.8: decays by |1 − c h …| per step, far below 1e-9 m/s in 400 steps.
    EXPECT_LT(finalSpeed(0.8), 1e-9);
    // c h = 1.3: unstable about rest, the speed grows until tanh saturates it near v_s.
    EXPECT_GT(finalSpeed(1.3), 1e-4);
}
