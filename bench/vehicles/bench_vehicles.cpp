// Speed of the Simbody train alone (no track model): RHS evaluations per second and simulated
// seconds per wall-clock second, for 1 and 8 cars of a wagon on the wheel stand-in at
// 80 km/h, with a fixed step of 1e-4 s and with error control at accuracy 1e-6. Simbody has no
// plain classical RK4; its fourth-order scheme is RungeKuttaMerson (5 evaluations per step,
// the fifth for the error estimate), used here both at a fixed step and error-controlled.
//
// The run starts from a disturbed state (every car body 10 mm up, every wheelset 1 mm to the
// left) so that the error-controlled integrator has motion to resolve; from the exact
// equilibrium it would take arbitrarily long steps.
//
// One "RHS evaluation" is one realization of the Acceleration stage (Integrator::
// getNumRealizations()).
#include "common/entry_point.h"
#include "vehicles/train_model.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace tv = trackbed::vehicles;

namespace {

struct Result {
    double rhsPerSecond, simulatedPerWall, wall;
    int realizations, steps;
};

Result run(const tv::VehicleDescription& vehicle, int cars, bool fixedStep, double duration) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    tv::TrainOptions options;
    options.speed = 80.0 / 3.6;
    const tv::TrainModel train = tv::buildTrain(system, matter, forces, tv::uniformConsist(vehicle, cars), options);
    SimTK::State s = system.realizeTopology();
    system.realizeModel(s);
    for (const auto& car : train.cars) s.updQ()[car.carBody.getFirstQIndex(s) + 6] = 0.010; // Free: quaternion, then x y z
    for (const auto& w : train.wheelsets) {
        // The wheelset's carrier (Translation) is its parent: q = x, y, z.
        const SimTK::MobilizedBody& carrier = w.body.getParentMobilizedBody();
        s.updQ()[carrier.getFirstQIndex(s) + 1] = 0.001;
    }
    std::unique_ptr<SimTK::Integrator> integ;
    if (fixedStep) {
        integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
        integ->setFixedStepSize(1e-4);
    } else {
        integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
        integ->setAccuracy(1e-6);
    }
    SimTK::TimeStepper ts(system, *integ);
    ts.initialize(s);
    const auto start = std::chrono::steady_clock::now();
    ts.stepTo(duration);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Result r;
    r.realizations = integ->getNumRealizations();
    r.steps = integ->getNumStepsTaken();
    r.wall = wall;
    r.rhsPerSecond = r.realizations / wall;
    r.simulatedPerWall = duration / wall;
    return r;
}

} // namespace

static int benchmark(int argc, char** argv) {
    const std::string file = argc > 1 ? argv[1] : std::string(TRACKBED_SOURCE_DIR) + "/vehicles/wagon-30t.urdf";
    const tv::VehicleDescription vehicle = tv::loadVehicle(file);
    std::printf("train on the wheel stand-in, %s, 80 km/h, one core\n", vehicle.name.c_str());
    struct Case {
        int cars;
        bool fixed;
        double duration;
        const char* key;
    };
    const Case cases[] = {{1, true, 1.0, "car1_rkm_fixed_1e-4"},
                          {8, true, 0.2, "car8_rkm_fixed_1e-4"},
                          {1, false, 1.0, "car1_rkm_accuracy_1e-6"},
                          {8, false, 0.5, "car8_rkm_accuracy_1e-6"}};
    std::string json = "{\"bench\":\"vehicles\",\"vehicle\":\"" + vehicle.name + "\"";
    for (const Case& c : cases) {
        const Result r = run(vehicle, c.cars, c.fixed, c.duration);
        std::printf("  %d car(s), %-22s %5.2f s simulated: %8d RHS, %7d steps, %7.3f s wall -> %9.0f RHS/s "
                    "(%.1f us each), %.4f simulated s per wall s\n",
                    c.cars, c.fixed ? "RKM fixed step 1e-4 s" : "RKM accuracy 1e-6", c.duration, r.realizations,
                    r.steps, r.wall, r.rhsPerSecond, 1e6 / r.rhsPerSecond, r.simulatedPerWall);
        char buffer[256];
        std::snprintf(buffer, sizeof buffer, ",\"%s_rhs_per_s\":%.6g,\"%s_sim_s_per_wall_s\":%.6g", c.key,
                      r.rhsPerSecond, c.key, r.simulatedPerWall);
        json += buffer;
    }
    std::printf("%s}\n", json.c_str());
    return 0;
}

int main(int argc, char** argv) {
    return trackbed::runEntryPoint("bench_vehicles", [argc, argv] { return benchmark(argc, argv); });
}
