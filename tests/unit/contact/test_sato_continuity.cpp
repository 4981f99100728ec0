// The Sato coefficient chosen for continuity (contact/irregularity_spectra.h): for every FRA
// class the rail-top PSD the generator uses is continuous where it switches from FRA to Sato.
#include "contact/irregularity_spectra.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace trackbed::contact;

TEST(SatoContinuity, RailTopPsdIsContinuousAtTheSwitchForEveryClass) {
    for (double lambdaSwitch : {1.0, 0.5, 2.0}) {
        const double omega = 2.0 * M_PI / lambdaSwitch;
        for (int c = 1; c <= 6; ++c) {
            const double a = satoCoefficientContinuousAt(c, lambdaSwitch);
            const double fra = fraRailTopPsd(c, omega);
            const double sato = SatoSpectrum(a).psd(omega);
            // Round-off: A is the FRA value times Ω³ and Sato divides by Ω³ again (a few ulps).
            EXPECT_NEAR(sato / fra, 1.0, 1e-14) << "class " << c << ", switch " << lambdaSwitch << " m";
            // Either side of the switch, a relative step of 1e-7 in Ω moves each spectrum by
            // at most 4e-7 (log-slopes −3 and −4 … −2): no jump is left.
            const double left = fraRailTopPsd(c, omega * (1 - 1e-7));
            const double right = SatoSpectrum(a).psd(omega * (1 + 1e-7));
            EXPECT_NEAR(right / left, 1.0, 1e-6) << "class " << c;
        }
    }
}

TEST(SatoContinuity, RailTopPsdCombinesProfileAndHalfTheCrossLevel) {
    // docs/reference/irregularity-spectra.md §2.3, class 6 at Ω = 1 rad/m (closed-form values, 5 digits, cm²/(rad/m)):
    // S_v = 3.4298e-3, S_c = 1.1511e-2; the rail top is v ± c/2, so S_v + S_c/4.
    EXPECT_NEAR(fraRailTopPsd(6, 1.0) / ((3.4298e-3 + 1.1511e-2 / 4) * 1e-4), 1.0, 1e-4);
}

TEST(SatoContinuity, ClassSixAtOneMetreLiesInThePublishedRange) {
    // Ω_s = 2π: A = Ω_s³ (S_v + S_c/4) from the class-6 constants (docs/reference/irregularity-spectra.md §2.2), by hand 1.7985e-7;
    // the published Sato range is 4.15e-8 … 5e-7 (docs/reference/irregularity-spectra.md §3.1).
    const double a = satoCoefficientContinuousAt(6, 1.0);
    EXPECT_NEAR(a, 1.7985e-7, 1e-11);
    EXPECT_GT(a, 4.15e-8);
    EXPECT_LT(a, 5e-7);
}
