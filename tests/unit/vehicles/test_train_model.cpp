// The Simbody train: DOF count, and static equilibrium on the stand-in over 10 s.
#include "vehicles/train_model.h"
#include "vehicles/wheel_standin.h"
#include "vehicle_files.h"

#include <gtest/gtest.h>

#include <simmath/RungeKutta3Integrator.h>

#include <cmath>
#include <cstdio>

namespace tv = trackbed::vehicles;

namespace {

struct Built {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    tv::TrainModel train;
    Built(const tv::Consist& consist, const tv::TrainOptions& options) {
        train = tv::buildTrain(system, matter, forces, consist, options);
    }
};

tv::TrainOptions running() {
    tv::TrainOptions o;
    o.speed = 80.0 / 3.6;
    o.frontAxleX0 = 12.5;
    return o;
}

} // namespace

TEST(TrainModel, ThirtyEightDofPerCarForOneAndEightCars) {
    for (const auto& file : tv::testing::shippedVehicleFiles()) {
        const auto vehicle = tv::loadVehicle(file);
        for (int cars : {1, 8}) {
            Built b(tv::uniformConsist(vehicle, cars), running());
            const SimTK::State& s = b.system.realizeTopology();
            EXPECT_EQ(b.train.countFreeDof(s), 38 * cars) << file;
            // The one extra mobility is the prescribed reference slider, not a DOF.
            EXPECT_EQ(s.getNU(), 38 * cars + 1) << file;
            EXPECT_EQ(b.train.reference.getNumU(s), 1);
            // Ground, reference, and per car 3 free bodies, 4 massless carriers, 4 wheelsets.
            EXPECT_EQ(b.matter.getNumBodies(), 2 + 11 * cars);
            EXPECT_EQ(static_cast<int>(b.train.wheelsets.size()), 4 * cars);
        }
    }
}

TEST(TrainModel, WheelsetHandlesDescribeContactGeometry) {
    const auto vehicle = tv::loadVehicle(tv::testing::shippedVehicleFiles()[3]); // 30 t
    Built b(tv::uniformConsist(vehicle, 2), running());
    const auto& w = b.train.wheelsets;
    ASSERT_EQ(w.size(), 8u);
    EXPECT_DOUBLE_EQ(w[0].nominalX, 0.0); // the reference origin is the leading wheelset
    // Positions are sums of a few millimetre-exact numbers: 1e-9 m.
    EXPECT_NEAR(w[0].nominalX - w[1].nominalX, 1.86, 1e-9);
    EXPECT_NEAR(w[1].nominalX - w[2].nominalX, 9.926 - 1.86, 1e-9);
    EXPECT_NEAR(w[0].nominalX - w[4].nominalX, 13.65, 1e-9);
    EXPECT_EQ(w[5].car, 1);
    EXPECT_EQ(w[5].indexInCar, 1);
    EXPECT_DOUBLE_EQ(w[0].leftContactStation[1], w[0].contactHalfSpacing);
    EXPECT_DOUBLE_EQ(w[0].rightContactStation[2], -0.42);
    // In the design configuration every contact station is on the rail top.
    SimTK::State s = b.system.realizeTopology();
    b.system.realize(s, SimTK::Stage::Position);
    for (const auto& ws : w) {
        const SimTK::Vec3 p = ws.body.findStationLocationInGround(s, ws.leftContactStation);
        EXPECT_NEAR(p[2], 0.0, 1e-12); // round-off of a few additions
        EXPECT_NEAR(p[0], 12.5 + ws.nominalX, 1e-12);
    }
}

