// The default integrator against a converged reference on the default track: heavy-haul-study's
// 30 t, 100 km/h case with FRA 6 + Sato irregularity (seed 1), one wagon, run with velocity
// Verlet at the default 2.5e-4 s and with RK3 at 6.25e-5 s (converged: halving it again moves
// the 8-car maxima by < 0.01 % in stress and < 0.07 % in acceleration, docs/coupling.md).
// Bounds at every probe (18 depths, centreline and under the rail): peak σzz within 0.5 %,
// peak az within 4 %, peak az after the 100 Hz low-pass within 1.5 %. The 8-car case
// measured 0.10 %, 1.9 % and 0.41 % (docs/coupling.md, "Time step and integrator"); the bounds
// leave room for another train length and irregularity sample, and hold the default to the
// accuracy that table documents.
// Needs the default track's reduced model (built once into the shared cache, ~5 min):
// labels validation and study.
#include "run_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

using namespace trackbed::testing;

namespace {

nlohmann::json runCase(const std::string& name, const std::string& sets) {
    const std::string out = workDir(name, false); // finished cases are kept between runs
    std::ostringstream cmd;
    cmd << "'" << TRACKBED_BIN << "' run heavy-haul-study --quiet --out '" << out << "' --cache '"
        << workDir("cache_default", false) << "' --set axle_loads=30 --set speeds=5,100 --set cars=1 "
        << sets;
    EXPECT_EQ(std::system(cmd.str().c_str()), 0) << cmd.str();
    return readJson(out + "/30t_100kmh_seed1/summary.json");
}

} // namespace

TEST(IntegratorAccuracy, DefaultVerletMatchesConvergedRk3) {
    const auto verlet = runCase("integrator_verlet", "");
    const auto reference = runCase("integrator_rk3_fine", "--set integrator=rk3 --set time_step=6.25e-5");
    ASSERT_NE(verlet.at("method").get<std::string>().find("velocity Verlet fixed step 0.00025"),
              std::string::npos)
        << verlet.at("method");
    ASSERT_NE(reference.at("method").get<std::string>().find("Runge-Kutta 3"), std::string::npos);
    const auto& a = verlet.at("probes");
    const auto& b = reference.at("probes");
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), 36u);
    double worst[3] = {0, 0, 0};
    for (size_t i = 0; i < a.size(); ++i) {
        const char* keys[3] = {"max_sigma_zz_kPa", "max_az_m_s2", "max_az_100Hz_m_s2"};
        const double bounds[3] = {0.005, 0.04, 0.015};
        for (int k = 0; k < 3; ++k) {
            const double x = a[i].at(keys[k]).get<double>(), r = b[i].at(keys[k]).get<double>();
            const double rel = std::abs(x / r - 1);
            worst[k] = std::max(worst[k], rel);
            EXPECT_LE(rel, bounds[k]) << keys[k] << " at depth " << a[i].at("depth_m") << ", lateral "
                                      << a[i].at("lateral_m") << ": " << x << " against " << r;
        }
    }
    std::printf("worst relative differences: sigma_zz %.3f %%, az %.3f %%, az (100 Hz) %.3f %%\n",
                100 * worst[0], 100 * worst[1], 100 * worst[2]);
}
