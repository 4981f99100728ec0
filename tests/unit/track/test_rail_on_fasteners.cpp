// A rail on discrete fasteners over rigid sleepers, through the whole pipeline (description →
// mesh → assembly → static solve): the deflection under a point load against the beam on an
// elastic (Winkler) foundation (docs/reference/closed-forms.md §1.1), w(0) = Pβ/(2k),
// β = (k/4EI)^¼, with k = fastener stiffness / spacing.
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
// The worked example of docs/reference/closed-forms.md §1.2: CHN 75 rail with E = 2.059e11,
// k = 5e7 N/m² (3e7 N/m per fastener at 0.6 m), P = 122 625 N. Everything under the rail is
// made 1e5 times stiffer than the fastener path, so the sleepers act as rigid supports.
TrackDescription rigidSupportTrack() {
    std::string t = smallTrackText(12.0);
    t = withValue(t, "rail", "youngs_modulus", "2.059e11");
    t = withValue(t, "fastener", "stiffness_vertical", "3.0e7");
    for (const char* table : {"sleeper", "layers.ballast", "layers.bedding_surface",
                              "layers.bedding_underlayer", "layers.subgrade_body", "foundation"})
        t = withValue(t, table, "youngs_modulus", "1e13");
    return parseTrackDescription(t, "rigid-support.toml");
}
} // namespace

TEST(RailOnFasteners, DeflectionUnderLoadMatchesWinklerBeam) {
    const TrackDescription track = rigidSupportTrack();
    const FullModel model = buildFullModel(track, {});
    const double p = 122625.0;
    const double ei = track.rail.material.youngsModulus * track.rail.secondMomentVertical;
    const double k = track.fastener.stiffnessVertical / track.fastener.spacing;
    const double beta = std::pow(k / (4 * ei), 0.25);
    const double w0 = p * beta / (2 * k); // docs/reference/closed-forms.md §1.2: 1.3224 mm
    EXPECT_NEAR(w0, 1.3224e-3, 1e-7);     // the closed form itself, to the quoted 4 digits
    // Over a sleeper (x = 6.3 m, sleeper 10's centre) and at mid-bay (x = 6.0 m), > 5/β from
    // both rail ends (end effects e^{−βx} < 0.5 %).
    for (double x : {6.3, 6.0}) {
        const Eigen::VectorXd f = wheelLoadVector(model, {{0, x, p}, {1, x, p}});
        const Eigen::VectorXd u = solveStatic(model, f);
        const double w = -railVerticalDisplacement(model, 0, x, u);
        std::printf("x = %.2f m: w = %.5f mm, closed form %.5f mm, ratio %.5f\n", x, w * 1e3,
                    w0 * 1e3, w / w0);
        // 2 % (docs/reference/acceptance-bounds.md §2.1): discrete supports at βs = 0.65
        // differ from the continuous foundation by a fraction of that (Timoshenko's
        // discrete-support estimate).
        EXPECT_NEAR(w / w0, 1.0, 0.02) << "x = " << x << " w = " << w;
    }
}
