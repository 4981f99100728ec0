// Two reduced models of the default track (tracks/heavy-haul.toml) built from the same inputs
// with different round-off give the same coupled-run maxima (docs/reduction.md,
// "Reproducibility"): heavy-haul-study's 30 t, 100 km/h, 8-car case (FRA class 6 + Sato at
// the scenario's default A, seed 1), once on each model.
//
// 1. Model A as the coupling builds it (placeProbes, couplingReductionSettings,
//    buildFullModel, reduceModel); model B from the same FullModel with its DOFs renumbered
//    and, where the BLAS is OpenBLAS, another BLAS thread count
//    (tests/unit/reduction/round_off_variant.h). Each is written into a cache folder of its
//    own under the key the coupling looks up. About 2 × 16 min at load 5 and 3.5 GiB at a time.
//    With TRACKBED_REPRODUCIBILITY_CACHES="DIR_A;DIR_B" the two models are taken from those
//    folders instead (e.g. models built on two machines; they must hold this code's key).
// 2. The case on each, in-process; per probe the maxima of σzz within 0.5 % and of the
//    acceleration after the zero-phase low-pass at the probe's resolved band within 2 %. The
//    unfiltered and 50/100 Hz maxima are printed.
//
// Before the static block was solved for directly (track/model_reduction.h), two builds that
// differed only in the OpenBLAS thread count (1 and 2) had 839 and 840 dynamic coordinates and
// Ritz frequencies up to 9e-3 apart, and this case's maxima differed by up to 0.45 % (σzz) and
// 2.3 % (resolved acceleration; 14.6 % unfiltered). Now (docs/reduction.md, "Reproducibility"):
// 831 and 832 dynamic coordinates (the Ritz values near the cut-off are not converged and
// still move by about 1 % between builds), maxima within 0.45 % and 1.7 %, 16 % unfiltered.
// The dynamic coordinate counts are printed, not compared: the requirement is on the maxima.
//
// Label validation (builds two default-track models).
#include "run_helpers.h"
#include "study_case.h"

#include "round_off_variant.h"

#include "framework/api/registry.h"
#include "framework/run/case_runner.h"
#include "plugins/track_subgrade/reduced_model_source.h"
#include "plugins/track_subgrade/track_subgrade_coupling.h"
#include "track/assembly.h"
#include "track/model_definition.h"
#include "track/model_reduction.h"
#include "track/reduced_model_cache.h"
#include "track/track_description.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

using namespace trackbed;
using namespace trackbed::testing;

namespace {

const std::string kTrack = std::string(TRACKBED_SOURCE_DIR) + "/tracks/heavy-haul.toml";

// The case on the model in `cacheDir`; returns its summary.
nlohmann::json runOn(const std::string& name, const std::string& cacheDir) {
    Registry registry;
    registry.addTrackCoupling("track_subgrade", "FE section and equivalent track",
                              [] { return std::make_unique<track_subgrade::TrackSubgradeCoupling>(); });
    RunSettings settings;
    settings.outDir = workDir(name, true);
    settings.cacheDir = cacheDir;
    const CaseResult r = runCase(defaultTrackCase30t100(), settings, registry, {});
    EXPECT_TRUE(r.ok) << r.error;
    return readJson(r.folder + "/summary.json");
}

// Builds models A and B (step 1) into two fresh cache folders; returns them.
std::pair<std::string, std::string> buildModels() {
    const track::TrackDescription desc = track::readTrackDescription(kTrack);
    const std::vector<track::ProbePoint> points = track_subgrade::placeProbes(desc, heavyHaulStudyProbes());
    const track::ReductionSettings settings = track_subgrade::couplingReductionSettings();
    const std::string key = track::reducedModelDefinition(desc, points, settings).key;
    const std::string dirA = workDir("reproducible_cache_a", true);
    const std::string dirB = workDir("reproducible_cache_b", true);
    const track::FullModel full = track::buildFullModel(desc, points);
    track::saveReducedModel(track::reduceModel(full, settings),
                            track::reducedModelCachePath(dirA, key));
    const int threads = track::testing::openBlasThreads();
    const int otherThreads = threads > 1 ? 1 : 2;
    if (threads > 0) track::testing::setOpenBlasThreads(otherThreads);
    track::saveReducedModel(track::reduceModel(track::testing::renumberedModel(full, 7), settings),
                            track::reducedModelCachePath(dirB, key));
    if (threads > 0) track::testing::setOpenBlasThreads(threads);
    std::printf("model A: OpenBLAS threads %d; model B: DOFs renumbered, OpenBLAS threads %d\n",
                threads, threads > 0 ? otherThreads : 0);
    return {dirA, dirB};
}

double relative(const nlohmann::json& a, const nlohmann::json& b, const char* key) {
    return b.at(key).get<double>() / a.at(key).get<double>() - 1.0;
}

} // namespace

