// Kalker coefficients (table points, stated interpolation), creep coefficients, creep forces
// with the study's signs, creepages from wheelset kinematics, saturation.
#include "contact/contact_model_spec.h"
#include "contact/creepage.h"
#include "contact/kalker_creep.h"

#include "common/input_error.h"
#include "common/toml_input.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace trackbed::contact;

namespace {
// a/b is formed by one division and the row index by one more: the row weight w is then
// ~1e-15 away from 0, which moves a coefficient by ~1e-14. 1e-12 is "exact" for the table.
constexpr double kExact = 1e-12;
} // namespace

TEST(KalkerCoefficients, TablePointsExact) {
    struct Point { double a, b, nu, c11, c22, c23, c33; };
    // Values of Kalker (1990) Table E.3 (docs/reference/contact-tables.md §3.2–3.3).
    const Point pts[] = {
        {0.5, 1.0, 0.25, 3.62, 3.01, 0.929, 1.93}, {0.1, 1.0, 0.0, 2.51, 2.51, 0.334, 6.42},
        {0.8, 1.0, 0.25, 3.91, 3.41, 1.25, 1.37},  {1.0, 1.0, 0.5, 5.20, 3.98, 1.63, 1.16},
        {1.0, 0.3, 0.5, 7.34, 7.51, 5.01, 0.446},  {1.0, 0.1, 0.25, 11.7, 12.8, 14.6, 0.526},
        {2.0, 1.0, 0.0, 4.37, 4.37, 2.35, 0.958},  {0.9, 1.0, 0.5, 5.12, 3.82, 1.51, 1.27}};
    for (const Point& p : pts) {
        SCOPED_TRACE(testing::Message() << "a=" << p.a << " b=" << p.b << " nu=" << p.nu);
        const auto c = kalkerCoefficients(p.a, p.b, p.nu);
        EXPECT_NEAR(c.c11, p.c11, kExact);
        EXPECT_NEAR(c.c22, p.c22, kExact);
        EXPECT_NEAR(c.c23, p.c23, kExact);
        EXPECT_NEAR(c.c33, p.c33, kExact);
    }
}

TEST(KalkerCoefficients, LinearInterpolationInGAndNu) {
    // g = a/b = 0.35 is halfway between the 0.3 and 0.4 rows (ν = 0.25).
    const auto mid = kalkerCoefficients(0.35, 1.0, 0.25);
    EXPECT_NEAR(mid.c11, 0.5 * (3.44 + 3.53), kExact);
    EXPECT_NEAR(mid.c23, 0.5 * (0.715 + 0.823), kExact);
    // ν = 0.3 by linear interpolation must reproduce VTCM's ν = 0.3 table
    // (docs/reference/contact-tables.md §3.4), printed to 4 digits: 6e-4 covers its rounding.
    // C33 is left out because its ν = 0.5 column was itself derived from that table.
    const double vtcmC11[10] = {3.618, 3.658, 3.712, 3.788, 3.862, 3.958, 4.042, 4.138, 4.232, 4.336};
    const double vtcmC22[10] = {2.522, 2.636, 2.762, 2.900, 3.036, 3.174, 3.320, 3.458, 3.596, 3.732};
    const double vtcmC23[10] = {0.5246, 0.6442, 0.7498, 0.8538, 0.9572, 1.060, 1.170, 1.280, 1.390, 1.502};
    for (int i = 0; i < 10; ++i) {
        const auto c = kalkerCoefficients(0.1 * (i + 1), 1.0, 0.3);
        EXPECT_NEAR(c.c11, vtcmC11[i], 6e-4) << "row " << i;
        EXPECT_NEAR(c.c22, vtcmC22[i], 6e-4) << "row " << i;
        EXPECT_NEAR(c.c23, vtcmC23[i], 6e-4) << "row " << i;
    }
    const double vtcmBC11[9] = {4.436, 4.572, 4.748, 4.984, 5.302, 5.770, 6.540, 7.988, 11.94};
    for (int i = 0; i < 9; ++i)
        EXPECT_NEAR(kalkerCoefficients(1.0, 0.9 - 0.1 * i, 0.3).c11, vtcmBC11[i], 6e-3) << i;
}

