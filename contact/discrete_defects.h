// Discrete vertical defects, expressed as an equivalent rail-top height error η in metres
// with the sign of irregularity.h (positive = rail top higher, so a dip or a flat is < 0
// and reduces the wheel–rail compression). Track frame: x along the track, m.
#pragma once

namespace trackbed::contact {

/// A dipped rail joint: a V-shaped dip of total angle 2α = `angle` (rad, the sum of the two
/// rail-end slopes, as in Jenkins et al. 1974, Railway Engineering Journal 3(1):2–16) and
/// total `length` (m), centred at `position` (m): η(s) = −(angle/2)(length/2 − |s|) for
/// |s| <= length/2, s = x − position; depth = angle·length/4.
struct DippedJoint {
    double position = 0.0;
    double angle = 0.0;
    double length = 0.0;

    double vertical(double x) const;
    double depth() const { return 0.25 * angle * length; }
};

/// A wheel flat of chord `length` (m) and `depth` (m) on a wheel of radius `wheelRadius`,
/// as the haversine (rounded-flat) profile of Zhai (2020) and Newton & Clark (1979, J. Mech.
/// Eng. Sci. 21:287–297): η(s) = −(depth/2)(1 − cos(2π s/length)) for 0 <= s <= length, with
/// s the distance rolled since the flat's leading edge first touched the rail, repeating
/// every 2π·wheelRadius. A fresh (sharp) flat of the same chord has depth ≈ length²/(16 R).
struct WheelFlat {
    double length = 0.0;
    double depth = 0.0;
    double wheelRadius = 0.42;
    double firstContact = 0.0; ///< rolled distance (m) at which the flat first meets the rail

    /// Equivalent height error (m, <= 0) at a rolled distance (m) of the wheel.
    double vertical(double rolledDistance) const;
};

/// Checks defect parameters; throws InputError naming `where` and the bad field.
void validateDippedJoint(const DippedJoint& joint, const char* where);
void validateWheelFlat(const WheelFlat& flat, const char* where);

} // namespace trackbed::contact
