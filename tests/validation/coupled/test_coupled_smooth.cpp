// Coupled run on a smooth track (no irregularity), one 30 t wagon on the small test track:
//  1. At 5 km/h the dynamic run is static: every wheel load equals the static wheel load, and
//     the probe maxima equal the quasi-static shortcut (static loads moved along the track).
//  2. The quasi-static shortcut equals the full-order static solution (trackbed static's
//     solver) for the same loads: the reduced model is exact in statics.
//  3. A wheel entering the FE section causes no jump: at 5 km/h (where the soil's own dynamics
//     are negligible, so what remains is the artefact of the hand-over from the equivalent
//     track), while the front wheelset crosses the entry blend zone, the probe stress differs
//     from the quasi-static history at the same train position by < 1 % of the peak.
//     (At 100 km/h the deep probes lag and overshoot the quasi-static history by up to 20 %
//     on this 12 m track: that is the soil's dynamic response, not an entry artefact, so a
//     comparison at speed cannot isolate the entry; docs/coupling.md.)
#include "run_helpers.h"

#include "plugins/track_subgrade/track_subgrade_coupling.h"
#include "track/assembly.h"
#include "track/static_response.h"
#include "track/track_description.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace trackbed::testing;

namespace {

const std::string kSmallTrack = std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml";
// The default velocity Verlet is stable to ω·dt < 2 (RK3 to √3); the small track's highest
// dynamic mode is ~960 Hz, so 2.5e-4 s keeps ω·dt = 1.5.
const std::string kStep = "time_step=2.5e-4";

double probeMax(const nlohmann::json& summary, double depth, double lateral, const char* key) {
    for (const auto& p : summary.at("probes"))
        if (std::abs(p.at("depth_m").get<double>() - depth) < 1e-9 &&
            std::abs(p.at("lateral_m").get<double>() - lateral) < 1e-9)
            return p.at(key).get<double>();
    ADD_FAILURE() << "no probe at depth " << depth << " lateral " << lateral;
    return NAN;
}

} // namespace