TEST(KalkerCoefficients, ContinuousAcrossRoundAndSmallG) {
    // Both branches share the g = 1 row; below g = 0.1 the asymptotic continuation starts
    // from the g = 0.1 row. A step of 1e-9 in g may move a coefficient by ~1e-7 at most.
    for (double nu : {0.0, 0.25, 0.4}) {
        const auto below = kalkerCoefficients(1.0 - 1e-9, 1.0, nu);
        const auto above = kalkerCoefficients(1.0, 1.0 - 1e-9, nu);
        EXPECT_NEAR(below.c11, above.c11, 1e-6);
        EXPECT_NEAR(below.c23, above.c23, 1e-6);
        for (bool aOverB : {true, false}) {
            const double a0 = aOverB ? 0.1 : 1.0, b0 = aOverB ? 1.0 : 0.1;
            const double a1 = aOverB ? 0.1 - 1e-9 : 1.0, b1 = aOverB ? 1.0 : 0.1 - 1e-9;
            const auto at = kalkerCoefficients(a0, b0, nu), under = kalkerCoefficients(a1, b1, nu);
            EXPECT_NEAR(at.c11, under.c11, 1e-6);
            EXPECT_NEAR(at.c22, under.c22, 1e-6);
            EXPECT_NEAR(at.c23, under.c23, 1e-6);
            EXPECT_NEAR(at.c33, under.c33, 1e-6);
        }
    }
    // Far below the table the asymptotes take over: C23 ~ √g for a << b.
    EXPECT_LT(kalkerCoefficients(0.02, 1.0, 0.25).c23, kalkerCoefficients(0.1, 1.0, 0.25).c23);
}

TEST(CreepCoefficients, MagnitudesForRoundContact) {
    // a = b = 6 mm, G = 8.24e10 Pa, ν = 0.25 (C11 4.12, C22 3.67, C23 1.47, C33 1.19):
    // G c² = 8.24e10 · 3.6e-5 = 2.9664e6 N. Products of exact decimals: 1e-12 relative.
    const auto f = calcCreepCoefficients(6e-3, 6e-3, 8.24e10, 0.25);
    EXPECT_NEAR(f.f11, 2.9664e6 * 4.12, 1e-12 * f.f11);
    EXPECT_NEAR(f.f22, 2.9664e6 * 3.67, 1e-12 * f.f22);
    EXPECT_NEAR(f.f23, 2.9664e6 * 6e-3 * 1.47, 1e-12 * f.f23);
    EXPECT_NEAR(f.f33, 2.9664e6 * 3.6e-5 * 1.19, 1e-12 * f.f33);
}

namespace {
WheelContactPoint conicalWheel(double r, double delta) { return {r, delta, 0.7465}; }
} // namespace

TEST(Creepage, LateralVelocityAndYawOnCentredWheelset) {
    // V = 20 m/s, ẏ = 0.1 m/s, ψ = 2 mrad, δ = 0.05 rad both wheels, r = r0 = 0.42 m.
    WheelsetKinematics k;
    k.speed = 20.0;
    k.nominalRollingRadius = 0.42;
    k.lateralVelocity = 0.1;
    k.yaw = 0.002;
    const auto c = calcWheelsetCreepages(k, conicalWheel(0.42, 0.05), conicalWheel(0.42, 0.05));
    // ξy = (ẏ − Vψ) cos δ / V = 0.06 cos 0.05 / 20; ξsp = ∓ sin δ / r0 (left −, right +).
    // Exact arithmetic on the same formula: 1e-15 absolute is round-off.
    const double xiY = 0.06 * std::cos(0.05) / 20.0;
    EXPECT_NEAR(c.left.lateral, xiY, 1e-15);
    EXPECT_NEAR(c.right.lateral, xiY, 1e-15);
    EXPECT_NEAR(c.left.longitudinal, 0.0, 1e-15);
    EXPECT_NEAR(c.left.spin, -std::sin(0.05) / 0.42, 1e-14);
    EXPECT_NEAR(c.right.spin, std::sin(0.05) / 0.42, 1e-14);

    const auto f = calcCreepCoefficients(7e-3, 6e-3, 8.24e10, 0.25);
    const auto fl = calcCreepForces(f, c.left), fr = calcCreepForces(f, c.right);
    // Net lateral creep force opposes the net lateral sliding (ẏ − Vψ > 0 → force < 0); the
    // spin parts cancel between the wheels, so the sum is exactly −2 f22 ξy.
    EXPECT_LT(fl.fy + fr.fy, 0.0);
    EXPECT_NEAR(fl.fy + fr.fy, -2.0 * f.f22 * xiY, 1e-9 * f.f22 * xiY);
    // Magnitude: f22 ≈ 8.24e10·4.2e-5·C22(6/7 → b/a = 0.857) ≈ 1.3e7 N, so ≈ 3.9e4 N per wheel
    // before the spin term; check the order of magnitude independently of the formula.
    EXPECT_GT(std::fabs(fl.fy + fr.fy), 2 * 2.0e4);
    EXPECT_LT(std::fabs(fl.fy + fr.fy), 2 * 8.0e4);
    // Spin moment follows Mz = f23 ξy − f33 ξsp.
    EXPECT_NEAR(fl.mz, f.f23 * c.left.lateral - f.f33 * c.left.spin, 1e-9 * std::fabs(fl.mz));
}

