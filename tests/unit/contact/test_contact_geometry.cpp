// Profile files and the contact geometry tabulated from them.
#include "contact/contact_geometry.h"
#include "contact/profile_curve.h"

#include "common/input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace trackbed::contact;

namespace {
std::string profilePath(const std::string& name) {
    return std::string(TRACKBED_SOURCE_DIR) + "/contact/profiles/" + name;
}
std::string writeTemp(const std::string& name, const std::string& text) {
    const std::string path = std::string(TRACKBED_BINARY_DIR) + "/" + name;
    std::ofstream(path) << text;
    return path;
}
} // namespace

TEST(ProfileCurve, NonMonotonicCoordinateNamesFileAndLine) {
    const std::string path = writeTemp("contact_bad_profile.csv",
                                       "# test\ny_m,z_m\n0.0,0\n0.001,-1e-6\n0.0005,-2e-6\n0.002,-4e-6\n");
    try {
        ProfileCurve::readCsv(path, "z_m");
        FAIL() << "a non-monotonic y must be refused";
    } catch (const trackbed::InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(path + ":5"), std::string::npos) << m;
        EXPECT_NE(m.find("0.0005"), std::string::npos) << m;
        EXPECT_NE(m.find("strictly increasing"), std::string::npos) << m;
    }
    EXPECT_THROW(ProfileCurve::readCsv(writeTemp("contact_bad_header.csv", "y_m,dr_m\n0,0\n"), "z_m"),
                 trackbed::InputError);
    EXPECT_THROW(ProfileCurve::readCsv(writeTemp("contact_bad_number.csv",
                                                 "y_m,z_m\n0,0\n1e-3,x\n2e-3,0\n3e-3,0\n"), "z_m"),
                 trackbed::InputError);
    EXPECT_THROW(ProfileCurve::readCsv(profilePath("no_such_profile.csv"), "z_m"), trackbed::InputError);
}

