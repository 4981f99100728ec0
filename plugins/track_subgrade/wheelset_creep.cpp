#include "plugins/track_subgrade/wheelset_creep.h"

#include "contact/creepage.h"

#include <cmath>

namespace trackbed::track_subgrade {

WheelsetCreepModel makeWheelsetCreepModel(const CreepSettings& settings, double nominalRadius,
                                          double halfSpacing) {
    WheelsetCreepModel m;
    m.settings = settings;
    m.halfSpacing = halfSpacing;
    if (settings.profiles) {
        // The centred wheelset rolls on r(0) of its profiles, which differs from the tape
        // circle radius by the profile's dr at the contact: spinning at V/r(0) keeps the
        // longitudinal creepage zero when centred, as on the cone.
        m.nominalRadius = settings.profiles->left(0.0).point.rollingRadius;
        return m;
    }
    m.nominalRadius = nominalRadius;
    const double delta = std::atan(settings.conicity);
    contact::ContactCurvatures k;
    k.wheelRolling = std::cos(delta) / nominalRadius; // 2A, docs/reference/contact-tables.md §2.4
    k.wheelLateral = 0.0;                              // conical tread: straight generator
    k.railRolling = 0.0;                               // straight rail
    k.railLateral = 1.0 / settings.railCrownRadius;
    m.ellipse = contact::calcHertzEllipseShape(k, settings.steel, settings.steel);
    return m;
}

WheelsetCreepForces calcWheelsetCreepForces(const WheelsetCreepModel& m,
                                            const SimTK::MobilizedBody& wheelset,
                                            const SimTK::State& state, double speed,
                                            double loadLeft, double loadRight) {
    WheelsetCreepForces out;
    for (int s = 0; s < 2; ++s) {
        out.force[s] = SimTK::Vec3(0);
        out.moment[s] = SimTK::Vec3(0);
    }
    if (!m.settings.enabled || speed <= 0.0) return out;
    const SimTK::Transform& X = wheelset.getBodyTransform(state);
    const SimTK::SpatialVec& V = wheelset.getBodyVelocity(state);
    // Small angles: yaw from the body x axis, roll from the body y axis.
    const SimTK::Vec3 ex = X.R().x(), ey = X.R().y();
    contact::WheelsetKinematics k;
    k.lateralDisplacement = X.p()[1];
    k.yaw = std::atan2(ex[1], ex[0]);
    k.lateralVelocity = V[1][1];
    k.verticalVelocity = V[1][2];
    k.yawRate = V[0][2];
    k.rollRate = V[0][0];
    k.longitudinalVelocityDeviation = V[1][0] - speed;
    k.speed = speed;
    k.nominalRollingRadius = m.nominalRadius;
    (void)ey;
    contact::WheelContactPoint point[2];
    contact::ContactCurvatures curvatures[2];
    const contact::ContactGeometryTable* table = m.settings.profiles.get();
    if (table) {
        const contact::WheelContactGeometry l = table->left(k.lateralDisplacement);
        const contact::WheelContactGeometry r = table->right(k.lateralDisplacement);
        point[0] = l.point;
        point[1] = r.point;
        curvatures[0] = l.curvatures;
        curvatures[1] = r.curvatures;
    } else {
        const double lambda = m.settings.conicity;
        const double delta = std::atan(lambda);
        point[0] = {m.nominalRadius + lambda * k.lateralDisplacement, delta, m.halfSpacing};
        point[1] = {m.nominalRadius - lambda * k.lateralDisplacement, delta, m.halfSpacing};
    }
    const contact::WheelsetCreepages c = contact::calcWheelsetCreepages(k, point[0], point[1]);
    const double loads[2] = {loadLeft, loadRight};
    const contact::Creepages* creep[2] = {&c.left, &c.right};
    for (int s = 0; s < 2; ++s) {
        if (loads[s] <= 0.0) continue; // no contact, no creep force
        const double delta = point[s].contactAngle;
        const contact::HertzEllipse e =
            table ? contact::calcHertzEllipseShape(curvatures[s], m.settings.steel, m.settings.steel)
                        .atLoad(loads[s])
                  : m.ellipse.atLoad(loads[s]);
        const contact::CreepCoefficients f =
            contact::calcCreepCoefficients(e.a, e.b, m.settings.shearModulus, m.settings.poissonRatio);
        const contact::CreepForces F = contact::calcCreepForces(f, *creep[s], loads[s], m.settings.saturation);
        // Contact frame (creepage.h): left t = (0, cos δ, sin δ), n = (0, −sin δ, cos δ);
        // right t = (0, cos δ, −sin δ), n = (0, sin δ, cos δ).
        const double sgn = s == 0 ? 1.0 : -1.0;
        const SimTK::Vec3 t(0, std::cos(delta), sgn * std::sin(delta));
        const SimTK::Vec3 n(0, -sgn * std::sin(delta), std::cos(delta));
        out.force[s] = F.fx * SimTK::Vec3(1, 0, 0) + F.fy * t;
        out.moment[s] = F.mz * n;
    }
    return out;
}

} // namespace trackbed::track_subgrade
