#include "contact/creepage.h"

#include <cassert>
#include <cmath>

namespace trackbed::contact {
namespace {

// side = +1 for the left wheel (s = +b), −1 for the right wheel (s = −b); formulas in the header.
Creepages creepagesOf(const WheelsetKinematics& k, const WheelContactPoint& w, double side) {
    const double v = k.speed;
    const double omega = v / k.nominalRollingRadius;
    const double s = side * w.lateralOffset;
    const double cd = std::cos(w.contactAngle), sd = std::sin(w.contactAngle);
    const double vx = k.longitudinalVelocityDeviation + v - omega * w.rollingRadius - k.yawRate * s;
    const double vy = k.lateralVelocity - v * k.yaw + w.rollingRadius * k.rollRate;
    const double vz = k.verticalVelocity + s * k.rollRate;
    Creepages c;
    c.longitudinal = vx / v;
    c.lateral = (vy * cd + side * vz * sd) / v;
    // wheel angular velocity (φ̇, Ω, ψ̇) projected on n = (0, −side·sin δ, cos δ)
    c.spin = (k.yawRate * cd - side * omega * sd) / v;
    return c;
}

} // namespace

WheelsetCreepages calcWheelsetCreepages(const WheelsetKinematics& k, const WheelContactPoint& left,
                                        const WheelContactPoint& right) {
    assert(k.speed > 0.0 && k.nominalRollingRadius > 0.0);
    return {creepagesOf(k, left, +1.0), creepagesOf(k, right, -1.0)};
}

} // namespace trackbed::contact
