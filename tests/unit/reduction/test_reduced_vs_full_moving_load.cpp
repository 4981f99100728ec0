// Reduced against full-order Newmark under a moving four-axle load at 100 km/h: the issue's
// bounds (peak probe stress within 2 %, peak probe acceleration within 10 % after a 100 Hz
// low-pass). Labelled validation: it takes ~10 s and states a target the method is
// measured against (docs/reduction.md), not a unit property.
#include "track/model_reduction.h"
#include "track/newmark.h"

#include "small_track_model.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace trackbed::track {
namespace {

class ReducedVersusFull : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        full_ = new FullModel(testing::makeSmallTrackModel());
        reduced_ = new ReducedModel(reduceModel(*full_, ReductionSettings{}));
    }
    static void TearDownTestSuite() {
        delete reduced_;
        delete full_;
    }
    static FullModel* full_;
    static ReducedModel* reduced_;
};
FullModel* ReducedVersusFull::full_ = nullptr;
ReducedModel* ReducedVersusFull::reduced_ = nullptr;

TEST_F(ReducedVersusFull, MovingFourAxleLoadMatchesFullOrderNewmark) {
    const FullModel& full = *full_;
    const ReducedModel& red = *reduced_;
    MovingAxleLoads loads;
    // The two bogies at the coupled ends of two wagons (1.83 m wheelbase, 2.2 m apart).
    loads.axleOffsets = {0.0, -1.83, -4.03, -5.86};
    loads.wheelLoad = 1.5e5;          // 30 t axle
    loads.speed = 100.0 / 3.6;        // 100 km/h
    loads.leadPositionAtStart = 0.3;
    NewmarkSettings ns;
    ns.timeStep = 2.5e-4; // 16 steps per period at 250 Hz: both runs resolve 0–100 Hz well
    ns.duration = (full.rails[0].x.back() - 0.3 + 5.86) / loads.speed;
    const ProbeHistories f = runFullOrderNewmark(full, loads, ns);
    const ProbeHistories r = runReducedNewmark(red, loads, ns);
    const Eigen::MatrixXd af = lowPassZeroPhase(f.accelerationZ, ns.timeStep, 100.0);
    const Eigen::MatrixXd ar = lowPassZeroPhase(r.accelerationZ, ns.timeStep, 100.0);
    for (Eigen::Index p = 0; p < f.stressZZ.cols(); ++p) {
        const double sf = f.stressZZ.col(p).cwiseAbs().maxCoeff();
        const double sr = r.stressZZ.col(p).cwiseAbs().maxCoeff();
        const double peakAf = af.col(p).cwiseAbs().maxCoeff();
        const double peakAr = ar.col(p).cwiseAbs().maxCoeff();
        // The bounds.
        EXPECT_NEAR(sr, sf, 0.02 * sf) << "probe " << p << " peak σzz";
        EXPECT_NEAR(peakAr, peakAf, 0.10 * peakAf) << "probe " << p << " peak az (≤ 100 Hz)";
        std::printf("probe %d depth %.2f: peak stress full %.4g reduced %.4g (%.3f %%), "
                    "peak accel full %.4g reduced %.4g (%.3f %%)\n",
                    static_cast<int>(p), full.probes[p].depth, sf, sr, 100 * (sr - sf) / sf,
                    peakAf, peakAr, 100 * (peakAr - peakAf) / peakAf);
    }
    std::printf("reduced %d coordinates (%d dynamic), %s; wall full %.3f s reduced %.3f s\n",
                red.size(), red.dynamicCount, red.method.c_str(), f.wallSeconds, r.wallSeconds);
}

} // namespace
} // namespace trackbed::track
