// The reduced model of the default track (tracks/heavy-haul.toml, default ReductionSettings)
// against full order under broadband wheel forces (broadband_comparison.h), band by band at
// every probe depth 0–9 m on the centreline and under the left rail: within 10 % in every
// band the model reports as resolved (track/resolved_band.h). The other bands are printed
// for docs/reduction.md ("Verified band"). Label validation: the full-order run takes
// ~10 min and the reduction ~5–10 min on the 2-core machine. Another track is checked the same
// way with TRACKBED_BROADBAND_TRACK=PATH, another basis with TRACKBED_BROADBAND_BLOCKS=N
// (docs/reduction.md, "Verified band").
#include "broadband_comparison.h"

#include "track/assembly.h"
#include "track/model_reduction.h"
#include "track/resolved_band.h"
#include "track/track_description.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <sstream>
#include <string>

namespace trackbed::track {
namespace {

TEST(ReducedVersusFullBroadbandDefaultTrack, WithinTenPercentInEveryResolvedBand) {
    const char* other = std::getenv("TRACKBED_BROADBAND_TRACK");
    const TrackDescription track = readTrackDescription(
        other && *other ? std::string(other)
                        : std::string(TRACKBED_SOURCE_DIR) + "/tracks/heavy-haul.toml");
    const double mid = 0.5 * track.modelLength;
    std::vector<ProbePoint> probes;
    for (double lateral : {0.0, track.rail.lateralPosition})
        for (double depth : {0.0, 0.7, 1.5, 3.0, 4.5, 6.0, 9.0})
            probes.push_back({depth, lateral, mid, lateral == 0.0 ? "centreline" : "left rail"});
    const FullModel full = buildFullModel(track, probes);
    // TRACKBED_BROADBAND_BLOCKS=N measures another number of Krylov blocks (the basis's
    // growth, docs/reduction.md); the bound stays the same.
    ReductionSettings reduction;
    if (const char* blocks = std::getenv("TRACKBED_BROADBAND_BLOCKS"); blocks && *blocks)
        reduction.krylovBlocks = std::stoi(blocks);
    // TRACKBED_BROADBAND_DASHPOTS=N: the first N blocks with the dashpots' directions
    // (ReductionSettings::dashpotBlocks).
    if (const char* d = std::getenv("TRACKBED_BROADBAND_DASHPOTS"); d && *d)
        reduction.dashpotBlocks = std::stoi(d);
    // TRACKBED_BROADBAND_SHIFTS=f1,f2,…: Krylov sequences at these shifts (Hz).
    if (const char* sh = std::getenv("TRACKBED_BROADBAND_SHIFTS"); sh && *sh) {
        std::stringstream list(sh);
        for (std::string f; std::getline(list, f, ',');) reduction.shiftFrequenciesHz.push_back(std::stod(f));
    }
    const ReducedModel red = reduceModel(full, reduction);
    const std::vector<double> bands = resolvedBands(track, full.probes);
    testing::BroadbandLoadSettings settings;
    settings.duration = 1.0; // 1 Hz bins: the resolved bands at depth are a few Hz wide
    const auto results = testing::compareUnderBroadbandForces(full, {&red}, bands, settings).front();
    testing::printBandResults(results);
    std::set<int> compared;
    for (const auto& b : results) {
        if (!b.resolved) continue;
        compared.insert(b.probe);
        // docs/reference/acceptance-bounds.md §3.2: 10 %. A band narrower than kMinimumBins
        // is no PSD estimate, but both models answer the same force record, so the ratio still
        // compares the two responses in that band; it is held to the same bound.
        EXPECT_NEAR(b.reducedAz / b.fullAz, 1.0, 0.10)
            << b.label << " " << b.depth << " m, " << b.lowHz << "-" << b.highHz << " Hz, az";
        EXPECT_NEAR(b.reducedSzz / b.fullSzz, 1.0, 0.10)
            << b.label << " " << b.depth << " m, " << b.lowHz << "-" << b.highHz << " Hz, szz";
    }
    EXPECT_EQ(compared.size(), probes.size()) << "a resolved band at every probe";
}

} // namespace
} // namespace trackbed::track
