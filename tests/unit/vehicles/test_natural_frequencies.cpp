// Bounce and pitch frequencies of car body and bogies from the Simbody model (numerical
// linearisation, vehicles/natural_frequencies.h) against the closed-form two-stage
// suspension formulas, and the same from a free vibration of the simulated model.
//
// Closed forms (two-degree-of-freedom chains, e.g. Garg & Dukkipati, "Dynamics of Railway
// Vehicle Systems", 1984, ch. 6; Iwnicki (ed.), Handbook of Railway Vehicle Dynamics, the
// bounce/pitch of a two-stage vehicle): for bounce, half the car body m_c/2 on the bogie's
// secondary springs k_s (both sides) on the bogie m_t on its primary k_p (four boxes); for
// pitch the same chain with I_cy, 2 m_t L², 4 k_sz L², 8 k_pz L² (L half the bogie centre
// distance, bogies moving in antiphase); the bogie's own pitch I_ty ω² = k_pz a² (a the
// wheelbase). ω² are the roots of m1 m2 ω⁴ − (m1 (k1 + k2) + m2 k1) ω² + k1 k2 = 0. The
// primary spring acts in series with the stand-in under its wheel (wheelset mass neglected).
//
// The closed forms hold for the vertical plane without longitudinal coupling, so the test
// model has zero damping and zero secondary longitudinal stiffness (which couples car-body
// pitch to surge through the spring height). What the closed forms still leave out: the
// wheelset mass in the primary–stand-in path (wheelset modes > 150 Hz, effect < 0.1 %), the
// weight's pendulum moment through fixed-direction springs (W·h / pitch stiffness < 0.4 %)
// and finite-difference error (1e-6). Hence the required 2 %
// (docs/reference/acceptance-bounds.md §4.2) is a real margin, not a fit.
#include "vehicles/natural_frequencies.h"
#include "vehicles/train_model.h"
#include "vehicle_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace tv = trackbed::vehicles;

namespace {

struct ClosedForm {
    double carBounce, carPitch, bogieBounce, bogiePitch; // Hz
};

std::pair<double, double> twoDofRoots(double m1, double k1, double m2, double k2) {
    const double a = m1 * m2, b = -(m1 * (k1 + k2) + m2 * k1), c = k1 * k2;
    const double disc = std::sqrt(b * b - 4 * a * c);
    const double lo = (-b - disc) / (2 * a), hi = (-b + disc) / (2 * a);
    return {std::sqrt(lo) / (2 * M_PI), std::sqrt(hi) / (2 * M_PI)};
}

tv::VehicleDescription forVerticalPlane(tv::VehicleDescription v) {
    for (auto& s : v.suspensions) {
        s.damping = {0, 0, 0};
        if (s.stage == tv::SuspensionStage::Secondary) s.stiffness[0] = 0;
    }
    return v;
}

ClosedForm closedForm(const tv::VehicleDescription& v, double standIn) {
    // Per-element vertical stiffness of each stage (the shipped files use one value per stage).
    double ksz = 0, kpz = 0;
    for (const auto& s : v.suspensions) (s.stage == tv::SuspensionStage::Secondary ? ksz : kpz) = s.stiffness[2];
    const double kp = kpz * standIn / (kpz + standIn); // primary in series with the stand-in
    const double mc = v.bodies[0].mass, mt = v.bodies[1].mass;
    const double Icy = v.bodies[0].inertia[1], Ity = v.bodies[1].inertia[1];
    const double L = 0.5 * v.bogieCentreDistance, a = v.fixedAxleSpacing;
    const auto bounce = twoDofRoots(mc / 2, 2 * ksz, mt, 4 * kp);
    const auto pitch = twoDofRoots(Icy, 4 * ksz * L * L, 2 * mt * L * L, 8 * kp * L * L);
    return {bounce.first, pitch.first, bounce.second, std::sqrt(kp * a * a / Ity) / (2 * M_PI)};
}

} // namespace

