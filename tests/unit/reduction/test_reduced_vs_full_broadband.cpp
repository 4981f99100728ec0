// The broadband comparison of broadband_comparison.h on the small hand-built stand-in
// (seconds): with a basis that spans the whole space and every coordinate dynamic, the
// reduced run under the same broadband wheel forces equals full order in every band to
// round-off (the force records reach both runs alike, band by band); with static Ritz vectors
// alone the comparison must find a band off by more than the 10 % bound. The reduction's
// verified band itself is measured on the default track by
// test_reduced_vs_full_broadband_default.cpp (label validation).
#include "broadband_comparison.h"

#include "track/model_reduction.h"

#include "small_track_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace trackbed::track {
namespace {

FullModel standIn() {
    testing::SmallTrackSettings s;
    s.length = 4.8; // 8 bays, 3 lattice layers: 300-odd DOF
    s.latticeDepth = 3;
    s.latticeWidth = 5;
    return testing::makeSmallTrackModel(s);
}

// Every band counted as resolved: on the stand-in there is no mesh rule to apply.
std::vector<double> everythingResolved(const FullModel& full) {
    return std::vector<double>(full.probes.size(), 1e9);
}

TEST(ReducedVersusFullBroadband, CompleteBasisEqualsFullOrderInEveryBand) {
    const FullModel full = standIn();
    ReductionSettings complete;
    complete.krylovBlocks = 60; // until deflation ends it: the whole space
    complete.krylovBlockSize = full.dofCount;
    complete.deflationTolerance = 1e-8;
    complete.dynamicCutoffHz = 1e9; // every coordinate dynamic
    complete.shiftFrequenciesHz = {0.0, 50.0};
    const ReducedModel red = reduceModel(full, complete);
    ASSERT_EQ(red.size(), full.dofCount) << red.method;
    testing::BroadbandLoadSettings load;
    load.duration = 0.3;
    const auto results =
        testing::compareUnderBroadbandForces(full, {&red}, everythingResolved(full), load).front();
    ASSERT_EQ(results.size(), full.probes.size() * testing::verificationBands().size());
    for (const auto& b : results) {
        // Same linear recurrence in another basis: round-off amplified by the Ritz pencil's
        // condition (~1e7 here, test_model_reduction.cpp) is ~1e-9 of the signal; 1e-6 bounds it.
        EXPECT_NEAR(b.reducedAz / b.fullAz, 1.0, 1e-6) << b.label << " " << b.lowHz << " Hz";
        EXPECT_NEAR(b.reducedSzz / b.fullSzz, 1.0, 1e-6) << b.label << " " << b.lowHz << " Hz";
        EXPECT_GT(b.fullAz, 0.0);
    }
}

TEST(ReducedVersusFullBroadband, StaticVectorsAloneFailTheBound) {
    const FullModel full = standIn();
    ReductionSettings poor;
    poor.krylovBlocks = 0;
    const ReducedModel red = reduceModel(full, poor);
    testing::BroadbandLoadSettings load;
    load.duration = 0.3;
    const auto results =
        testing::compareUnderBroadbandForces(full, {&red}, everythingResolved(full), load).front();
    double worst = 0.0;
    for (const auto& b : results)
        worst = std::max({worst, std::abs(b.reducedAz / b.fullAz - 1.0),
                          std::abs(b.reducedSzz / b.fullSzz - 1.0)});
    EXPECT_GT(worst, 0.10);
}

} // namespace
} // namespace trackbed::track
