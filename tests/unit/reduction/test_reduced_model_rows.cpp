// Rail interpolation of the ReducedModel: cubic Hermite with dw/dx = −θy.
#include "track/reduced_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace trackbed::track {
namespace {

TEST(ReducedModelRows, HermiteRowReproducesACubicWithTheSlopeConvention) {
    // One "coordinate" whose rail rows hold a cubic's values and −slopes: Hermite
    // interpolation is exact for cubics, so any x must give the cubic itself.
    auto w = [](double x) { return 0.3 - 1.2 * x + 0.7 * x * x - 0.11 * x * x * x; };
    auto dw = [](double x) { return -1.2 + 1.4 * x - 0.33 * x * x; };
    ReducedModel red;
    red.omegaSquared = Eigen::VectorXd::Ones(2);
    for (int r = 0; r < 2; ++r) {
        std::vector<double> xs = {0.0, 0.35, 1.0, 1.2, 2.05, 3.0};
        red.rails[r].x = xs;
        red.rails[r].uzRows.resize(6, 2);
        red.rails[r].thetaYRows.resize(6, 2);
        for (int i = 0; i < 6; ++i) {
            red.rails[r].uzRows(i, 0) = w(xs[i]);
            red.rails[r].thetaYRows(i, 0) = -dw(xs[i]);
            // Second coordinate: a slope-only field that a sign error would expose.
            red.rails[r].uzRows(i, 1) = (r == 0 ? 1.0 : -1.0) * xs[i];
            red.rails[r].thetaYRows(i, 1) = (r == 0 ? -1.0 : 1.0);
        }
    }
    for (int r = 0; r < 2; ++r)
        for (double x : {0.0, 0.1, 0.35, 0.77, 1.0, 1.1, 1.9, 2.5, 3.0}) {
            double row[2];
            red.railVerticalRow(r, x, row);
            // Exact in exact arithmetic; values are O(1), so 1e-12 is round-off only.
            EXPECT_NEAR(row[0], w(x), 1e-12) << "rail " << r << " x " << x;
            EXPECT_NEAR(row[1], (r == 0 ? 1.0 : -1.0) * x, 1e-12);
            double a[4];
            const int k = red.railHermite(r, x, a);
            EXPECT_LE(red.rails[r].x[k], x);
            EXPECT_GE(red.rails[r].x[k + 1], x);
            // Partition of unity of the displacement weights.
            EXPECT_NEAR(a[0] + a[2], 1.0, 1e-14);
        }
}

} // namespace
} // namespace trackbed::track
