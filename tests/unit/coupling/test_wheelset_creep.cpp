// Creep forces of a wheelset (plugins/track_subgrade/wheelset_creep.h) on the two geometries
// the [contact] table offers: wheel and rail profiles of a 1:20 cone reproduce the equivalent
// cone of conicity 0.05, and a worn profile gives what its own rolling radii say.
#include "plugins/track_subgrade/wheelset_creep.h"

#include "contact/contact_model_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace trackbed;
using namespace trackbed::track_subgrade;

namespace {

const std::string kProfiles = std::string(TRACKBED_SOURCE_DIR) + "/contact/profiles/";
constexpr double kRadius = 0.42, kHalfSpacing = 0.7465, kRail = 0.7525, kSpeed = 20.0;
constexpr double kLoad = 1.2e5; // N per wheel

/// One free wheelset body: displaced laterally by y, moving at V along x and ẏ laterally.
struct Wheelset {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::MobilizedBody::Free body{matter.Ground(), SimTK::Transform(),
                                    SimTK::Body::Rigid(SimTK::MassProperties(1200, SimTK::Vec3(0),
                                                                             SimTK::UnitInertia(1))),
                                    SimTK::Transform()};
    SimTK::State state;
    Wheelset(double y, double yDot) {
        state = system.realizeTopology();
        body.setQToFitTranslation(state, SimTK::Vec3(0, y, 0));
        body.setUToFitLinearVelocity(state, SimTK::Vec3(kSpeed, yDot, 0));
        system.realize(state, SimTK::Stage::Velocity);
    }
};

CreepSettings profileSettings(const std::string& wheel, const std::string& rail) {
    contact::ContactModelSpec spec;
    spec.geometry = contact::TreadGeometry::Profiles;
    const auto w = contact::ProfileCurve::readCsv(kProfiles + wheel, "dr_m");
    const auto r = contact::ProfileCurve::readCsv(kProfiles + rail, "z_m");
    CreepSettings s;
    s.profiles = std::make_shared<const contact::ContactGeometryTable>(
        w, r, contact::profilePlacement(spec, kRadius, kHalfSpacing, kRail));
    return s;
}

WheelsetCreepForces forces(const CreepSettings& s, double y, double yDot) {
    Wheelset ws(y, yDot);
    return calcWheelsetCreepForces(makeWheelsetCreepModel(s, kRadius, kHalfSpacing), ws.body, ws.state,
                                   kSpeed, kLoad, kLoad);
}

} // namespace

// The 1:20 conical profile on the R300 crown of the 60 kg/m rail is the equivalent cone's
// geometry (r_L − r_R = 2λy, δ = atan λ, the crown's curvature; test_contact_geometry.cpp):
// the forces agree within the ellipse's difference, the spline's 1 % on the crown curvature
// and the cone's few-mm contact offset on the rolling radius, which move f11, f22 by under 1 %:
// 2 % is the bound.
TEST(WheelsetCreep, ConicalProfilesReproduceTheEquivalentCone) {
    const CreepSettings cone; // conicity 0.05, crown 0.30 m
    const CreepSettings profiles = profileSettings("conical_1_20_wheel.csv", "chn60_rail.csv");
    for (double y : {-0.003, 0.002, 0.004}) {
        const WheelsetCreepForces a = forces(cone, y, 0.0), b = forces(profiles, y, 0.0);
        for (int s = 0; s < 2; ++s) {
            ASSERT_GT(std::abs(a.force[s][0]), 1e3) << "y " << y; // a real longitudinal force
            EXPECT_NEAR(b.force[s][0], a.force[s][0], 0.02 * std::abs(a.force[s][0])) << "y " << y << " side " << s;
        }
    }
    const WheelsetCreepForces a = forces(cone, 0.0, 0.05), b = forces(profiles, 0.0, 0.05);
    for (int s = 0; s < 2; ++s) {
        ASSERT_GT(std::abs(a.force[s][1]), 1e3);
        EXPECT_NEAR(b.force[s][1], a.force[s][1], 0.02 * std::abs(a.force[s][1])) << "side " << s;
    }
    // Centred and at rest relative to the rolling motion: no longitudinal creep on either.
    const WheelsetCreepForces c = forces(profiles, 0.0, 0.0);
    EXPECT_NEAR(c.force[0][0], 0.0, 1e-6 * std::abs(a.force[0][1]));
}

// A worn LM tread on the 60 kg/m rail rolls on its own radii and curvatures: at a 4 mm
// displacement each wheel's longitudinal force is −f11 ξx with ξx = 1 − r/r(0) (the wheelset
// spins at V/r(0), creepage.h) and f11 from the Hertz ellipse of that wheel's curvatures
// (kalker_creep.h), written out here by hand; 1e-9 relative is round-off.
TEST(WheelsetCreep, WornProfileForcesFollowItsRollingRadiiAndCurvatures) {
    const CreepSettings worn = profileSettings("lm_worn_wheel.csv", "chn60_rail.csv");
    const double y = 0.004;
    const auto& table = *worn.profiles;
    const double r0 = table.left(0.0).point.rollingRadius;
    const contact::WheelContactGeometry g[2] = {table.left(y), table.right(y)};
    // A geometry the cone does not stand for: its rolling-radius difference is far from 2λy.
    const double conicity = (g[0].point.rollingRadius - g[1].point.rollingRadius) / (2 * y);
    EXPECT_GT(std::abs(conicity / 0.05 - 1.0), 0.3) << conicity;
    const WheelsetCreepForces f = forces(worn, y, 0.0);
    for (int s = 0; s < 2; ++s) {
        const contact::HertzEllipse e =
            contact::calcHertzEllipseShape(g[s].curvatures, worn.steel, worn.steel).atLoad(kLoad);
        const double f11 = contact::calcCreepCoefficients(e.a, e.b, worn.shearModulus, worn.poissonRatio).f11;
        const double expected = -f11 * (1.0 - g[s].point.rollingRadius / r0);
        ASSERT_GT(std::abs(expected), 1e3);
        EXPECT_NEAR(f.force[s][0], expected, 1e-9 * std::abs(expected)) << "side " << s;
    }
}

TEST(WheelsetCreep, OffMeansNoForce) {
    CreepSettings off;
    off.enabled = false;
    const WheelsetCreepForces f = forces(off, 0.003, 0.05);
    for (int s = 0; s < 2; ++s) EXPECT_EQ(f.force[s].norm(), 0.0);
}
