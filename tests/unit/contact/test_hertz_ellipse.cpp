// Hertz ellipse against exact elliptic-integral values and the worked wheel-on-rail example
// (docs/reference/contact-tables.md §2.3 and §2.5).
#include "contact/elliptic_integrals.h"
#include "contact/hertz_ellipse.h"

#include "common/input_error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace trackbed::contact;

namespace {
void expectRel(double value, double expected, double rel) {
    EXPECT_NEAR(value, expected, rel * std::fabs(expected)) << "expected " << expected;
}
} // namespace

TEST(EllipticIntegrals, KnownValues) {
    // K(k² = 1/2) and E(k² = 1/2), Abramowitz & Stegun Table 17.1 (16 digits); AGM is exact
    // to round-off, so 1e-13 only leaves room for accumulated rounding.
    const auto ke = completeEllipticIntegrals(std::sqrt(0.5));
    expectRel(ke.K, 1.8540746773013719, 1e-13);
    expectRel(ke.E, 1.3506438810476755, 1e-13);
    const auto circle = completeEllipticIntegrals(1.0);
    expectRel(circle.K, M_PI / 2, 1e-15);
    expectRel(circle.E, M_PI / 2, 1e-15);
}

TEST(HertzCoefficients, ExactValuesAtSeveralAngles) {
    struct Row { double thetaDeg, m, n, g8; };
    // docs/reference/contact-tables.md §2.3, printed to 4–5 digits: 0.5 % (the required
    // accuracy, docs/reference/acceptance-bounds.md §1.2) is 10× that rounding; the old
    // 45-row tables differ by up to 2.6 % and would fail.
    const Row rows[] = {{10, 6.6115, 0.3110, 0.42801}, {20, 3.8160, 0.4121, 0.60384},
                        {30, 2.7306, 0.4931, 0.72631}, {40, 2.1357, 0.5673, 0.81774},
                        {50, 1.7541, 0.6407, 0.88674}, {60, 1.4858, 0.7171, 0.93759},
                        {70, 1.2851, 0.7999, 0.97264}, {80, 1.1278, 0.8927, 0.99321}};
    for (const Row& r : rows) {
        SCOPED_TRACE(r.thetaDeg);
        const auto c = hertzCoefficientsForAngle(r.thetaDeg * M_PI / 180.0);
        expectRel(c.m, r.m, 5e-3);
        expectRel(c.n, r.n, 5e-3);
        expectRel(c.approach, r.g8, 5e-3);
    }
}

TEST(HertzCoefficients, ExactAtNinetyDegreesAndContinuousNearIt) {
    const auto c = hertzCoefficientsForAngle(M_PI / 2);
    EXPECT_DOUBLE_EQ(c.m, 1.0);
    EXPECT_DOUBLE_EQ(c.n, 1.0);
    EXPECT_DOUBLE_EQ(c.approach, 1.0);
    // Just off the circle the series branch and the AGM branch meet: m − 1 ≈ e²/8·… is
    // tiny, so both must stay within 1e-6 of the circle and ordered (m > 1 > n).
    for (double ratio : {1.0 + 1e-9, 1.0 + 5e-8, 1.0 + 1e-7, 1.0 + 1e-6}) {
        const auto d = hertzCoefficients(ratio);
        EXPECT_GT(d.m, 1.0);
        EXPECT_LT(d.n, 1.0);
        EXPECT_NEAR(d.m, 1.0, 1e-6);
        EXPECT_NEAR(d.n, 1.0, 1e-6);
    }
}

TEST(HertzCoefficients, SolvedEccentricityReproducesRatio) {
    // Independent check of the root: recompute B/A from the returned n/m with the
    // defining equation; the solver stops at ~1e-15 in ln k', so 1e-10 is loose.
    for (double ratio : {1.01, 1.4, 3.0, 10.0, 50.0, 400.0}) {
        const auto c = hertzCoefficients(ratio);
        const double kp = c.n / c.m;
        const auto ke = completeEllipticIntegrals(kp);
        const double back = (ke.E / (kp * kp) - ke.K) / (ke.K - ke.E);
        expectRel(back, ratio, 1e-10);
    }
}

