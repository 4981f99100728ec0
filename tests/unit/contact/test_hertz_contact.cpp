// Zhai's contact constant and the Hertz force law against docs/reference/contact-tables.md §1.3.
#include "contact/hertz_contact.h"

#include "common/input_error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace trackbed::contact;

namespace {
// That table is printed with 4–5 significant digits; 0.5 % (the required accuracy,
// docs/reference/acceptance-bounds.md §1.1) is far above that rounding (≤ 0.05 %) yet
// catches a wrong exponent or constant (≥ 2 %).
constexpr double kTableTolerance = 5e-3;

void expectRel(double value, double expected, double rel) {
    EXPECT_NEAR(value, expected, rel * std::fabs(expected)) << "expected " << expected;
}
} // namespace

TEST(ZhaiContactConstant, MatchesTableForFreightWheel) {
    expectRel(zhaiContactConstant(0.42, TreadType::Conical), 5.2006e-8, kTableTolerance);
    expectRel(zhaiContactConstant(0.42, TreadType::Worn), 4.2649e-8, kTableTolerance);
}

TEST(ZhaiContactConstant, RejectsNonPositiveRadius) {
    EXPECT_THROW(zhaiContactConstant(0.0, TreadType::Conical), trackbed::InputError);
    EXPECT_THROW(zhaiContactConstant(-0.4, TreadType::Worn), trackbed::InputError);
}

TEST(HertzContact, StaticCompressionAndStiffnessAt21To30t) {
    struct Row { double tonnes, deltaConicalMm, kConical, deltaWornMm, kWorn; };
    // docs/reference/contact-tables.md §1.3, R = 0.42 m, g = 9.81, P0 = axle load / 2.
    const Row rows[] = {{21, 0.1143, 1.3520e9, 0.0937, 1.6487e9},
                        {23, 0.1214, 1.3937e9, 0.0996, 1.6994e9},
                        {25, 0.1284, 1.4330e9, 0.1053, 1.7473e9},
                        {27, 0.1351, 1.4702e9, 0.1108, 1.7927e9},
                        {30, 0.1450, 1.5227e9, 0.1189, 1.8568e9}};
    const HertzContact conical{zhaiContactConstant(0.42, TreadType::Conical)};
    const HertzContact worn{zhaiContactConstant(0.42, TreadType::Worn)};
    for (const Row& r : rows) {
        SCOPED_TRACE(r.tonnes);
        const double p0 = r.tonnes * 1000.0 * 9.81 / 2.0;
        const double dc = conical.compressionForLoad(p0);
        const double dw = worn.compressionForLoad(p0);
        expectRel(dc, r.deltaConicalMm * 1e-3, kTableTolerance);
        expectRel(dw, r.deltaWornMm * 1e-3, kTableTolerance);
        expectRel(conical.stiffness(dc), r.kConical, kTableTolerance);
        expectRel(worn.stiffness(dw), r.kWorn, kTableTolerance);
        expectRel(conical.stiffnessAtLoad(p0), r.kConical, kTableTolerance);
        // force() must invert compressionForLoad(); only round-off separates them.
        expectRel(conical.force(dc), p0, 1e-12);
    }
}

TEST(HertzContact, LossOfContactAndDerivative) {
    const HertzContact h{5e-8};
    EXPECT_EQ(h.force(0.0), 0.0);
    EXPECT_EQ(h.force(-1e-4), 0.0);
    EXPECT_EQ(h.stiffness(-1e-4), 0.0);
    EXPECT_EQ(h.compressionForLoad(-5.0), 0.0);
    // stiffness() is the derivative of force(): central difference with step 1e-9 m on
    // δ = 1e-4 m has truncation error ~ (h/δ)² ≈ 1e-10, so 1e-6 relative is generous.
    const double d = 1e-4, step = 1e-9;
    const double fd = (h.force(d + step) - h.force(d - step)) / (2 * step);
    expectRel(h.stiffness(d), fd, 1e-6);
}
