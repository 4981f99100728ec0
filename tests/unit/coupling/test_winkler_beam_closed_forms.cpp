// The winkler_beam coupling's beam against closed forms: the infinite beam's influence
// function carries the load; the foundation fit inverts the point stiffness; the sine modes of
// the simply supported beam converge to the infinite beam's static deflection within the
// bound of their truncation; the residual compliance is what the modes leave out.
#include "plugins/winkler_beam/modal_winkler_beam.h"
#include "plugins/winkler_beam/winkler_foundation.h"
#include "winkler_test_system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace trackbed::winkler_beam;

namespace {
const WinklerBeamProperties kRail = test_systems::heavyHaulLikeTrack().rail;
}

TEST(WinklerFoundation, FoundationCarriesTheLoad) {
    // ∫ k G(x) dx = 1: the foundation's reaction balances a unit load. Composite Simpson over
    // ±40/β (the tail beyond is e^{−40}); 20 000 panels make its error < 1e-12.
    const double b = kRail.beta();
    const int n = 20000;
    const double a = -40.0 / b, h = 80.0 / b / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * staticInfluence(kRail, a + i * h);
    }
    EXPECT_NEAR(kRail.foundationStiffness * sum * h / 3.0, 1.0, 1e-9);
    EXPECT_NEAR(staticInfluence(kRail, 0.0), 1.0 / kRail.pointStiffness(), 1e-15 / kRail.pointStiffness());
    // The deflection changes sign at βx = 3π/4 (cos + sin = 0).
    EXPECT_NEAR(staticInfluence(kRail, 0.75 * M_PI / b), 0.0, 1e-16 / kRail.pointStiffness());
}

TEST(WinklerFoundation, FitInvertsThePointStiffness) {
    for (const double K : {2e7, 9.9e7, 4e8}) {
        WinklerBeamProperties p = kRail;
        p.foundationStiffness = foundationStiffnessFor(K, p.bendingStiffness);
        // Rounding of a cube root and a fourth root: a few ulps.
        EXPECT_NEAR(p.pointStiffness(), K, 1e-13 * K);
    }
}

TEST(ModalWinklerBeam, ModesConvergeToTheInfiniteBeam) {
    // Static deflection under a load near mid-span of the modes alone, Σ φ_n²/K_n, against the closed form G(0).
    // Every term is positive, so the truncated sum stays below it; the tail is at most
    // (2/L) Σ_{n>N} 1/(EI κ_n⁴) ≤ 2/(3π EI κ_N³) (sum of a decreasing function below its
    // integral from κ_N). The images of the load beyond the simply supported ends
    // (e^{−βL/2} ≈ 1e-22 here) do not count.
    const double length = 100.0, x = 47.3;
    const double exact = staticInfluence(kRail, 0.0);
    double previousError = exact;
    for (const double cutoffHz : {300.0, 1000.0, 3000.0, 10000.0}) {
        const ModalWinklerBeam beam(kRail, 0.0, length, 2 * M_PI * cutoffHz);
        const int n = beam.modeCount();
        ASSERT_GT(n, 0);
        std::vector<double> phi(n);
        beam.modeShapes(x, phi.data());
        const double modal = beam.modalStaticCompliance(phi.data(), phi.data());
        const double kappaN = n * M_PI / length;
        const double bound = 2.0 / (3.0 * M_PI * kRail.bendingStiffness * std::pow(kappaN, 3));
        const double error = exact - modal;
        EXPECT_GT(error, 0.0) << cutoffHz << " Hz";
        EXPECT_LT(error, bound) << cutoffHz << " Hz, " << n << " modes";
        EXPECT_LT(error, previousError) << cutoffHz << " Hz";
        previousError = error;
        // The residual compliance is the rest, to rounding.
        EXPECT_NEAR(beam.residualCompliance(x, phi.data(), x, phi.data()), error, 1e-12 * exact);
    }
}

TEST(ModalWinklerBeam, ModeShapesAreSines) {
    // The recurrence against std::sin at every mode of a 256 m beam at 300 Hz (~180 modes);
    // its rounding grows about linearly with n: 1e-12 holds with a wide margin.
    const ModalWinklerBeam beam(kRail, -10.0, 256.0, 2 * M_PI * 300.0);
    std::vector<double> phi(beam.modeCount());
    for (const double x : {-3.0, 17.3, 118.0, 239.9}) {
        beam.modeShapes(x, phi.data());
        for (int i = 0; i < beam.modeCount(); ++i)
            EXPECT_NEAR(phi[i], std::sin((i + 1) * M_PI * (x + 10.0) / 256.0), 1e-12) << i;
    }
    // ω_n² = (EI κ_n⁴ + k)/m up to the cut-off, and the next mode above it.
    const double wc = 2 * M_PI * 300.0;
    EXPECT_LE(beam.maxFrequency(), wc);
    const double kappaNext = (beam.modeCount() + 1) * M_PI / 256.0;
    EXPECT_GT((kRail.bendingStiffness * std::pow(kappaNext, 4) + kRail.foundationStiffness) / kRail.massPerLength,
              wc * wc);
}

TEST(ModalWinklerBeam, TabulatedModalComplianceMatchesTheSum) {
    // The table (cubic Hermite in θ, 64 points per period of the highest mode) against the sum
    // over the modes: each cosine is read within (π/32)⁴/384 ≈ 2.4e-7 of itself, so the error
    // is below 2.4e-7 Σ_n 1/K_n; 3e-7 leaves room for the rounding of both sums.
    const ModalWinklerBeam beam(kRail, -10.0, 256.0, 2 * M_PI * 300.0);
    const int n = beam.modeCount();
    std::vector<double> phi1(n), phi2(n);
    const double bound = 3e-7 * beam.modalCompliance().sum();
    for (const double x1 : {-3.0, 17.3, 118.0})
        for (const double dx : {0.0, 0.013, 1.86, 7.3, 100.0}) {
            const double x2 = x1 + dx;
            beam.modeShapes(x1, phi1.data());
            beam.modeShapes(x2, phi2.data());
            EXPECT_NEAR(beam.modalStaticCompliance(x1, x2), beam.modalStaticCompliance(phi1.data(), phi2.data()),
                        bound)
                << x1 << " " << x2;
        }
}
