// The independent elastic estimate used by the 30 t study test (half_space_train.h): the BOEF
// shares of an axle carry the whole axle, the rectangle superposition is consistent with
// Holl's corner form, far below coinciding axles act as Boussinesq's point load, and
// Odemark's equivalent depth transforms only the layers above the point.
#include "half_space_train.h"

#include "tests/validation/boussinesq.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace trackbed::validation;

TEST(HalfSpaceTrain, RectangleCentreIsFourCornersAndOutsidePointsSubtract) {
    const double q = 1e5, z = 1.3;
    // Centre of a 2 × 3 rectangle: four 1 × 1.5 corners. Rounding only: 1e-9 relative.
    EXPECT_NEAR(rectangleStress(q, -1, 1, -1.5, 1.5, 0, 0, z), 4 * hollCorner(q, 1, 1.5, z), 1e-9 * q);
    // A point outside: the [1, 2] × [0, 1] rectangle seen from the origin is the [0, 2] × [0, 1]
    // corner minus the [0, 1] × [0, 1] corner.
    EXPECT_NEAR(rectangleStress(q, 1, 2, 0, 1, 0, 0, z), hollCorner(q, 2, 1, z) - hollCorner(q, 1, 1, z),
                1e-9 * q);
}

TEST(HalfSpaceTrain, FarBelowCoincidingAxlesIsAPointLoad) {
    // One "car" whose two bogies coincide (centres 0 m apart), each with two axles 0.01 m
    // apart: four axles at one place, so at 40 m depth a point load 4P: σ = 3 (4P) / (2π z²). The footprints (2.6 m) and the BOEF spread
    // (a few metres) change it by O((spread / z)²) ≈ 1 %; the bound is 2 %.
    const StaticTrain train{1e5, 0.01, 0.0, 10.0, 1};
    const SleeperSupport support{0.6, 2.6, 0.26, 1.0};
    const double z = 40.0;
    EXPECT_NEAR(maxHalfSpaceStress(train, support, z, 0.0) / (3 * 4e5 / (2 * M_PI * z * z)), 1.0, 0.02);
}

TEST(HalfSpaceTrain, NearTheSurfaceTheNearestSleeperCarriesItsBoefShare) {
    // Just below the sleeper bottom (1 mm) under its centre, σ is the footprint pressure of
    // the sleeper itself, whose BOEF share of the load right above it is β a / 2 of 4P
    // (the four coinciding axles above); the neighbours add almost nothing at 1 mm.
    const StaticTrain train{1e5, 0.01, 0.0, 10.0, 1};
    const SleeperSupport support{0.6, 2.6, 0.26, 1.0};
    const double share = 4e5 * 1.0 * 0.6 / 2;
    // 1 %: the axles' ±5 mm offset and the 0.05 m position scan move the share by < 0.1 %,
    // the 1 mm depth the pressure by ~0.1 %.
    EXPECT_NEAR(maxHalfSpaceStress(train, support, 1e-3, 0.0) / (share / (2.6 * 0.26)), 1.0, 0.01);
}

TEST(HalfSpaceTrain, OdemarkTransformsTheLayersAbove) {
    const std::vector<ElasticLayer> layers{{0.35, 250e6}, {0.7, 160e6}, {2.3, 80e6}, {6.0, 60e6}};
    // In the first layer the depth is unchanged.
    EXPECT_DOUBLE_EQ(odemarkDepth(layers, 0.2), 0.2);
    // 1 m into the subgrade body: 1 + Σ h_i (E_i / 60 MPa)^{1/3} over the three layers above.
    const double expected = 1.0 + 0.35 * std::cbrt(250.0 / 60) + 0.7 * std::cbrt(160.0 / 60) +
                            2.3 * std::cbrt(80.0 / 60);
    EXPECT_NEAR(odemarkDepth(layers, 4.35), expected, 1e-12);
    // On an interface the point is in the layer below: the top of the bedding underlayer.
    EXPECT_NEAR(odemarkDepth(layers, 1.05), 0.35 * std::cbrt(250.0 / 80) + 0.7 * std::cbrt(160.0 / 80),
                1e-12);
}
