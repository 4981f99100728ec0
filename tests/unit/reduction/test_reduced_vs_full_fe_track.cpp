// The reduced model's accuracy bounds (docs/reference/acceptance-bounds.md §3.2), on a
// meshed track (a 12 m, coarsely meshed cut of the heavy-haul track, ~29 k DOF): under a
// moving load (two rails, the four axles of the coupled ends of two 30 t wagons, 100 km/h)
// the reduced model with the default
// ReductionSettings gives every probe's peak σzz within 2 % and peak vertical acceleration
// within 10 % after a 100 Hz low-pass, against full-order Newmark on the same mesh; and the
// full-order statics at the probes to round-off. Minutes (the full-order reference).
// Measured with the defaults: worst peak σzz +0.34 %, worst peak az −5.4 % (docs/reduction.md).
#include "track/assembly.h"
#include "track/model_reduction.h"
#include "track/newmark.h"
#include "track/sparse_solver.h"
#include "track/track_description.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace trackbed::track {
namespace {

TEST(ReducedVersusFullFeTrack, MovingFourAxleLoadWithinTheIssueBounds) {
    const TrackDescription track = readTrackDescription(
        std::string(TRACKBED_SOURCE_DIR) + "/tests/unit/reduction/reduction-test-track.toml");
    const double mid = 0.5 * track.modelLength;
    std::vector<ProbePoint> probes;
    for (double lateral : {0.0, 0.7525}) // centreline and under the left rail
        for (double depth : {0.3, 0.7, 1.5, 3.0})
            probes.push_back({depth, lateral, mid, lateral == 0.0 ? "centreline" : "left rail"});
    const FullModel full = buildFullModel(track, probes);
    ReductionStatistics stats;
    const ReducedModel red = reduceModel(full, ReductionSettings{}, &stats);

    MovingAxleLoads loads;
    loads.axleOffsets = {0.0, -1.83, -4.03, -5.86}; // 1.83 m wheelbase, bogies 2.2 m apart
    loads.wheelLoad = 1.5e5;                        // 30 t axle
    loads.speed = 100.0 / 3.6;
    loads.leadPositionAtStart = 0.3;
    // Wheels enter and leave the 12 m cut over 3 m, as in the coupled run (the force
    // element's blend at the FE section's ends). Without it each axle is a 150 kN step
    // at a cut face, whose ringing, not the passage, sets the peak accelerations (10×
    // larger, docs/reduction.md): an artefact of the finite model, not a track response.
    loads.rampLength = 3.0;
    NewmarkSettings ns;
    ns.timeStep = 2.5e-4; // 40 steps per period at 100 Hz: both runs resolve the band
    ns.duration = (full.rails[0].x.back() - 0.3 + 5.86) / loads.speed; // all axles pass
    const ProbeHistories f = runFullOrderNewmark(full, loads, ns);
    const ProbeHistories r = runReducedNewmark(red, loads, ns);

    // Statics at t = 0 (both runs start from static equilibrium): to round-off. The quasi-
    // static coordinates' g/ω² sum goes through the Ritz eigenvectors, whose round-off is
    // amplified by the pencil's condition (ω_max/ω_min)², here ~1e7 → 1e-8 is the bound.
    EXPECT_LT((r.stressZZ.row(0) - f.stressZZ.row(0)).norm(), 1e-8 * f.stressZZ.row(0).norm());
    EXPECT_LT((r.displacementZ.row(0) - f.displacementZ.row(0)).norm(),
              1e-8 * f.displacementZ.row(0).norm());

    const Eigen::MatrixXd af = trackbed::lowPassZeroPhase(f.accelerationZ, ns.timeStep, 100.0);
    const Eigen::MatrixXd ar = trackbed::lowPassZeroPhase(r.accelerationZ, ns.timeStep, 100.0);
    for (Eigen::Index p = 0; p < f.stressZZ.cols(); ++p) {
        const double sf = f.stressZZ.col(p).cwiseAbs().maxCoeff();
        const double sr = r.stressZZ.col(p).cwiseAbs().maxCoeff();
        const double pf = af.col(p).cwiseAbs().maxCoeff();
        const double pr = ar.col(p).cwiseAbs().maxCoeff();
        // docs/reference/acceptance-bounds.md §3.2.
        EXPECT_NEAR(sr, sf, 0.02 * sf) << "probe " << p << " peak σzz";
        EXPECT_NEAR(pr, pf, 0.10 * pf) << "probe " << p << " peak az (≤ 100 Hz)";
        std::printf("probe %d %s %.2f m: peak σzz %+.2f %%, peak az %+.2f %%\n",
                    static_cast<int>(p), probes[p].label.c_str(), probes[p].depth,
                    100 * (sr - sf) / sf, 100 * (pr - pf) / pf);
    }
    std::printf("%d DOF; reduced %d (%d dynamic), %s; reduction %.1f s; Newmark full %.1f s, "
                "reduced %.2f s\n",
                full.dofCount, red.size(), red.dynamicCount, red.method.c_str(), stats.totalSeconds,
                f.wallSeconds, r.wallSeconds);
}

} // namespace
} // namespace trackbed::track
