// Rigid wheel–rail contact geometry of a wheelset on straight track, from a wheel profile
// and a rail profile (profile_curve.h), tabulated once per pair against the wheelset
// lateral displacement y, then looked up cheaply (linear interpolation, no allocation).
//
// Frame: track frame, y lateral (left positive), z up; wheelset lateral displacement y
// relative to the track centre line. Both rails carry the same profile, canted towards the
// track centre by `railCant`; both wheels carry the same profile (symmetric wheelset), so
// the right wheel at y is the mirror image of the left wheel at −y and one table serves
// both. The contact point is the point of least vertical separation between the wheel
// and the rail surfaces (rigid profiles, wheelset roll neglected: the roll that keeps both
// wheels on the rails changes the contact positions by O(roll·profile slope), below the
// table's resolution for tread contact).
// Outputs per wheel: rolling radius r, contact angle δ (positive when the normal tilts
// towards the track centre, as in creepage.h), lateral distance of the contact point from
// the wheelset centre, and the principal curvatures for hertz_ellipse.h.
#pragma once

#include "contact/creepage.h"
#include "contact/hertz_ellipse.h"
#include "contact/profile_curve.h"

#include <vector>

namespace trackbed::contact {

/// How a wheelset's wheels and the track's rails are placed (defaults: 1435 mm gauge,
/// 1353 mm back-to-back, tape circles 70 mm from the wheel back, 1:40 rail cant).
struct WheelRailPlacement {
    double nominalRollingRadius = 0.42; ///< tape-circle radius r0, m
    double tapeCircleOffset = 0.7465;   ///< lateral distance tape circle – wheelset centre, m
    double railCentreOffset = 0.7535;   ///< lateral distance rail head centre – track centre, m
    double railCant = 1.0 / 40.0;       ///< rail inclination towards the track centre, rad
    double maxDisplacement = 0.012;     ///< table covers y in [−max, +max], m
    double step = 1e-4;                 ///< table spacing, m
};

/// Geometry of one wheel's contact.
struct WheelContactGeometry {
    WheelContactPoint point;     ///< r, δ, lateral offset (for calcWheelsetCreepages)
    ContactCurvatures curvatures; ///< for calcHertzEllipse
    double wheelProfileY = 0.0;  ///< contact position on the wheel profile (profile y), m
    double railProfileY = 0.0;   ///< contact position on the rail profile (profile y), m
    double rise = 0.0;           ///< vertical rise of this wheel's axle end at contact, m
};

class ContactGeometryTable {
public:
    /// Builds the table (a few ms). Throws NumericalError if no contact is found at some y
    /// (profiles do not overlap laterally).
    ContactGeometryTable(const ProfileCurve& wheel, const ProfileCurve& rail,
                         const WheelRailPlacement& placement = {});

    /// Left wheel (+y side) at wheelset displacement y; y outside the table is clamped.
    WheelContactGeometry left(double y) const { return lookUp(y); }
    /// Right wheel at displacement y (mirror of the left wheel at −y).
    WheelContactGeometry right(double y) const { return lookUp(-y); }
    const WheelRailPlacement& placement() const { return placement_; }

    /// The contact search at one displacement, without the table (for tests and tables).
    WheelContactGeometry solve(double y) const;

private:
    WheelContactGeometry lookUp(double y) const;

    ProfileCurve wheel_; ///< copies: the table owns what it was built from
    ProfileCurve rail_;
    WheelRailPlacement placement_;
    std::vector<WheelContactGeometry> table_;
};

/// Closed form for a pure cone of conicity λ (r = r0 − λ s on the wheel profile) when the
/// contact stays on the cone: r = r0 + λ (y − y0), δ = atan λ, for the left wheel.
double conicalRollingRadius(double r0, double conicity, double displacement, double offset);

} // namespace trackbed::contact
