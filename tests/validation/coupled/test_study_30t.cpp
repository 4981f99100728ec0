// The heavy-haul study at 30 t on the default track, 8-car train, against the study's own
// figures (scenarios/heavy-haul-study/reference/, the study's Tables 3 and 7). Bounds are the
// issue's: static bedding-surface stress within ±15 % of 48.98 kPa; σ(0.7)/σ(0), σ(3.0)/σ(0),
// σ(9.0)/σ(0) within ±20 % of the study's ratios; dynamic stress coefficient at 100 km/h in
// [1.1, 1.4]; bedding-surface acceleration at 100 km/h within a factor 1.5 of 7.22 m/s²;
// stress and acceleration non-decreasing with speed in the mean over seeds.
// Long (tens of minutes on 2 cores): label `study` as well as `validation`.
#include "run_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

using namespace trackbed::testing;

namespace {

struct Maxima {
    double sigma = 0, az = 0;
};

// Mean over seeds of the centreline maxima at one depth.
Maxima meanAt(const nlohmann::json& summary, double speed, double depth) {
    Maxima m;
    int n = 0;
    for (const auto& c : summary.at("cases")) {
        if (c.at("status") != "ok" || c.at("speed_kmh").get<double>() != speed) continue;
        for (const auto& p : c.at("probes"))
            if (p.at("lateral_m").get<double>() == 0.0 &&
                std::abs(p.at("depth_m").get<double>() - depth) < 1e-9) {
                m.sigma += p.at("max_sigma_zz_kPa").get<double>();
                m.az += p.at("max_az_m_s2").get<double>();
                ++n;
            }
    }
    EXPECT_GT(n, 0) << "no case at " << speed << " km/h";
    if (n) {
        m.sigma /= n;
        m.az /= n;
    }
    return m;
}

} // namespace

TEST(Study30t, AgainstTheStudy) {
    const std::string out = workDir("study_30t", false); // finished cases are kept between runs
    std::ostringstream cmd;
    cmd << "'" << TRACKBED_BIN << "' run heavy-haul-study --quiet --out '" << out << "' --cache '"
        << workDir("cache_default", false) << "' --set axle_loads=30 --set speeds=5,50,100 --set seeds=1,2";
    ASSERT_EQ(std::system(cmd.str().c_str()), 0);
    const auto s = readJson(out + "/summary.json");
    const Maxima st0 = meanAt(s, 5, 0.0), st07 = meanAt(s, 5, 0.7), st3 = meanAt(s, 5, 3.0),
                 st9 = meanAt(s, 5, 9.0);
    EXPECT_NEAR(st0.sigma, 48.98, 0.15 * 48.98) << "static bedding-surface stress";
    EXPECT_NEAR(st07.sigma / st0.sigma, 24.34 / 48.98, 0.20 * 24.34 / 48.98) << "σ(0.7)/σ(0)";
    EXPECT_NEAR(st3.sigma / st0.sigma, 8.42 / 48.98, 0.20 * 8.42 / 48.98) << "σ(3.0)/σ(0)";
    EXPECT_NEAR(st9.sigma / st0.sigma, 5.16 / 48.98, 0.20 * 5.16 / 48.98) << "σ(9.0)/σ(0)";
    const Maxima v50 = meanAt(s, 50, 0.0), v100 = meanAt(s, 100, 0.0);
    const double coefficient = v100.sigma / st0.sigma;
    EXPECT_GE(coefficient, 1.1);
    EXPECT_LE(coefficient, 1.4);
    EXPECT_GE(v100.az, 7.22 / 1.5);
    EXPECT_LE(v100.az, 7.22 * 1.5);
    EXPECT_LE(v50.sigma, v100.sigma);
    EXPECT_LE(v50.az, v100.az);
    EXPECT_LE(st0.sigma, v50.sigma);
}
