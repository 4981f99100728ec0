// The track off the FE section against the section, on the default track
// (tracks/heavy-haul.toml): heavy-haul-study's 30 t, 100 km/h, 8-car case (FRA class 6 + Sato
// at the scenario's default A, the rail-top PSD continuous at the 1 m switch; seed 1).
//
// 1. The case as run (wheels on the FE section while they are on it, on the equivalent track
//    before and after).
// 2. The same case with every wheel on the equivalent track (the section not loaded): the same
//    irregularity, train and times, so that at the same places the only difference is the
//    track. Over the section's range (blend weight 1) the wheel-load standard deviation in each
//    band (0.5–5, 5–50, 50–300 Hz) on the equivalent track is within 15 % of that on the FE
//    section, and no wheel loses contact on the equivalent track unless it does on the section.
// 3. Within run 1, off the section against on it: no wheel loses contact off the section unless
//    it does on it, and the 50–300 Hz standard deviation within 15 %. The two lower bands are
//    printed, not bounded: they compare different stretches of one irregularity sample (34 m on
//    the section, ~100 m after it), and the stretches themselves differ more than 15 % (on the
//    section's two halves, 3–20 m and 20–37 m, the 0.5–5 Hz standard deviation is 14.4 and
//    25.2 kN in this case), so such a bound would test the sample, not the track.
// Before the equivalent track matched the section (one mass of 14.7 t on 1.24e8 N/m per
// wheel) the 50–300 Hz standard deviation off the section was 6.6 times that on it, the largest
// off-section load 751 kN, and wheels lost contact 1.9 m after leaving the section.
//
// Needs the default track's reduced model (built once into the shared cache, ~5 min): labels
// validation and study.
#include "run_helpers.h"
#include "study_case.h"
#include "wheel_load_bands.h"

#include "framework/api/registry.h"
#include "framework/run/case_runner.h"
#include "plugins/track_subgrade/track_subgrade_coupling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace trackbed;
using namespace trackbed::testing;

namespace {

const std::vector<WheelLoadBand> kBands = {{0.5, 5.0}, {5.0, 50.0}, {50.0, 300.0}};
// Loads of 64 wheels sampled at 2 kHz over seconds: the band statistics of one run are not the
// question here, the track is; 15 % is the bound the comparison is held to.
constexpr double kBound = 0.15;

std::string run(const std::string& name, const std::string& coupling) {
    Registry registry;
    registry.addTrackCoupling("track_subgrade", "FE section and equivalent track",
                              [] { return std::make_unique<track_subgrade::TrackSubgradeCoupling>(); });
    registry.addTrackCoupling("equivalent_only", "every wheel on the equivalent track",
                              [] { return std::make_unique<track_subgrade::TrackSubgradeCoupling>(false); });
    RunSettings settings;
    settings.outDir = workDir(name, true);
    settings.cacheDir = workDir("cache_default", false);
    CaseSpec spec = defaultTrackCase30t100();
    spec.coupling = coupling;
    const CaseResult r = runCase(spec, settings, registry, {});
    EXPECT_TRUE(r.ok) << r.error;
    return r.folder;
}

void print(const char* what, const WheelLoadBandStatistics& s) {
    std::printf("%-44s std %6.2f %6.2f %6.2f kN (0.5-5, 5-50, 50-300 Hz), max %6.1f kN, lost %ld of %ld\n",
                what, s.std[0], s.std[1], s.std[2], s.maxLoad, s.lost, s.samples);
}

} // namespace

TEST(OffSectionTrack, WheelLoadsMatchTheSection) {
    const std::string fe = run("off_section_fe", "track_subgrade");
    const std::string eq = run("off_section_equivalent", "equivalent_only");
    const SectionRange range = sectionRange(fe);
    auto on = [&](double x) { return range.on(x); };
    auto off = [&](double x) { return range.off(x); };

    // 2. Same places, the two tracks.
    const WheelLoadBandStatistics section = wheelLoadBandStatistics(fe, kBands, on);
    const WheelLoadBandStatistics equivalent = wheelLoadBandStatistics(eq, kBands, on);
    print("FE section, on its range", section);
    print("equivalent track, on the section's range", equivalent);
    ASSERT_EQ(section.samples, equivalent.samples);
    for (size_t b = 0; b < kBands.size(); ++b)
        EXPECT_LE(std::abs(equivalent.std[b] / section.std[b] - 1.0), kBound)
            << kBands[b].lowHz << "-" << kBands[b].highHz << " Hz: " << equivalent.std[b] << " kN against "
            << section.std[b] << " kN";
    if (section.lost == 0) {
        EXPECT_EQ(equivalent.lost, 0) << "first at x = " << equivalent.firstLossX << " m";
    }

    // 3. One run, off the section against on it.
    const WheelLoadBandStatistics offSection = wheelLoadBandStatistics(fe, kBands, off);
    print("FE run, off the section", offSection);
    // The same two sets of places in run 2, where the track is the same everywhere: what is
    // left of the lower bands' off/on ratio there is the irregularity, not the track.
    const WheelLoadBandStatistics equivalentOff = wheelLoadBandStatistics(eq, kBands, off);
    for (size_t b = 0; b < kBands.size(); ++b)
        std::printf("off / on, %g-%g Hz: %.3f (the same places, equivalent track everywhere: %.3f)\n",
                    kBands[b].lowHz, kBands[b].highHz, offSection.std[b] / section.std[b],
                    equivalentOff.std[b] / equivalent.std[b]);
    EXPECT_LE(std::abs(offSection.std[2] / section.std[2] - 1.0), kBound);
    if (section.lost == 0) {
        EXPECT_EQ(offSection.lost, 0) << "first at x = " << offSection.firstLossX << " m";
    }
}
