// One-dimensional node spacings for the structured mesh: uniform subdivision of an interval
// and geometric grading away from a fine end. Coordinates are whatever axis the caller uses.
#pragma once

#include <vector>

namespace trackbed::track {

/// Points a = p0 < … < pn = b with n = ceil((b − a)/maxSize) equal pieces.
std::vector<double> uniformPoints(double a, double b, double maxSize);

/// Points from `from` to `to` (either order) whose piece sizes start near `startSize` at
/// `from`, grow by `growth` per piece and stop growing at `maxSize`; the sizes are then scaled
/// to fit the interval exactly. The first point is `from`, the last `to`.
std::vector<double> gradedPoints(double from, double to, double startSize, double growth,
                                 double maxSize);

/// The points with every piece split into `pieces` equal parts (pieces ≥ 1), in the same order.
std::vector<double> subdividedPoints(const std::vector<double>& points, int pieces);

} // namespace trackbed::track
