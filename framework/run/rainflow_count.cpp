#include "framework/run/rainflow_count.h"

#include <cmath>

namespace trackbed {

std::vector<double> reversals(const std::vector<double>& h) {
    std::vector<double> r;
    for (double v : h) {
        if (!r.empty() && v == r.back()) continue;
        // A point that continues the current direction replaces the last one.
        if (r.size() >= 2 && (r.back() - r[r.size() - 2]) * (v - r.back()) > 0.0) {
            r.back() = v;
            continue;
        }
        r.push_back(v);
    }
    return r;
}

std::vector<RainflowCycle> rainflowCount(const std::vector<double>& history) {
    std::vector<RainflowCycle> cycles;
    std::vector<double> stack; // the points read and not yet counted (E1049's "S" at stack[0])
    for (double point : reversals(history)) {
        stack.push_back(point);
        // E1049 §5.4.4.2–3: X = the range of the last two points, Y = the range before it;
        // while X ≥ Y, Y is counted: a half cycle if it holds the starting point, else a full
        // cycle whose two points are discarded.
        while (stack.size() >= 3) {
            const size_t n = stack.size();
            const double x = std::abs(stack[n - 1] - stack[n - 2]);
            const double y = std::abs(stack[n - 2] - stack[n - 3]);
            if (x < y) break;
            const double a = stack[n - 3], b = stack[n - 2];
            if (n == 3) {
                cycles.push_back({y, 0.5 * (a + b), 0.5});
                stack.erase(stack.begin()); // the start point moves on
            } else {
                cycles.push_back({y, 0.5 * (a + b), 1.0});
                stack.erase(stack.end() - 3, stack.end() - 1);
            }
        }
    }
    // §5.4.4.4: the residue's ranges are half cycles.
    for (size_t i = 1; i < stack.size(); ++i)
        cycles.push_back({std::abs(stack[i] - stack[i - 1]), 0.5 * (stack[i] + stack[i - 1]), 0.5});
    return cycles;
}

} // namespace trackbed