TEST(ReproducibleReduction, DefaultTrackMaximaDoNotDependOnRoundOff) {
    std::pair<std::string, std::string> dirs;
    if (const char* given = std::getenv("TRACKBED_REPRODUCIBILITY_CACHES")) {
        const std::string s = given;
        const size_t split = s.find(';');
        ASSERT_NE(split, std::string::npos)
            << "TRACKBED_REPRODUCIBILITY_CACHES = \"" << s << "\": expected \"DIR_A;DIR_B\"";
        dirs = {s.substr(0, split), s.substr(split + 1)};
        std::printf("models from %s and %s\n", dirs.first.c_str(), dirs.second.c_str());
    } else {
        dirs = buildModels();
    }
    const nlohmann::json a = runOn("reproducible_a", dirs.first);
    const nlohmann::json b = runOn("reproducible_b", dirs.second);
    const nlohmann::json& ta = a.at("track_model");
    const nlohmann::json& tb = b.at("track_model");
    std::printf("dynamic coordinates %g and %g (highest %.3f and %.3f Hz)\n",
                ta.at("dynamic_coordinates").get<double>(), tb.at("dynamic_coordinates").get<double>(),
                ta.at("max_dynamic_frequency_Hz").get<double>(),
                tb.at("max_dynamic_frequency_Hz").get<double>());

    const nlohmann::json& pa = a.at("probes");
    const nlohmann::json& pb = b.at("probes");
    ASSERT_EQ(pa.size(), pb.size());
    double worst[5] = {0, 0, 0, 0, 0};
    std::printf("depth  lateral  band   sigma_zz (kPa) diff   az resolved (m/s2) diff   az diff\n");
    for (size_t p = 0; p < pa.size(); ++p) {
        const double ds = relative(pa[p], pb[p], "max_sigma_zz_kPa");
        const double dr = relative(pa[p], pb[p], "max_az_resolved_m_s2");
        const double du = relative(pa[p], pb[p], "max_az_m_s2");
        const double d50 = relative(pa[p], pb[p], "max_az_50Hz_m_s2");
        const double d100 = relative(pa[p], pb[p], "max_az_100Hz_m_s2");
        std::printf("%5.2f  %5.2f  %5.1f  %8.3f %+9.2e   %8.4f %+9.2e   %+9.2e\n",
                    pa[p].at("depth_m").get<double>(), pa[p].at("lateral_m").get<double>(),
                    pa[p].at("resolved_band_Hz").get<double>(),
                    pa[p].at("max_sigma_zz_kPa").get<double>(), ds,
                    pa[p].at("max_az_resolved_m_s2").get<double>(), dr, du);
        const double d[5] = {ds, dr, du, d50, d100};
        for (int i = 0; i < 5; ++i) worst[i] = std::max(worst[i], std::abs(d[i]));
        // The bounds of the requirement: stress 0.5 %, acceleration in the resolved band 2 %.
        EXPECT_LE(std::abs(ds), 0.005) << "sigma_zz at probe " << p;
        EXPECT_LE(std::abs(dr), 0.02) << "resolved az at probe " << p;
    }
    std::printf("worst differences: sigma_zz %.2e, az resolved %.2e, az unfiltered %.2e, "
                "az 50 Hz %.2e, az 100 Hz %.2e\n",
                worst[0], worst[1], worst[2], worst[3], worst[4]);
}