TEST(Creepage, DisplacedWheelsetSteersBackToCentre) {
    // Wheelset moved 5 mm to the left on a 1:20 cone: r_L = r0 + 0.05·y, r_R = r0 − 0.05·y.
    WheelsetKinematics k;
    k.speed = 20.0;
    k.nominalRollingRadius = 0.42;
    k.lateralDisplacement = 0.005;
    const double lambda = 0.05, y = 0.005;
    const auto c = calcWheelsetCreepages(k, conicalWheel(0.42 + lambda * y, lambda),
                                         conicalWheel(0.42 - lambda * y, lambda));
    // ξx = 1 − r/r0 = ∓ λy/r0
    EXPECT_NEAR(c.left.longitudinal, -lambda * y / 0.42, 1e-15);
    EXPECT_NEAR(c.right.longitudinal, lambda * y / 0.42, 1e-15);
    const auto f = calcCreepCoefficients(7e-3, 6e-3, 8.24e10, 0.25);
    const auto fl = calcCreepForces(f, c.left), fr = calcCreepForces(f, c.right);
    // Left wheel pushed forward, right backward: yaw moment about +z is
    // Mz = −bL·FxL + bR·FxR < 0, turning the nose to the right, back to the centre line.
    EXPECT_GT(fl.fx, 0.0);
    EXPECT_LT(fr.fx, 0.0);
    EXPECT_LT(-0.7465 * fl.fx + 0.7465 * fr.fx, 0.0);
}

TEST(Creepage, YawRateGivesOpposingLongitudinalCreepages) {
    WheelsetKinematics k;
    k.speed = 10.0;
    k.nominalRollingRadius = 0.42;
    k.yawRate = 0.01;
    const auto c = calcWheelsetCreepages(k, conicalWheel(0.42, 0.0), conicalWheel(0.42, 0.0));
    // ξx = ∓ b ψ̇ / V
    EXPECT_NEAR(c.left.longitudinal, -0.7465 * 0.01 / 10.0, 1e-15);
    EXPECT_NEAR(c.right.longitudinal, 0.7465 * 0.01 / 10.0, 1e-15);
    const auto f = calcCreepCoefficients(7e-3, 6e-3, 8.24e10, 0.25);
    const auto fl = calcCreepForces(f, c.left), fr = calcCreepForces(f, c.right);
    // The longitudinal forces make a moment that opposes ψ̇ > 0 (creep damping of yaw).
    EXPECT_LT(-0.7465 * fl.fx + 0.7465 * fr.fx, 0.0);
}

TEST(CreepSaturation, OffByDefaultAndBoundedByFriction) {
    const auto f = calcCreepCoefficients(7e-3, 6e-3, 8.24e10, 0.25);
    const Creepages big{0.01, 0.02, 0.0};
    const auto linear = calcCreepForces(f, big, 1e5);
    EXPECT_DOUBLE_EQ(linear.fx, -f.f11 * 0.01); // saturation off: exactly linear
    const CreepSaturation on{true, 0.3};
    const auto sat = calcCreepForces(f, big, 1e5, on);
    // β = |F|/(μN) >> 3 here, so |F| is exactly μN (round-off only).
    EXPECT_NEAR(std::hypot(sat.fx, sat.fy), 0.3 * 1e5, 1e-9 * 3e4);
    // Direction is kept.
    EXPECT_NEAR(sat.fy / sat.fx, linear.fy / linear.fx, 1e-12);
    // Small creepage: F' = F(1 − β/3 + β²/27) with β = 1e-3 → 3.3e-4 reduction; test it to 1e-6.
    const double xi = 1e-3 * 0.3e5 / f.f11;
    const auto small = calcCreepForces(f, {xi, 0, 0}, 1e5, on);
    const double beta = 1e-3;
    EXPECT_NEAR(small.fx / (-f.f11 * xi), 1 - beta / 3 + beta * beta / 27, 1e-9);
}

TEST(ContactModelSpec, DefaultsAndChecks) {
    auto t = trackbed::TomlTable::parseString("contact_constant = \"hertz_ellipse\"\nsaturation = true\n", "c.toml");
    const auto s = readContactModelSpec(t);
    EXPECT_EQ(s.contactConstant, ContactConstantSource::HertzEllipse);
    EXPECT_TRUE(s.saturation.enabled);
    // default shear modulus E/(2(1+0.25)) = 8.24e10 Pa, an exact decimal
    // (docs/reference/contact-tables.md §3.5)
    EXPECT_NEAR(s.shearModulus, 8.24e10, 1.0);
    auto bad = trackbed::TomlTable::parseString("contact_constant = \"zhai\"\n", "c.toml");
    EXPECT_THROW(readContactModelSpec(bad), trackbed::InputError);
    auto typo = trackbed::TomlTable::parseString("frction = 0.3\n", "c.toml");
    EXPECT_THROW(readContactModelSpec(typo), trackbed::InputError);
}