// Static equilibrium: the design configuration must stay put for 10 s at 80 km/h, and the
// stand-in forces must equal axle load · g / 2. A wrong preload would sag the car body by
// W/k ≈ 40 mm within the first second; an error in the frames would show as a drift.
// Bound on the drift: 1e-9 m (rad). Round-off in the force balance of forces ~1e5 N is
// ~1e-11 N, i.e. displacements of ~1e-17 m on the softest springs (~1e6 N/m); the integrator
// adds its truncation error on that. 1 nm is six orders below the millimetre responses the
// model is for and still far above what exact equilibrium gives.
// The integrator is a fixed-step RungeKutta3 at 1e-3 s (stable: the stiffest mode, wheelset
// roll on the stand-in, has ω·dt ≈ 1.3). An error-controlled explicit integrator is not used
// here: at an exact equilibrium it grows its step until the stiff wheel modes sit at their
// stability limit and amplifies round-off up to its accuracy (measured with RungeKuttaMerson
// at 1e-6: 1.6e-8 m and 3e-5 m/s after 10 s) — the integrator's drift, not the model's.
void checkNoDrift(const tv::Consist& consist, const std::string& what) {
    Built b(consist, running());
    SimTK::State s = b.system.realizeTopology();
    b.system.realizeModel(s);
    const SimTK::Vector q0 = s.getQ();
    auto integ = std::make_unique<SimTK::RungeKutta3Integrator>(b.system);
    integ->setFixedStepSize(1e-3);
    SimTK::TimeStepper ts(b.system, *integ);
    ts.initialize(s);
    ts.stepTo(10.0);
    const SimTK::State& end = integ->getState();
    const int slider = b.train.reference.getFirstQIndex(end);
    double drift = 0;
    for (int i = 0; i < end.getNQ(); ++i)
        if (i != slider) drift = std::max(drift, std::abs(end.getQ()[i] - q0[i]));
    EXPECT_LT(drift, 1e-9) << what;
    double speedDrift = 0;
    const int sliderU = b.train.reference.getFirstUIndex(end);
    for (int i = 0; i < end.getNU(); ++i)
        if (i != sliderU) speedDrift = std::max(speedDrift, std::abs(end.getU()[i]));
    std::printf("%s, %zu car(s): after 10 s max |q - q0| %.3g m or rad, max |u| %.3g m/s or rad/s\n", what.c_str(),
                consist.cars.size(), drift, speedDrift);
    EXPECT_LT(speedDrift, 1e-9) << what; // same bound per second
    // The reference frame moved at the prescribed speed (1e-9 m on 222 m: round-off of t·v).
    EXPECT_NEAR(end.getQ()[slider], 12.5 + 80.0 / 3.6 * 10.0, 1e-9);
    b.system.realize(end, SimTK::Stage::Velocity);
    ASSERT_TRUE(b.train.standInForce.isValid());
    const auto forces = tv::calcStandInWheelForces(b.train, end);
    ASSERT_EQ(forces.size(), 8 * consist.cars.size());
    for (size_t i = 0; i < forces.size(); ++i) {
        const auto& v = *consist.cars[i / 8].vehicle;
        const double expected = v.axleLoadTonnes * 1000.0 * tv::kStandardGravity / 2.0;
        EXPECT_NEAR(forces[i], expected, 1e-3 * expected) << what << " wheel " << i; // 0.1 %: docs/reference/acceptance-bounds.md §4.1
    }
}

TEST(TrainModel, StaticEquilibriumOneCarEveryDescription) {
    for (const auto& file : tv::testing::shippedVehicleFiles())
        checkNoDrift(tv::uniformConsist(tv::loadVehicle(file), 1), file);
}

// The cars of a train do not interact (no coupler forces), so eight cars of one description
// check the train's assembly (positions, indexing, the shared reference frame); one
// description keeps the test at seconds.
TEST(TrainModel, StaticEquilibriumEightCarsOf30tWagons) {
    const auto file = tv::testing::shippedVehicleFiles()[3];
    checkNoDrift(tv::uniformConsist(tv::loadVehicle(file), 8), file);
}

// A mixed train: a locomotive ahead of wagons of another axle load.
TEST(TrainModel, StaticEquilibriumLocomotiveAndWagons) {
    tv::Consist c;
    const auto files = tv::testing::shippedVehicleFiles();
    c.cars.push_back({std::make_shared<const tv::VehicleDescription>(tv::loadVehicle(files[4])), 0.0});
    c.cars.push_back({std::make_shared<const tv::VehicleDescription>(tv::loadVehicle(files[0])), 0.0});
    checkNoDrift(c, "locomotive + 23 t wagon");
}

