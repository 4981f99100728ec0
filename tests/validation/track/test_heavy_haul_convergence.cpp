// The heavy-haul track under one static 30 t axle (147.15 kN per wheel) over the sleeper at
// mid-length: (1) mesh convergence of σzz at the top of the bedding surface under the
// centreline and under the rail — two successive refinements each change it by < 3 %;
// (2) boundary influence — σzz at the probes changes by < 3 % when the model is made 50 %
// longer and wider (the static counterpart of test_heavy_haul_reflections.cpp).
#include "track/assembly.h"
#include "track/static_response.h"
#include "track/track_description.h"
#include "track_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace trackbed::track;
using namespace trackbed::track::testing;

namespace {
const double kWheel = 30e3 * 9.81 / 2;

// σzz (compression positive, Pa) at depth 0 under the centreline and under the left rail,
// and at 3 m under the centreline, for one axle at the mid-length sleeper.
std::array<double, 3> axleStress(const std::string& text, const char* name) {
    const TrackDescription d = parseTrackDescription(text, name);
    const double x = 0.5 * d.modelLength;
    const FullModel model = buildFullModel(
        d, {{0.0, 0.0, x, "c"}, {0.0, d.rail.lateralPosition, x, "l"}, {3.0, 0.0, x, "c3"}});
    const Eigen::VectorXd u = solveStatic(model, wheelLoadVector(model, {{0, x, kWheel}, {1, x, kWheel}}));
    const Eigen::VectorXd s = -(model.probeStressZZ * u);
    std::printf("%s: %d DOF, sigma_zz = %.3f (centre), %.3f (rail), %.3f (3 m) kPa\n", name,
                model.dofCount, s[0] / 1e3, s[1] / 1e3, s[2] / 1e3);
    return {s[0], s[1], s[2]};
}

// The default mesh refined by r < 1: sizes scaled by r, the growth ratio brought towards 1.
std::string refined(std::string t, double r) {
    const TrackDescription d = parseTrackDescription(t, "default");
    t = withValue(t, "mesh", "size_under_track", std::to_string(d.mesh.sizeUnderTrack * r));
    t = withValue(t, "mesh", "size_along_track", std::to_string(d.mesh.sizeAlongTrack * r));
    t = withValue(t, "mesh", "size_far", std::to_string(d.mesh.sizeFar * r));
    return withValue(t, "mesh", "growth", std::to_string(1.0 + (d.mesh.growth - 1.0) * r));
}
} // namespace

TEST(HeavyHaulStatic, BeddingSurfaceStressConvergesWithMesh) {
    // The default mesh and two refinements (sizes × 0.75, × 0.56) on a 33-bay (19.8 m) model,
    // which keeps the finest within memory; the length effect is the other test.
    const std::string base = withValue(heavyHaulText(), "model", "length", "19.8");
    const auto a = axleStress(refined(base, 1.0), "default mesh");
    const auto b = axleStress(refined(base, 0.75), "refined x 0.75");
    const auto c = axleStress(refined(base, 0.5625), "refined x 0.5625");
    // The bedding-surface stress under the centreline and under the rail: 3 %
    // (docs/reference/acceptance-bounds.md §2.4), for each refinement step.
    for (int p = 0; p < 2; ++p) {
        EXPECT_LT(std::fabs(b[p] - a[p]) / std::fabs(b[p]), 0.03) << "probe " << p;
        EXPECT_LT(std::fabs(c[p] - b[p]) / std::fabs(c[p]), 0.03) << "probe " << p;
        std::printf("probe %d: steps change it by %.2f %% and %.2f %%\n", p,
                    100 * std::fabs(b[p] - a[p]) / std::fabs(b[p]),
                    100 * std::fabs(c[p] - b[p]) / std::fabs(c[p]));
    }
}

TEST(HeavyHaulStatic, LongerAndWiderModelChangesProbeStressLittle) {
    const std::string base = heavyHaulText();
    const auto a = axleStress(base, "default size");
    // 1.5 × 67 = 100.5 → 101 bays (an odd count keeps a sleeper at mid-length), 60.6 m.
    std::string big = withValue(base, "model", "length", "60.6");
    big = withValue(big, "foundation", "width", "82.65");
    const auto b = axleStress(big, "1.5 x longer and wider");
    for (int p = 0; p < 3; ++p)
        EXPECT_LT(std::fabs(b[p] - a[p]) / std::fabs(b[p]), 0.03) << "probe " << p; // docs/reference/acceptance-bounds.md §2.5
}