// Fuzz finding (fuzz/regressions/fuzz_profile_csv): a finite but huge coordinate (-3.8e305)
// or two nearly coincident points overflowed the spline to inf/NaN; both are refused.
TEST(ProfileCurve, RefusesCoordinatesBeyondHalfAMetreAndCoincidentPoints) {
    auto message = [](const std::string& name, const std::string& text) {
        try {
            ProfileCurve::readCsv(writeTemp(name, text), "z_m");
        } catch (const trackbed::InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    const std::string huge =
        message("contact_huge.csv", "y_m,z_m\n0,0\n1e-3,-3.76e305\n2e-3,0\n3e-3,0\n");
    EXPECT_NE(huge.find(":3: z_m = -3.76e+305: expected a profile coordinate within ±0.5 m"),
              std::string::npos) << huge;
    const std::string wide = message("contact_wide.csv", "y_m,z_m\n-0.6,0\n0,0\n1e-3,0\n2e-3,0\n");
    EXPECT_NE(wide.find(":2: y_m = -0.6"), std::string::npos) << wide;
    const std::string close =
        message("contact_close.csv", "y_m,z_m\n0,0\n1e-3,0\n1.00000001e-3,0\n2e-3,0\n3e-3,0\n");
    EXPECT_NE(close.find(":4: y_m"), std::string::npos) << close;
    EXPECT_NE(close.find("at least 1e-07 m greater than 0.001"), std::string::npos) << close;
    // Just inside both limits: accepted, and the spline stays finite.
    const auto p = ProfileCurve::readCsv(
        writeTemp("contact_limits.csv", "y_m,z_m\n-0.5,0.5\n-0.4999998,-0.5\n0,0\n0.5,0.5\n"), "z_m");
    for (double y : p.points()) {
        EXPECT_TRUE(std::isfinite(p.value(y)));
        EXPECT_TRUE(std::isfinite(p.slope(y)));
        EXPECT_TRUE(std::isfinite(p.secondDerivative(y)));
    }
}

TEST(ProfileCurve, SplineReproducesACircle) {
    // Points of an R300 arc every 0.25 mm: a natural cubic spline recovers value, slope and
    // curvature to O(h²/R²)-type errors far inside the ends; 1e-3 relative on the curvature
    // leaves margin and still fails for a wrong spline (which errs by 100 %).
    std::vector<double> y, z;
    for (int i = -120; i <= 120; ++i) {
        const double yi = i * 0.25e-3;
        y.push_back(yi);
        z.push_back(std::sqrt(0.3 * 0.3 - yi * yi) - 0.3);
    }
    const ProfileCurve c(y, z, "arc");
    const double yi = 0.004;
    EXPECT_NEAR(c.value(yi), std::sqrt(0.09 - yi * yi) - 0.3, 1e-12);
    EXPECT_NEAR(c.slope(yi), -yi / std::sqrt(0.09 - yi * yi), 1e-7);
    const double curv = -c.secondDerivative(yi) / std::pow(1 + c.slope(yi) * c.slope(yi), 1.5);
    EXPECT_NEAR(curv, 1.0 / 0.3, 1e-3 / 0.3);
}

TEST(ProfileFiles, ReadAndHaveTheirNominalShape) {
    const auto conical = ProfileCurve::readCsv(profilePath("conical_1_20_wheel.csv"), "dr_m");
    const auto lm = ProfileCurve::readCsv(profilePath("lm_worn_wheel.csv"), "dr_m");
    const auto r60 = ProfileCurve::readCsv(profilePath("chn60_rail.csv"), "z_m");
    const auto r75 = ProfileCurve::readCsv(profilePath("chn75_rail.csv"), "z_m");
    // Flange top 27 mm above the tape circle by construction (0.5 mm: point spacing).
    EXPECT_NEAR(conical.value(conical.yMin()), 0.027, 5e-4);
    EXPECT_NEAR(lm.value(lm.yMin()), 0.027, 5e-4);
    // Tread slope 1:20 at the tape circle (the file's straight line): spline exact to 1e-9.
    EXPECT_NEAR(conical.slope(0.0), -0.05, 1e-9);
    // Crown curvatures R300 (60 kg/m) and R500 (75 kg/m) at the centre line, to 1 %.
    EXPECT_NEAR(-r60.secondDerivative(0.0), 1 / 0.3, 0.01 / 0.3);
    EXPECT_NEAR(-r75.secondDerivative(0.0), 1 / 0.5, 0.01 / 0.5);
}

TEST(ContactGeometry, ConicalTreadAgreesWithClosedForm) {
    const auto wheel = ProfileCurve::readCsv(profilePath("conical_1_20_wheel.csv"), "dr_m");
    const auto rail = ProfileCurve::readCsv(profilePath("chn60_rail.csv"), "z_m");
    const ContactGeometryTable table(wheel, rail);
    const WheelContactGeometry centre = table.solve(0.0);
    // On the 1:20 cone (|s| well inside the straight part) the contact point stays where the
    // canted rail's slope matches the cone, so r_L = r(0) + λ y and δ = atan λ exactly; the
    // golden-section search stops at 1e-10 m in u, so radii agree to ~1e-11 m.
    for (double y : {-0.004, -0.002, 0.001, 0.003, 0.005}) {
        SCOPED_TRACE(y);
        const auto l = table.left(y), r = table.right(y);
        const auto ls = table.solve(y);
        ASSERT_GT(ls.wheelProfileY, -0.017); // inside the cone: from −20 mm …
        ASSERT_LT(ls.wheelProfileY, 0.027);  // … to +30 mm, with 3 mm margin
        EXPECT_NEAR(ls.point.rollingRadius,
                    conicalRollingRadius(centre.point.rollingRadius, 0.05, y, 0.0), 1e-9);
        EXPECT_NEAR(ls.point.contactAngle, std::atan(0.05), 1e-8);
        // the table interpolates linearly between solved points: exact for a linear law
        EXPECT_NEAR(l.point.rollingRadius - r.point.rollingRadius, 2 * 0.05 * y, 1e-9);
        EXPECT_NEAR(r.point.contactAngle, std::atan(0.05), 1e-8);
        // a straight tread has no lateral curvature; the rail carries the crown's
        EXPECT_NEAR(ls.curvatures.wheelLateral, 0.0, 1e-3);
        EXPECT_GT(ls.curvatures.railLateral, 1.0 / 0.31);
    }
}

TEST(ContactGeometry, WornTreadReachesTheFlange) {
    const auto wheel = ProfileCurve::readCsv(profilePath("lm_worn_wheel.csv"), "dr_m");
    const auto rail = ProfileCurve::readCsv(profilePath("chn75_rail.csv"), "z_m");
    WheelRailPlacement p;
    p.railCentreOffset = 0.7175 + 0.0375; // 75 mm head: gauge face at 717.5 mm
    const ContactGeometryTable table(wheel, rail, p);
    // Rolling-radius difference grows with the displacement (no negative conicity on a new
    // worn-type profile) and flange contact (δ > 45°) is reached before 12 mm.
    double previous = -1.0;
    bool flange = false;
    for (double y = 0.0; y <= 0.012; y += 0.0005) {
        const double dr = table.left(y).point.rollingRadius - table.right(y).point.rollingRadius;
        EXPECT_GE(dr, previous - 1e-9) << "y = " << y;
        previous = dr;
        flange |= table.left(y).point.contactAngle > M_PI / 4;
    }
    EXPECT_TRUE(flange);
    // Symmetry: the centred wheelset has equal radii on both wheels.
    EXPECT_NEAR(table.left(0.0).point.rollingRadius, table.right(0.0).point.rollingRadius, 1e-15);
}