// The example consist file: the locomotive's two sections ahead of four 30 t wagons. Instead
// of a 10 s run (the cars do not interact, and each description's equilibrium is run above),
// the accelerations at t = 0 in the design configuration show that every car's preloads
// balance its weight in Simbody: a preload 1 % off on one 147 kN wheel would leave 1.5 kN
// unbalanced on a 1145 kg wheelset, 1.3 m/s² (or the car body 0.1 mm off its place, 0.016 m/s²).
// Round-off of forces ~1e5 N through the stiff stand-in gives 1.3e-10 (measured); the bound,
// 1e-8, leaves room for another compiler's rounding and is six orders below those.
const std::string kExampleConsist = std::string(TRACKBED_SOURCE_DIR) + "/vehicles/consists/loco-plus-wagons-30t.toml";

TEST(TrainModel, MixedConsistBuildsWithItsDofPositionsAndStaticLoads) {
    const tv::Consist consist = tv::loadConsist(kExampleConsist);
    Built b(consist, running());
    const SimTK::State& s = b.system.realizeTopology();
    EXPECT_EQ(b.train.countFreeDof(s), 38 * 6);
    EXPECT_EQ(b.matter.getNumBodies(), 2 + 11 * 6);
    const auto& w = b.train.wheelsets;
    ASSERT_EQ(w.size(), 24u);
    // The first wagon's leading wheelset: wagon centre 17.6 + (17.6 + 13.65) / 2 = 33.225 m
    // behind the first section's, wheelset 5.893 m ahead of it, the lead 5.9 m ahead of that
    // section's centre (1e-9 m: round-off of a few sums).
    EXPECT_NEAR(w[8].nominalX, -(5.9 + 33.225 - 5.893), 1e-9);
    EXPECT_EQ(w[8].car, 2);
    const auto wheels = tv::calcStaticWheels(consist);
    ASSERT_EQ(wheels.size(), 48u);
    for (size_t i = 0; i < w.size(); ++i) {
        // One statics for the train and for the wheel list: equal, and half the axle load of the
        // car's own description (25 t sections, 30 t wagons; round-off of the 3x3 solves).
        EXPECT_EQ(w[i].staticLoadLeft, wheels[2 * i].load);
        EXPECT_EQ(w[i].staticLoadRight, wheels[2 * i + 1].load);
        EXPECT_NEAR(w[i].nominalX, -wheels[2 * i].distanceBehindLead, 1e-9);
        const double half = (i < 8 ? 25.0 : 30.0) * 1000 * tv::kStandardGravity / 2;
        EXPECT_NEAR(w[i].staticLoadLeft, half, 1e-9 * half) << i;
        EXPECT_NEAR(w[i].staticLoadRight, half, 1e-9 * half) << i;
    }
    SimTK::State state = b.system.realizeTopology();
    b.system.realizeModel(state);
    b.system.realize(state, SimTK::Stage::Acceleration);
    double largest = 0;
    for (int i = 0; i < state.getNU(); ++i) largest = std::max(largest, std::abs(state.getUDot()[i]));
    EXPECT_LT(largest, 1e-8) << "m/s² or rad/s²"; // the slider's is 0: its speed is prescribed
}

TEST(TrainModel, StaticWheelLoadsOfAConsistFrontToBackLeftThenRight) {
    const auto v = tv::loadVehicle(tv::testing::shippedVehicleFiles()[0]);
    const auto loads = tv::calcStaticWheelLoads(tv::uniformConsist(v, 8));
    ASSERT_EQ(loads.size(), 64u);
    double total = 0;
    for (double p : loads) total += p;
    // Every wheel together carries the train's weight (round-off: 1e-9 relative).
    EXPECT_NEAR(total, 8 * v.totalMass() * tv::kStandardGravity, 1e-9 * total);
}
