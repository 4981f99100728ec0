// Two reduced models built from the same inputs with different round-off agree
// (docs/reduction.md, "Reproducibility"): on the small test track (tests/data/small-track.toml,
// 29 190 DOF, the default ReductionSettings), one build as the coupling makes it and one of the
// same FullModel with its DOFs renumbered and, where the BLAS is OpenBLAS, another BLAS thread
// count (round_off_variant.h). Their Ritz frequencies, and the maxima of reduced Newmark runs
// under the same broadband wheel forces, are compared. The default track's coupled-run version
// is tests/validation/coupled/test_reproducible_reduction.cpp (label validation).
//
// Before the static block was solved for directly (model_reduction.h), these two builds had
// Ritz frequencies 1.1e-4 apart and σzz / resolved-acceleration maxima 6e-5 / 7.5e-4 apart
// here; on the default track, whose Krylov blocks amplify round-off about 80 times more, the
// frequencies were 9e-3 apart and the coupled run's maxima 0.45 % / 2.3 %. The bounds below
// (1e-6, 1e-5) are ones those builds failed; after the change the differences here are 2.0e-7
// (frequencies) and 7e-8 / 8e-7 (maxima).
#include "round_off_variant.h"
#include "small_track_model.h"

#include "common/zero_phase_low_pass.h"
#include "track/assembly.h"
#include "track/model_definition.h"
#include "track/model_reduction.h"
#include "track/newmark.h"
#include "track/resolved_band.h"
#include "track/track_description.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace trackbed::track {
namespace {

// Largest relative difference of the Ritz frequencies of the first `count` coordinates.
double worstFrequencyDifference(const ReducedModel& a, const ReducedModel& b, int count) {
    double worst = 0.0;
    for (int i = 0; i < count; ++i)
        worst = std::max(worst, std::abs(std::sqrt(b.omegaSquared[i] / a.omegaSquared[i]) - 1.0));
    return worst;
}

// One bogie standing at mid-length, each wheel 150 kN plus its own Gaussian force record
// low-passed at 300 Hz (10 kN RMS, the coupled run's wheel forces above 20 Hz carry 10.6 kN on
// class-6 + Sato track at 100 km/h), faded in over 0.05 s.
MovingAxleLoads broadbandBogie(double x, const NewmarkSettings& ns) {
    MovingAxleLoads loads;
    loads.axleOffsets = {0.0, -1.83};
    loads.leadPositionAtStart = x + 0.915;
    loads.wheelLoad = 1.5e5;
    const int samples = static_cast<int>(std::ceil(ns.duration / ns.timeStep)) + 2;
    std::mt19937 rng(1);
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::MatrixXd white(samples, 4);
    for (Eigen::Index i = 0; i < white.size(); ++i) white.data()[i] = normal(rng);
    Eigen::MatrixXd f = lowPassZeroPhase(white, ns.timeStep, 300.0);
    for (int w = 0; w < 4; ++w) {
        f.col(w) *= 1e4 / std::sqrt(f.col(w).squaredNorm() / samples);
        for (int k = 0; k < samples; ++k) {
            const double u = std::min(1.0, k * ns.timeStep / 0.05);
            f(k, w) *= u * u * (3.0 - 2.0 * u);
        }
    }
    loads.forceFluctuations = f;
    loads.fluctuationTimeStep = ns.timeStep;
    return loads;
}

TEST(ReductionReproducibility, SmallTrackBuildsDifferingInRoundOffAgree) {
    const TrackDescription desc =
        readTrackDescription(std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml");
    std::vector<ProbePoint> probes;
    for (double lateral : {0.0, 0.75})
        for (double depth : {0.0, 0.35, 0.7, 1.5, 3.0, 6.0})
            probes.push_back({depth, lateral, 0.5 * desc.modelLength, "probe"});
    const FullModel full = buildFullModel(desc, probes);
    const ReducedModel a = reduceModel(full);
    const int threads = testing::openBlasThreads();
    if (threads > 0) testing::setOpenBlasThreads(threads > 1 ? 1 : 2);
    const ReducedModel b = reduceModel(testing::renumberedModel(full, 7));
    if (threads > 0) testing::setOpenBlasThreads(threads);
    std::printf("OpenBLAS threads: %d and %d\n", threads,
                threads > 0 ? (threads > 1 ? 1 : 2) : 0);

    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.dynamicCount, b.dynamicCount);
    const int nd = a.dynamicCount;
    const double drift = worstFrequencyDifference(a, b, a.size());
    const double dynamicDrift = worstFrequencyDifference(a, b, nd);
    std::printf("%d coordinates, %d dynamic (up to %.2f Hz, next %.2f Hz); Ritz frequencies "
                "differ by up to %.2e (dynamic), %.2e (all)\n",
                a.size(), nd, std::sqrt(a.omegaSquared[nd - 1]) / (2 * M_PI),
                std::sqrt(a.omegaSquared[nd]) / (2 * M_PI), dynamicDrift, drift);
    // The two builds did differ in round-off (else this test would test nothing).
    EXPECT_GT(drift, 0.0);
    // See the file comment: 1.1e-4 before, 2.0e-7 after.
    EXPECT_LT(dynamicDrift, 1e-6);
    // The split lies in a gap far wider than that: round-off does not move a coordinate across.
    EXPECT_GT(a.omegaSquared[nd] / a.omegaSquared[nd - 1], 1.0 + 1e3 * drift);

    NewmarkSettings ns;
    ns.timeStep = 5e-4;
    ns.duration = 0.4;
    const MovingAxleLoads loads = broadbandBogie(probes.front().x, ns);
    const ProbeHistories ha = runReducedNewmark(a, loads, ns), hb = runReducedNewmark(b, loads, ns);
    const std::vector<double> bands = resolvedBands(desc, probes);
    double worstStress = 0.0, worstResolved = 0.0, worstAcceleration = 0.0;
    for (size_t p = 0; p < probes.size(); ++p) {
        const Eigen::Index c = static_cast<Eigen::Index>(p);
        auto peak = [](const Eigen::MatrixXd& h) { return h.cwiseAbs().maxCoeff(); };
        auto relative = [&](const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
            return std::abs(peak(y) / peak(x) - 1.0);
        };
        worstStress = std::max(worstStress, relative(ha.stressZZ.col(c), hb.stressZZ.col(c)));
        worstAcceleration =
            std::max(worstAcceleration, relative(ha.accelerationZ.col(c), hb.accelerationZ.col(c)));
        worstResolved = std::max(
            worstResolved, relative(lowPassZeroPhase(ha.accelerationZ.col(c), ns.timeStep, bands[p]),
                                    lowPassZeroPhase(hb.accelerationZ.col(c), ns.timeStep, bands[p])));
    }
    std::printf("broadband maxima differ by up to: sigma_zz %.2e, az in the resolved band %.2e, "
                "az unfiltered %.2e\n",
                worstStress, worstResolved, worstAcceleration);
    // See the file comment: 6e-5 and 7.5e-4 before, 7e-8 and 8e-7 after.
    EXPECT_LT(worstStress, 1e-5);
    EXPECT_LT(worstResolved, 1e-5);
}

// The split between dynamic and quasi-static coordinates lies in the widest gap of the Ritz
// spectrum within the window below the cut-off, not at the cut-off itself.
TEST(ReductionReproducibility, SplitLiesInTheWidestGapBelowTheCutoff) {
    const FullModel full = testing::makeSmallTrackModel();
    ReductionSettings settings;
    settings.cutoffGapWindow = 0.0;
    const ReducedModel base = reduceModel(full, settings);
    const Eigen::VectorXd& w = base.omegaSquared;
    // A cut-off just above a Ritz frequency f_k, and a window reaching down to f_{k−4}; k such
    // that the widest of the gaps above f_{k−4} … f_k is not the one above f_k.
    int k = base.dynamicCount / 2, widest = k + 1;
    for (;; ++k) {
        ASSERT_LT(k + 1, base.size());
        widest = k + 1;
        for (int i = k - 4; i < k; ++i)
            if (w[i + 1] / w[i] > w[widest] / w[widest - 1]) widest = i + 1;
        if (widest != k + 1) break;
    }
    auto hz = [&](int i) { return std::sqrt(w[i]) / (2 * M_PI); };
    settings.dynamicCutoffHz = hz(k) * (1.0 + 1e-9);
    settings.cutoffGapWindow = 1.0 - hz(k - 4) / settings.dynamicCutoffHz * (1.0 - 1e-12);
    const ReducedModel gapped = reduceModel(full, settings);
    // The same basis (the split does not shape it), split at f_{widest−1} instead of f_k.
    ASSERT_EQ(gapped.size(), base.size());
    EXPECT_EQ(gapped.omegaSquared[k], w[k]);
    EXPECT_EQ(gapped.dynamicCount, widest);
    ReductionSettings plain = settings;
    plain.cutoffGapWindow = 0.0;
    EXPECT_NE(reducedModelDefinition(full.definition, settings).key,
              reducedModelDefinition(full.definition, plain).key);
}

} // namespace
} // namespace trackbed::track
