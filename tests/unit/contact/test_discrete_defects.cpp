// Dipped joint and wheel flat shapes.
#include "contact/discrete_defects.h"

#include "common/input_error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace trackbed::contact;

TEST(DippedJoint, VShapeWithStatedAngleAndDepth) {
    const DippedJoint j{10.0, 0.02, 1.0}; // 2α = 20 mrad over 1 m
    // depth = angle·length/4 = 5 mm at the joint; linear pieces, so 1e-15 is round-off.
    EXPECT_NEAR(j.vertical(10.0), -0.005, 1e-15);
    EXPECT_NEAR(j.depth(), 0.005, 1e-15);
    EXPECT_EQ(j.vertical(9.5), 0.0);
    EXPECT_EQ(j.vertical(12.0), 0.0);
    // slope of each side is α = 0.01 rad, falling towards the joint
    EXPECT_NEAR((j.vertical(9.8) - j.vertical(9.7)) / 0.1, -0.01, 1e-12);
    EXPECT_NEAR((j.vertical(10.3) - j.vertical(10.2)) / 0.1, 0.01, 1e-12);
}

TEST(WheelFlat, HaversineOncePerRevolution) {
    const WheelFlat f{0.05, 0.0015, 0.42, 1.0};
    const double c = 2 * M_PI * 0.42;
    EXPECT_EQ(f.vertical(0.99), 0.0);
    EXPECT_NEAR(f.vertical(1.0 + 0.025), -0.0015, 1e-15); // full depth mid-chord
    EXPECT_NEAR(f.vertical(1.0 + 0.025 + 3 * c), -0.0015, 1e-12); // repeats every revolution
    EXPECT_NEAR(f.vertical(1.0 + 0.0125), -0.00075, 1e-15); // quarter chord: half depth
    EXPECT_EQ(f.vertical(1.0 + 0.06), 0.0);
}

TEST(DiscreteDefects, RejectBadParameters) {
    EXPECT_THROW(validateDippedJoint({0.0, -0.01, 1.0}, "joint"), trackbed::InputError);
    EXPECT_THROW(validateDippedJoint({0.0, 0.01, 0.0}, "joint"), trackbed::InputError);
    EXPECT_THROW(validateWheelFlat({3.0, 0.001, 0.42, 0.0}, "flat"), trackbed::InputError);
    EXPECT_THROW(validateWheelFlat({0.05, -0.001, 0.42, 0.0}, "flat"), trackbed::InputError);
    EXPECT_NO_THROW(validateWheelFlat({0.05, 0.001, 0.42, 0.0}, "flat"));
}