TEST(CoupledSmooth, SlowRunIsStaticAndShortcutMatchesIt) {
    const std::string dyn = workDir("slow_dynamic", true);
    const std::string qs = workDir("slow_quasistatic", true);
    const std::vector<std::string> common = {"cars=1", "axle_loads=30", "speeds=5", "irregularity=false", kStep};
    auto sets = common;
    sets.push_back("static_method=dynamic");
    ASSERT_EQ(runStudy(dyn, sets), 0);
    sets = common;
    sets.push_back("static_method=quasi-static");
    ASSERT_EQ(runStudy(qs, sets), 0);
    const auto sd = readJson(dyn + "/30t_5kmh/summary.json");
    const auto sq = readJson(qs + "/30t_5kmh/summary.json");
    // Probe maxima: 1 % (docs/reference/acceptance-bounds.md §5.1, the shortcut's required
    // accuracy), at every depth above 6 m where the stress is more than 10 % of the surface
    // value (deeper, the absolute error matters: 1 % of the surface stress).
    const double surface = probeMax(sq, 0.0, 0.0, "max_sigma_zz_kPa");
    for (double lateral : {0.0, 0.75}) {
        for (double depth : {0.0, 0.35, 0.7, 1.4, 2.2, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0}) {
            const double a = probeMax(sd, depth, lateral, "max_sigma_zz_kPa");
            const double b = probeMax(sq, depth, lateral, "max_sigma_zz_kPa");
            EXPECT_NEAR(a, b, std::max(0.01 * b, 0.01 * surface))
                << "depth " << depth << " lateral " << lateral;
        }
    }
    // Wheel loads of the wheels inside the FE section (blend weight 1): equal to the static load 147.15 kN (30 t, g = 9.81) within 0.5 % (docs/reference/acceptance-bounds.md §5.1).
    const auto wl = readCsvColumns(dyn + "/30t_5kmh/wheel_loads.csv");
    const double v = 5.0 / 3.6;
    const double x0 = sd.at("front_axle_x0_m").get<double>();
    const double start = sd.at("track_model").at("section_start_m").get<double>();
    const double end = sd.at("track_model").at("section_end_m").get<double>();
    const double blend = sd.at("track_model").at("blend_length_m").get<double>();
    // wagon-30t wheelsets behind the front one: 0, 1.86, 9.926, 11.786 m (Table 1 geometry).
    const double behind[4] = {0.0, 1.86, 9.926, 9.926 + 1.86};
    int checked = 0;
    for (size_t k = 0; k < wl.at("time_s").size(); ++k) {
        const double front = x0 + v * wl.at("time_s")[k];
        for (int i = 0; i < 4; ++i) {
            const double x = front - behind[i];
            if (x < start + blend || x > end - blend) continue; // only wheels wholly on the FE track
            for (const char* side : {"_left_kN", "_right_kN"}) {
                const std::string col = "ws" + std::to_string(i + 1) + side;
                EXPECT_NEAR(wl.at(col)[k], 147.15, 0.005 * 147.15) << col << " at x = " << x;
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 100) << "no wheel ran wholly on the FE track";

    // Entry: the front wheelset between the section start and the end of the blend zone + 1 m.
    const auto hd = readCsvColumns(dyn + "/30t_5kmh/histories.csv");
    const auto hq = readCsvColumns(qs + "/30t_5kmh/histories.csv");
    std::vector<double> frontQ, frontD;
    for (double t : hq.at("time_s")) frontQ.push_back(x0 + v * t);
    for (double t : hd.at("time_s")) frontD.push_back(x0 + v * t);
    for (const char* column : {"d0_y0_sigma_zz_kPa", "d0.7_y0_sigma_zz_kPa", "d3_y0_sigma_zz_kPa",
                               "d9_y0_sigma_zz_kPa"}) {
        const auto& q = hq.at(column);
        const double peak = *std::max_element(q.begin(), q.end());
        double worst = 0.0;
        for (size_t k = 0; k < frontD.size(); ++k) {
            if (frontD[k] < start || frontD[k] > start + blend + 1.0) continue;
            worst = std::max(worst, std::abs(hd.at(column)[k] - interpolate(frontQ, q, frontD[k])));
        }
        EXPECT_LT(worst, 0.01 * peak) << column << ": entry transient against the peak " << peak;
    }
}

TEST(CoupledSmooth, ShortcutEqualsFullOrderStatics) {
    // The coupling's static response (reduced model) against a full-order static solve for
    // eight wheel loads at arbitrary positions. Tolerance 1e-6 relative: the reduction is
    // exact in statics up to the round-off of the factorisation (~1e-10, docs/reduction.md).
    trackbed::track_subgrade::TrackSubgradeCoupling coupling;
    trackbed::CouplingSetup setup;
    setup.trackFile = kSmallTrack;
    setup.cacheDir = workDir("cache", false);
    for (double d : {0.0, 0.7, 3.0, 9.0}) setup.probes.push_back({d, 0.0, -1.0, "c"});
    const trackbed::PreparedTrack prepared = coupling.prepare(setup);
    const std::vector<int> rail = {0, 1, 0, 1, 0, 1, 0, 1};
    // Inside the section and clear of the 3 m blend zones at both ends (12 m test track).
    const std::vector<double> x = {3.5, 3.5, 5.36, 5.36, 6.6, 6.6, 8.46, 8.46};
    const std::vector<double> load = {147e3, 146e3, 148e3, 147e3, 145e3, 149e3, 147e3, 147e3};
    std::vector<double> sigma, uz;
    ASSERT_NE(coupling.quasiStatic(), nullptr);
    coupling.quasiStatic()->staticProbeResponse(rail, x, load, sigma, uz);

    const auto desc = trackbed::track::readTrackDescription(kSmallTrack);
    std::vector<trackbed::track::ProbePoint> points;
    for (const auto& p : prepared.probes) {
        trackbed::track::ProbePoint q;
        q.depth = p.depth;
        q.lateral = p.lateral;
        q.x = p.x;
        q.label = p.label;
        points.push_back(q);
    }
    const auto full = trackbed::track::buildFullModel(desc, points);
    std::vector<trackbed::track::WheelLoad> loads;
    for (size_t j = 0; j < x.size(); ++j) loads.push_back({rail[j], x[j], load[j]});
    Eigen::MatrixXd f(full.dofCount, 1);
    f.col(0) = trackbed::track::wheelLoadVector(full, loads);
    const Eigen::VectorXd u = trackbed::track::solveStatic(full, f).col(0);
    const Eigen::VectorXd s = full.probeStressZZ * u;
    for (size_t p = 0; p < sigma.size(); ++p) {
        EXPECT_NEAR(sigma[p], -s[p], 1e-6 * std::abs(s[0])) << "probe " << p;
    }
}

// `trackbed describe track --reduce` reports the reduced model a run uses: the same size as a
// run's summary on the same track and probes (both go through the plugin and the cache),
// smaller than the full model, and the second call loads it from the cache.
TEST(CoupledSmooth, DescribeTrackReportsTheReducedModelOfARun) {
    const std::string run = workDir("describe_run", false);
    ASSERT_EQ(runStudy(run, {"cars=1", "axle_loads=30", "speeds=5", "irregularity=false"}), 0);
    const auto summary = readJson(run + "/30t_5kmh/summary.json");
    std::string depths;
    for (const auto& p : summary.at("probes"))
        if (p.at("lateral_m").get<double>() == 0.0)
            depths += (depths.empty() ? "" : ",") + std::to_string(p.at("depth_m").get<double>());
    const std::string out = workDir("describe", true);
    const std::string cmd = "'" + std::string(TRACKBED_BIN) + "' describe track '" + kSmallTrack +
                            "' --reduce --coupling track_subgrade --json --cache '" + workDir("cache", false) + "' --probes " +
                            depths + " > '" + out + "/describe.json'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    ASSERT_EQ(std::system((cmd + "2").c_str()), 0);
    const auto d = readJson(out + "/describe.json");
    const auto d2 = readJson(out + "/describe.json2");
    ASSERT_TRUE(d.at("reduced_dof").is_number_integer());
    EXPECT_EQ(d.at("reduced_dof").get<long>(), summary.at("track_model").at("reduced_size").get<long>());
    EXPECT_EQ(d.at("reduced_model").at("hash"), summary.at("track_model_hash"));
    EXPECT_LT(d.at("reduced_dof").get<long>(), d.at("dof").get<long>());
    EXPECT_EQ(d2.at("reduced_model").at("origin").get<std::string>(), "cache hit");
}
