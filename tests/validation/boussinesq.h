// Boussinesq's elastic half-space under a uniform vertical load on a rectangle: σzz at depth,
// the closed form the validation tests compare the finite-element model with.
#pragma once

#include <cmath>

namespace trackbed::validation {

/// Holl (1940), docs/reference/closed-forms.md §3.2: σzz under a corner of a b × l
/// rectangle carrying a uniform pressure q, at depth z > 0 (compression positive, units of q).
inline double hollCorner(double q, double b, double l, double z) {
    const double r1 = std::sqrt(l * l + z * z), r2 = std::sqrt(b * b + z * z);
    const double r3 = std::sqrt(l * l + b * b + z * z);
    return q / (2 * M_PI) *
           (std::atan(l * b / (z * r3)) + l * b * z / r3 * (1 / (r1 * r1) + 1 / (r2 * r2)));
}

/// σzz at depth z under the point (x, y) of the surface from a uniform pressure q on the
/// rectangle [x1, x2] × [y1, y2] (x1 < x2, y1 < y2): four signed corner rectangles.
inline double rectangleStress(double q, double x1, double x2, double y1, double y2, double x,
                              double y, double z) {
    auto corner = [&](double a, double b) {
        if (a == 0.0 || b == 0.0) return 0.0;
        const double sign = (a > 0) == (b > 0) ? 1.0 : -1.0;
        return sign * hollCorner(q, std::abs(a), std::abs(b), z);
    };
    return corner(x2 - x, y2 - y) - corner(x1 - x, y2 - y) - corner(x2 - x, y1 - y) +
           corner(x1 - x, y1 - y);
}

} // namespace trackbed::validation
