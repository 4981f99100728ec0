#include "track/graded_spacing.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace trackbed::track {

std::vector<double> uniformPoints(double a, double b, double maxSize) {
    assert(b > a && maxSize > 0);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / maxSize - 1e-9)));
    std::vector<double> p(n + 1);
    for (int i = 0; i <= n; ++i) p[i] = a + (b - a) * i / n;
    p[n] = b;
    return p;
}

std::vector<double> gradedPoints(double from, double to, double startSize, double growth,
                                 double maxSize) {
    const double length = std::fabs(to - from);
    assert(length > 0 && startSize > 0 && growth >= 1.0);
    std::vector<double> sizes;
    double sum = 0.0, s = std::min(startSize, maxSize);
    while (sum < length) {
        sizes.push_back(s);
        sum += s;
        s = std::min(s * growth, maxSize);
    }
    // Drop the last piece if the sizes fit the interval better without it.
    if (sizes.size() > 1) {
        const double without = sum - sizes.back();
        if (std::fabs(std::log(length / without)) < std::fabs(std::log(sum / length))) {
            sum = without;
            sizes.pop_back();
        }
    }
    const double scale = length / sum;
    const double dir = to > from ? 1.0 : -1.0;
    std::vector<double> p{from};
    double acc = 0.0;
    for (double piece : sizes) {
        acc += piece * scale;
        p.push_back(from + dir * acc);
    }
    p.back() = to;
    return p;
}

std::vector<double> subdividedPoints(const std::vector<double>& points, int pieces) {
    assert(pieces >= 1);
    if (points.size() < 2 || pieces == 1) return points;
    std::vector<double> out{points.front()};
    for (size_t i = 0; i + 1 < points.size(); ++i) {
        for (int k = 1; k < pieces; ++k)
            out.push_back(points[i] + (points[i + 1] - points[i]) * k / pieces);
        out.push_back(points[i + 1]);
    }
    return out;
}

} // namespace trackbed::track
