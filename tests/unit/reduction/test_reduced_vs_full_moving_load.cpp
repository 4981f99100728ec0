// Reduced against full-order Newmark under a moving four-axle load at 100 km/h on the small
// hand-built stand-in. The stand-in's lattice soil has 700 of its 1 594 modes below 100 Hz
// (docs/reduction.md), so no basis much smaller than the model reproduces its dynamics: it
// checks the machinery instead. With a basis that spans the whole space and every coordinate
// dynamic, the reduced run (rows, Hermite loads, projected damping, Newmark on the reduced
// equations) must equal the full-order run to round-off; with the quasi-static split it must
// still give the exact start (static equilibrium). The accuracy bounds on a meshed track
// (docs/reference/acceptance-bounds.md §3.2) are the validation test
// test_reduced_vs_full_fe_track.cpp.
#include "track/model_reduction.h"
#include "track/newmark.h"

#include "small_track_model.h"

#include <gtest/gtest.h>

namespace trackbed::track {
namespace {

TEST(ReducedVersusFull, CompleteBasisReproducesFullOrderNewmark) {
    testing::SmallTrackSettings s;
    s.length = 4.8;       // 8 bays, 3 lattice layers: 300-odd DOF, a few seconds in all
    s.latticeDepth = 3;
    s.latticeWidth = 5;
    const FullModel full = testing::makeSmallTrackModel(s);
    ReductionSettings rs;
    rs.krylovBlocks = 60;             // until deflation ends it: the whole space
    rs.krylovBlockSize = full.dofCount;
    rs.deflationTolerance = 1e-8;
    rs.dynamicCutoffHz = 1e9;         // every coordinate dynamic
    rs.shiftFrequenciesHz = {0.0, 50.0};
    const ReducedModel red = reduceModel(full, rs);
    ASSERT_EQ(red.size(), full.dofCount) << red.method;
    ASSERT_EQ(red.dynamicCount, red.size());

    MovingAxleLoads loads;
    loads.axleOffsets = {0.0, -1.83, -4.03, -5.86}; // two bogies of coupled 30 t wagons
    loads.wheelLoad = 1.5e5;
    loads.speed = 100.0 / 3.6;
    loads.leadPositionAtStart = 0.3;
    NewmarkSettings ns;
    ns.timeStep = 2.5e-4;
    ns.duration = 0.2;
    const ProbeHistories f = runFullOrderNewmark(full, loads, ns);
    const ProbeHistories r = runReducedNewmark(red, loads, ns);
    // Same linear recurrence in another basis: the difference is round-off amplified by
    // the Ritz pencil's condition (~1e7 on this stand-in, see test_model_reduction.cpp),
    // i.e. ~1e-9 of the signal; 1e-6 of the peak is the bound.
    const double tolerance = 1e-6;
    EXPECT_LT((r.stressZZ - f.stressZZ).cwiseAbs().maxCoeff(),
              tolerance * f.stressZZ.cwiseAbs().maxCoeff());
    EXPECT_LT((r.displacementZ - f.displacementZ).cwiseAbs().maxCoeff(),
              tolerance * f.displacementZ.cwiseAbs().maxCoeff());
    EXPECT_LT((r.accelerationZ - f.accelerationZ).cwiseAbs().maxCoeff(),
              tolerance * f.accelerationZ.cwiseAbs().maxCoeff());
}

} // namespace
} // namespace trackbed::track
