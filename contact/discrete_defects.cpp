#include "contact/discrete_defects.h"

#include "common/input_error.h"

#include <cmath>

namespace trackbed::contact {

double DippedJoint::vertical(double x) const {
    const double s = std::fabs(x - position);
    if (s >= 0.5 * length) return 0.0;
    // V dip: each rail end slopes down by α = angle/2 towards the joint (Jenkins et al. 1974)
    return -0.5 * angle * (0.5 * length - s);
}

double WheelFlat::vertical(double rolled) const {
    const double circumference = 2.0 * M_PI * wheelRadius;
    double s = std::fmod(rolled - firstContact, circumference);
    if (s < 0.0) s += circumference;
    if (s > length) return 0.0;
    // haversine flat (Newton & Clark 1979; Zhai 2020, wheel flat excitation)
    return -0.5 * depth * (1.0 - std::cos(2.0 * M_PI * s / length));
}

void validateDippedJoint(const DippedJoint& j, const char* where) {
    if (!(j.angle >= 0.0 && j.angle < 0.2))
        throw InputError({where, 0, "angle"}, formatValue(j.angle),
                         "a total joint angle 2α in rad, 0 <= angle < 0.2");
    if (!(j.length > 0.0 && j.length < 10.0))
        throw InputError({where, 0, "length"}, formatValue(j.length),
                         "a dip length in m, 0 < length < 10");
}

void validateWheelFlat(const WheelFlat& f, const char* where) {
    if (!(f.wheelRadius > 0.0))
        throw InputError({where, 0, "wheel_radius"}, formatValue(f.wheelRadius), "a positive radius in m");
    if (!(f.length > 0.0 && f.length < 2.0 * M_PI * f.wheelRadius))
        throw InputError({where, 0, "length"}, formatValue(f.length),
                         "a flat length in m, 0 < length < the wheel circumference");
    if (!(f.depth >= 0.0 && f.depth < f.wheelRadius))
        throw InputError({where, 0, "depth"}, formatValue(f.depth),
                         "a flat depth in m, 0 <= depth < the wheel radius");
}

} // namespace trackbed::contact
