#include "contact/contact_geometry.h"

#include "common/input_error.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

namespace trackbed::contact {

double conicalRollingRadius(double r0, double conicity, double y, double y0) {
    return r0 + conicity * (y - y0);
}

ContactGeometryTable::ContactGeometryTable(const ProfileCurve& wheel, const ProfileCurve& rail,
                                           const WheelRailPlacement& p)
    : wheel_(wheel), rail_(rail), placement_(p) {
    assert(p.step > 0.0 && p.maxDisplacement > 0.0);
    const int n = static_cast<int>(std::ceil(p.maxDisplacement / p.step));
    table_.reserve(2 * n + 1);
    for (int i = -n; i <= n; ++i) table_.push_back(solve(i * p.step));
    // rise relative to the centred wheelset
    const double rise0 = table_[n].rise;
    for (auto& g : table_) g.rise -= rise0;
}

WheelContactGeometry ContactGeometryTable::solve(double y) const {
    const WheelRailPlacement& p = placement_;
    const double cc = std::cos(p.railCant), sc = std::sin(p.railCant);
    // Rail point of profile coordinate u, canted about its crown: rotated by +cant in the
    // (Y, z) plane, so the left rail's top rises towards the field side (normal inwards).
    auto railPoint = [&](double u, double& Y, double& Z) {
        const double z = rail_.value(u);
        Y = p.railCentreOffset + u * cc - z * sc;
        Z = u * sc + z * cc;
    };
    // vertical gap (wheel surface above rail surface) at rail parameter u; +inf off the wheel
    auto gap = [&](double u) {
        double Y, Z;
        railPoint(u, Y, Z);
        const double s = Y - (y + p.tapeCircleOffset);
        if (s < wheel_.yMin() || s > wheel_.yMax()) return std::numeric_limits<double>::infinity();
        const double zWheel = -(p.nominalRollingRadius + wheel_.value(s));
        return zWheel - Z;
    };
    // Global scan of the rail head (flange contact can be far from tread contact), then a
    // golden-section refinement in the best bracket.
    const double u0 = rail_.yMin(), u1 = rail_.yMax();
    const int samples = 2000;
    const double du = (u1 - u0) / samples;
    int best = -1;
    double bestGap = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= samples; ++i) {
        const double g = gap(u0 + i * du);
        if (g < bestGap) {
            bestGap = g;
            best = i;
        }
    }
    if (best < 0) {
        std::ostringstream s;
        s << "contact geometry: wheel profile " << wheel_.name() << " and rail profile "
          << rail_.name() << " do not overlap laterally at wheelset displacement y = " << y << " m";
        throw NumericalError(s.str());
    }
    double a = u0 + std::max(0, best - 1) * du, b = u0 + std::min(samples, best + 1) * du;
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - phi * (b - a), d = a + phi * (b - a);
    double gc = gap(c), gd = gap(d);
    for (int it = 0; it < 60 && (b - a) > 1e-10; ++it) {
        if (gc < gd) {
            b = d;
            d = c;
            gd = gc;
            c = b - phi * (b - a);
            gc = gap(c);
        } else {
            a = c;
            c = d;
            gc = gd;
            d = a + phi * (b - a);
            gd = gap(d);
        }
    }
    const double u = 0.5 * (a + b);
    double Y, Z;
    railPoint(u, Y, Z);
    const double s = Y - (y + p.tapeCircleOffset);

    WheelContactGeometry g;
    g.wheelProfileY = s;
    g.railProfileY = u;
    const double dr = wheel_.value(s), drS = wheel_.slope(s), drSS = wheel_.secondDerivative(s);
    g.point.rollingRadius = p.nominalRollingRadius + dr;
    // wheel surface z_w(Y) = −(r0 + dr): slope −dr'; the normal tilts inwards by atan(−dr')
    g.point.contactAngle = std::atan(-drS);
    g.point.lateralOffset = Y - y;
    // lateral curvatures, convex positive (hertz_ellipse.h): wheel body above its surface,
    // rail body below; curvature is unchanged by the cant rotation
    const double zr1 = rail_.slope(u), zr2 = rail_.secondDerivative(u);
    g.curvatures.wheelLateral = -drSS / std::pow(1.0 + drS * drS, 1.5);
    g.curvatures.railLateral = -zr2 / std::pow(1.0 + zr1 * zr1, 1.5);
    g.curvatures.wheelRolling = wheelRollingCurvature(g.point.rollingRadius, g.point.contactAngle);
    g.curvatures.railRolling = 0.0;
    // the axle end must rise by −(least gap) to touch; constant parts cancel in the table
    g.rise = -gap(u);
    return g;
}

WheelContactGeometry ContactGeometryTable::lookUp(double y) const {
    const double t = std::clamp(y, -placement_.maxDisplacement, placement_.maxDisplacement);
    const int n = static_cast<int>(table_.size() / 2);
    double x = t / placement_.step + n;
    auto i = static_cast<std::size_t>(std::floor(x));
    if (i >= table_.size() - 1) i = table_.size() - 2;
    const double w = x - static_cast<double>(i);
    const WheelContactGeometry& a = table_[i];
    const WheelContactGeometry& b = table_[i + 1];
    auto mix = [w](double p, double q) { return p + w * (q - p); };
    WheelContactGeometry g;
    g.point.rollingRadius = mix(a.point.rollingRadius, b.point.rollingRadius);
    g.point.contactAngle = mix(a.point.contactAngle, b.point.contactAngle);
    g.point.lateralOffset = mix(a.point.lateralOffset, b.point.lateralOffset);
    g.curvatures.wheelRolling = mix(a.curvatures.wheelRolling, b.curvatures.wheelRolling);
    g.curvatures.wheelLateral = mix(a.curvatures.wheelLateral, b.curvatures.wheelLateral);
    g.curvatures.railRolling = 0.0;
    g.curvatures.railLateral = mix(a.curvatures.railLateral, b.curvatures.railLateral);
    g.wheelProfileY = mix(a.wheelProfileY, b.wheelProfileY);
    g.railProfileY = mix(a.railProfileY, b.railProfileY);
    g.rise = mix(a.rise, b.rise);
    return g;
}

} // namespace trackbed::contact
