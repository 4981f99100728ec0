// Benchmark of the wheel–rail contact library (not a test).
//  1. Contact evaluations per second for 64 wheels: Hertz force (Zhai G), Hertz ellipse from
//     the local curvatures and the load, Kalker coefficients, creepages from the wheelset
//     kinematics, creep forces — what the coupled force element does per wheel per step.
//  2. Generation time of a 10 km two-rail irregularity sample at 0.1 m (FRA class 6 above
//     1 m, Sato A = 4.15e-8 from 0.2 to 1 m), and the cost of one sample evaluation.
// Prints the figures, then one JSON line.
#include "common/entry_point.h"
#include "contact/creepage.h"
#include "contact/hertz_contact.h"
#include "contact/hertz_ellipse.h"
#include "contact/irregularity.h"
#include "contact/kalker_creep.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace trackbed::contact;
using Clock = std::chrono::steady_clock;

namespace {
double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}
} // namespace

static int benchmark() {
    constexpr int kWheelsets = 32; // 64 wheels (8 cars × 4 wheelsets)
    const HertzContact hertz{zhaiContactConstant(0.42, TreadType::Worn)};
    const ElasticMaterial steel{2.06e11, 0.3};
    const double shear = 2.06e11 / (2.0 * 1.25); // ν = 0.25 for creep, as the study's codes
    std::vector<WheelsetKinematics> kin(kWheelsets);
    for (int i = 0; i < kWheelsets; ++i) {
        kin[i].speed = 27.8;
        kin[i].nominalRollingRadius = 0.42;
        kin[i].lateralDisplacement = 1e-3 * std::sin(i);
        kin[i].lateralVelocity = 0.01 * std::cos(i);
        kin[i].yaw = 1e-3 * std::sin(0.5 * i);
        kin[i].yawRate = 1e-3;
    }
    double sink = 0.0;
    // One 64-wheel step; solveEllipse = true solves the eccentricity per wheel and step,
    // false scales a shape solved once (what a tabulated contact geometry allows).
    ContactCurvatures curv;
    curv.wheelRolling = wheelRollingCurvature(0.42, 0.05);
    curv.railLateral = 1.0 / 0.3;
    const HertzEllipseShape shape = calcHertzEllipseShape(curv, steel, steel);
    auto step = [&](int s, bool solveEllipse) {
        for (int i = 0; i < kWheelsets; ++i) {
            const double y = kin[i].lateralDisplacement + 1e-9 * s;
            const WheelContactPoint left{0.42 + 0.05 * y, 0.05, 0.7465};
            const WheelContactPoint right{0.42 - 0.05 * y, 0.05, 0.7465};
            const WheelsetCreepages xi = calcWheelsetCreepages(kin[i], left, right);
            const WheelContactPoint* wheels[2] = {&left, &right};
            const Creepages* creep[2] = {&xi.left, &xi.right};
            for (int w = 0; w < 2; ++w) {
                const double load = hertz.force(1.05e-4 + 1e-9 * ((s + i + w) % 7));
                HertzEllipse e;
                if (solveEllipse) {
                    ContactCurvatures k = curv;
                    k.wheelRolling = wheelRollingCurvature(wheels[w]->rollingRadius, wheels[w]->contactAngle);
                    e = calcHertzEllipse(k, load, steel, steel);
                } else {
                    e = shape.atLoad(load);
                }
                const CreepCoefficients f = calcCreepCoefficients(e.a, e.b, shear, 0.25);
                const CreepForces fc = calcCreepForces(f, *creep[w], load);
                sink += load + fc.fx + fc.fy + fc.mz;
            }
        }
    };
    const int steps = 20000;
    const auto t0 = Clock::now();
    for (int s = 0; s < steps; ++s) step(s, true);
    const auto t1 = Clock::now();
    for (int s = 0; s < steps; ++s) step(s, false);
    const auto t2 = Clock::now();
    const double contactPerSecond = 2.0 * kWheelsets * steps / seconds(t0, t1);
    const double stepsPerSecond = steps / seconds(t0, t1);
    const double cachedPerSecond = 2.0 * kWheelsets * steps / seconds(t1, t2);
    const double cachedStepsPerSecond = steps / seconds(t1, t2);

    IrregularitySpec spec;
    spec.fraClass = 6;
    spec.satoA = 4.15e-8;
    spec.lambdaMin = 0.2;
    spec.lambdaMax = 304.8;
    spec.lambdaSwitch = 1.0;
    spec.length = 10000.0;
    spec.dx = 0.1;
    spec.seed = 1;
    const auto g0 = Clock::now();
    const IrregularitySample sample(spec);
    const auto g1 = Clock::now();
    const double generation = seconds(g0, g1);

    const int evals = 4000000;
    const auto e0 = Clock::now();
    for (int j = 0; j < evals; ++j) sink += sample.vertical(j & 1, 0.0137 * j);
    const auto e1 = Clock::now();
    const double nsPerEval = 1e9 * seconds(e0, e1) / evals;

    std::printf("contact, 64 wheels (Hertz + ellipse + Kalker + creepages + forces):\n");
    std::printf("  ellipse solved per wheel:  %.3g wheel evaluations/s, %.3g steps/s (%.1f us per step)\n",
                contactPerSecond, stepsPerSecond, 1e6 / stepsPerSecond);
    std::printf("  ellipse shape cached:      %.3g wheel evaluations/s, %.3g steps/s (%.1f us per step)\n",
                cachedPerSecond, cachedStepsPerSecond, 1e6 / cachedStepsPerSecond);
    std::printf("irregularity, 10 km two rails at 0.1 m (%zu-point grid, period %.0f m):\n",
                sample.gridSize(), sample.period());
    std::printf("  generation %.3f s; one vertical() evaluation %.1f ns\n", generation, nsPerEval);
    std::printf("(checksum %g)\n", sink);
    std::printf("{\"bench\":\"contact\",\"wheel_evaluations_per_s\":%.6g,\"steps_64_wheels_per_s\":%.6g,"
                "\"wheel_evaluations_cached_shape_per_s\":%.6g,"
                "\"irregularity_10km_generation_s\":%.6g,\"irregularity_eval_ns\":%.4g}\n",
                contactPerSecond, stepsPerSecond, cachedPerSecond, generation, nsPerEval);
    return 0;
}

int main() { return trackbed::runEntryPoint("bench_contact", benchmark); }
