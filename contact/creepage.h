// Creepages of the two wheels of a wheelset from its kinematics (linear, small angles).
// Called by the coupled force element at every step: no allocation, no exceptions.
//
// Frames. Track frame: x along the track in the running direction, y lateral (left
// positive), z up. Wheelset: lateral displacement y, yaw ψ (about +z, nose to the left
// positive), roll φ (about +x, left side up positive), all relative to the rails at the
// contact (the caller subtracts the rail motion and the alignment irregularity). The
// wheelset spins at the prescribed rate Ω = V/r0 (r0 the nominal rolling radius), so a
// wheel rolling without slip at radius r0 has zero longitudinal creepage.
// Contact frame of each wheel (right-handed, the same rule for both wheels): x along
// track x; n the contact normal pointing from the rail into the wheel; t lateral in the
// tangent plane with x × t = n. Left wheel t = (0, cos δL, sin δL), n = (0, −sin δL, cos δL); right wheel
// t = (0, cos δR, −sin δR), n = (0, sin δR, cos δR). The contact angle δ is positive when
// the normal tilts towards the track centre (tread rising towards the flange), so in
// flange contact both δ are large and positive.
// Creepage = velocity of the wheel material at the contact relative to the rail material,
// divided by V: ξx, ξy (dimensionless) along x and t, ξsp (1/m) = wheel angular velocity
// along n divided by V (rail angular velocity zero).
//
// Formulas (rigid wheelset, linear in ψ; wheel contact point at lateral offset s, s_L = +bL,
// s_R = −bR, and height −r below the axle; cf. Garg & Dukkipati, Dynamics of railway vehicle
// systems, 1984, §5):
//   v_x = Δẋ + V − Ω r − ψ̇ s,   v_y = ẏ − Vψ + r φ̇,   v_z = ż + s φ̇
//   ξx = v_x / V,  ξy = (v_y cos δ ± v_z sin δ)/V (+ left, − right),
//   ξsp = (ψ̇ cos δ ∓ Ω sin δ)/V (− left, + right).
// With the wheel held on the rail (ż = ẏ tan δ) ξy reduces to the textbook (ẏ − Vψ)/(V cos δ).
#pragma once

#include "contact/kalker_creep.h"

namespace trackbed::contact {

/// Wheelset motion relative to the rails (track frame, SI units).
struct WheelsetKinematics {
    double lateralDisplacement = 0.0; ///< y, m (kept for the caller's geometry look-up)
    double yaw = 0.0;                 ///< ψ, rad
    double lateralVelocity = 0.0;     ///< ẏ, m/s
    double verticalVelocity = 0.0;    ///< ż of the axle relative to the rail, m/s
    double yawRate = 0.0;             ///< ψ̇, rad/s
    double rollRate = 0.0;            ///< φ̇, rad/s
    double longitudinalVelocityDeviation = 0.0; ///< Δẋ from the prescribed motion, m/s
    double speed = 0.0;               ///< V, the rolling speed, m/s (> 0)
    double nominalRollingRadius = 0.0; ///< r0, m: Ω = V/r0
};

/// Contact geometry of one wheel (from contact_geometry.h or a conical closed form).
struct WheelContactPoint {
    double rollingRadius = 0.0;  ///< r, m
    double contactAngle = 0.0;   ///< δ, rad (see the header)
    double lateralOffset = 0.0;  ///< b > 0: distance of the contact point from the wheelset centre, m
};

struct WheelsetCreepages {
    Creepages left;
    Creepages right;
};

/// Creepages of both wheels. Asserts V > 0 and r0 > 0.
WheelsetCreepages calcWheelsetCreepages(const WheelsetKinematics& kinematics,
                                        const WheelContactPoint& left,
                                        const WheelContactPoint& right);

} // namespace trackbed::contact