TEST(NaturalFrequencies, LinearisedModelMatchesTwoStageClosedFormsWithin2Percent) {
    for (const auto& file : tv::testing::shippedVehicleFiles()) {
        const auto v = forVerticalPlane(tv::loadVehicle(file));
        tv::TrainOptions options;
        const ClosedForm expected = closedForm(v, options.standInStiffness);
        const auto f = tv::calcNaturalFrequencies(v, options);
        std::printf("%s: Simbody / closed form (Hz): car bounce %.4f / %.4f, car pitch %.4f / %.4f, "
                    "bogie bounce %.3f / %.3f, bogie pitch %.3f / %.3f\n", v.name.c_str(), f.carBodyBounce,
                    expected.carBounce, f.carBodyPitch, expected.carPitch, f.bogieBounce, expected.bogieBounce,
                    f.bogiePitch, expected.bogiePitch);
        EXPECT_NEAR(f.carBodyBounce, expected.carBounce, 0.02 * expected.carBounce) << file;
        EXPECT_NEAR(f.carBodyPitch, expected.carPitch, 0.02 * expected.carPitch) << file;
        EXPECT_NEAR(f.bogieBounce, expected.bogieBounce, 0.02 * expected.bogieBounce) << file;
        EXPECT_NEAR(f.bogiePitch, expected.bogiePitch, 0.02 * expected.bogiePitch) << file;
        EXPECT_EQ(f.all.size(), 38u);
    }
}

// An independent check of the linearisation: let the simulated car body bounce freely and
// count zero crossings. The initial condition is the car-body bounce pattern of the closed
// form's slow root (car body z and bogie z in the ratio of its mode shape), so the response
// is nearly one mode; zero crossings over 8 periods average out the small rest.
TEST(NaturalFrequencies, FreeVibrationOfTheCarBodyBouncesAtTheClosedFormFrequency) {
    const auto v = forVerticalPlane(tv::loadVehicle(tv::testing::shippedVehicleFiles()[3]));
    tv::TrainOptions options;
    const ClosedForm expected = closedForm(v, options.standInStiffness);
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    const auto train = tv::buildTrain(system, matter, forces, tv::uniformConsist(v, 1), options);
    SimTK::State s = system.realizeTopology();
    system.realizeModel(s);
    // Mode shape of the slow bounce root: z_t / z_c = (k_s − m_c/2 ω²) / k_s.
    double ksz = 0;
    for (const auto& e : v.suspensions)
        if (e.stage == tv::SuspensionStage::Secondary) ksz = e.stiffness[2];
    const double w = 2 * M_PI * expected.carBounce;
    const double ratio = (2 * ksz - v.bodies[0].mass / 2 * w * w) / (2 * ksz);
    const double zc = 0.01; // 10 mm, small against the 40 mm static deflection: linear range
    // Free mobilizer q: quaternion (4), then translation (3).
    s.updQ()[train.cars[0].carBody.getFirstQIndex(s) + 6] = zc;
    for (const auto& bogie : train.cars[0].bogies) s.updQ()[bogie.getFirstQIndex(s) + 6] = zc * ratio;
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(s);
    const double dt = 1e-3;
    std::vector<double> crossings;
    double previous = zc, tPrevious = 0;
    for (int k = 1; k <= 8000 && crossings.size() < 17; ++k) {
        ts.stepTo(k * dt);
        const SimTK::State& now = integ.getState();
        const double z = now.getQ()[train.cars[0].carBody.getFirstQIndex(now) + 6];
        if ((z > 0) != (previous > 0)) crossings.push_back(tPrevious + dt * previous / (previous - z));
        previous = z;
        tPrevious = now.getTime();
    }
    ASSERT_GE(crossings.size(), 17u);
    const double period = 2 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
    std::printf("free vibration: car body bounce %.4f Hz (closed form %.4f Hz)\n", 1 / period, expected.carBounce);
    EXPECT_NEAR(1 / period, expected.carBounce, 0.02 * expected.carBounce);
}