TEST(HertzEllipse, WheelOnRailWorkedExample) {
    // docs/reference/contact-tables.md §2.5: R_w = 0.42 m cylinder on a R_r = 0.30 m crown,
    // N = 122 625 N, E = 2.06e11, ν = 0.3: a = 7.379 mm (rolling), b = 5.897 mm,
    // δ = 0.1228 mm, G = 4.975e-8.
    ContactCurvatures k;
    k.wheelRolling = wheelRollingCurvature(0.42, 0.0);
    k.railLateral = 1.0 / 0.30;
    const ElasticMaterial steel{2.06e11, 0.3};
    const auto e = calcHertzEllipse(k, 122625.0, steel, steel);
    // printed to 4 digits: 0.1 % covers the rounding
    expectRel(e.a, 7.379e-3, 1e-3);
    expectRel(e.b, 5.897e-3, 1e-3);
    expectRel(e.approach, 0.1228e-3, 1e-3);
    expectRel(e.contactConstant, 4.975e-8, 1e-3);
    expectRel(e.theta * 180 / M_PI, 80.406, 1e-4);
    // The R500 crown value of docs/reference/contact-tables.md §1.4 (G = 4.574e-8) checks the
    // curvature dependence.
    k.railLateral = 1.0 / 0.50;
    expectRel(calcHertzEllipse(k, 1.0, steel, steel).contactConstant, 4.574e-8, 1e-3);
}

TEST(HertzEllipse, AxesSwapWhenLateralCurvatureIsSmaller) {
    // Same bodies with rolling and lateral planes exchanged: the long axis must follow the
    // smaller curvature, so a and b exchange exactly (same formula, same round-off).
    const ElasticMaterial steel;
    ContactCurvatures k1, k2;
    k1.wheelRolling = 2.0;
    k1.railLateral = 3.0;
    k2.wheelLateral = 2.0;
    k2.railRolling = 3.0;
    const auto e1 = calcHertzEllipse(k1, 1e5, steel, steel);
    const auto e2 = calcHertzEllipse(k2, 1e5, steel, steel);
    EXPECT_GT(e1.a, e1.b);
    EXPECT_DOUBLE_EQ(e1.a, e2.b);
    EXPECT_DOUBLE_EQ(e1.b, e2.a);
    EXPECT_DOUBLE_EQ(e1.approach, e2.approach);
}

TEST(HertzEllipse, RejectsNonElliptic) {
    ContactCurvatures k;
    k.wheelRolling = 2.0;
    k.wheelLateral = -4.0; // concave wheel deeper than the rail crown
    k.railLateral = 3.0;
    EXPECT_THROW(calcHertzEllipse(k, 1e5, {}, {}), trackbed::NumericalError);
}

TEST(HertzEllipse, ShapeScalesWithLoadAsHertz) {
    // a, b ∝ N^{1/3} and δ ∝ N^{2/3}: 8× the load doubles the axes and quadruples δ.
    ContactCurvatures k;
    k.wheelRolling = wheelRollingCurvature(0.42, 0.05);
    k.railLateral = 1.0 / 0.3;
    const auto shape = calcHertzEllipseShape(k, {}, {});
    const auto e1 = shape.atLoad(1e4), e8 = shape.atLoad(8e4);
    EXPECT_NEAR(e8.a, 2 * e1.a, 1e-15);
    EXPECT_NEAR(e8.b, 2 * e1.b, 1e-15);
    EXPECT_NEAR(e8.approach, 4 * e1.approach, 1e-17);
    EXPECT_EQ(shape.atLoad(-1.0).a, 0.0); // no load, no ellipse
    EXPECT_DOUBLE_EQ(shape.atLoad(-1.0).contactConstant, e1.contactConstant);
}
