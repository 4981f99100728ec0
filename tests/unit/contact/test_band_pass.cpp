// contact/band_pass.*: the band RMS of a record made of known sines.
#include "contact/band_pass.h"

#include <gtest/gtest.h>

#include <cmath>

namespace trackbed::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 1 s at 4 kHz of 3·sin(2π·10 t) + 0.5·sin(2π·120 t + 1) + 2 (a mean).
std::vector<double> twoSines() {
    std::vector<double> y(4001);
    for (size_t i = 0; i < y.size(); ++i) {
        const double t = static_cast<double>(i) / 4000.0;
        y[i] = 3.0 * std::sin(2 * kPi * 10 * t) + 0.5 * std::sin(2 * kPi * 120 * t + 1.0) + 2.0;
    }
    return y;
}

TEST(BandPass, SeparatesTwoSinesAndTheMean) {
    const std::vector<double> y = twoSines();
    // Each band holds one sine's RMS A/√2. With the Hann window a sine's power lies within
    // ±2 bins (±0.5 Hz here) of its frequency, 40 Hz from the band edges; what leaks beyond
    // falls as 1/f³. The window's power normalisation is exact only for a whole number of
    // periods under a window sampled densely: 1 % covers the rest.
    EXPECT_NEAR(bandRms(y, 4000.0, 1.0, 50.0), 3.0 / std::sqrt(2.0), 0.01 * 3.0 / std::sqrt(2.0));
    EXPECT_NEAR(bandRms(y, 4000.0, 50.0, 300.0), 0.5 / std::sqrt(2.0), 0.01 * 0.5 / std::sqrt(2.0));
    // The mean is removed: nothing at 0 Hz.
    EXPECT_LT(bandRms(y, 4000.0, 0.0, 0.1), 1e-3);
    // Between the sines, 30 Hz from the nearer: the 10 Hz sine's leakage (Hann side lobes
    // about −31 dB at 1.5 bins, falling 18 dB per octave) is far below 0.1 % of its RMS.
    EXPECT_LT(bandRms(y, 4000.0, 40.0, 80.0), 1e-3 * 3.0);
}

TEST(BandPass, KeepsTheWholeRecordWhenTheBandCoversIt) {
    const std::vector<double> y = twoSines();
    const std::vector<double> b = bandPass(y, 4000.0, 0.0, 2000.0);
    ASSERT_EQ(b.size(), y.size());
    // The transform and its inverse: round-off only (1e-12 of the signal's size 5).
    for (size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(b[i], y[i], 1e-12 * 5.0);
}

TEST(BandPass, RefusesAnEmptyRecord) {
    EXPECT_THROW(bandPass({}, 100.0, 0.0, 10.0), std::invalid_argument);
    EXPECT_THROW(bandRms({1.0}, 100.0, 0.0, 10.0), std::invalid_argument);
}

} // namespace
} // namespace trackbed::contact
