// Rainflow counting of a load history: ASTM E1049-85 (reapproved 2017), "Standard Practices
// for Cycle Counting in Fatigue Analysis", §5.4.4 (rainflow counting, the three-point rule
// applied to the reversals as they are read, with the residue counted as half cycles).
#pragma once

#include <vector>

namespace trackbed {

struct RainflowCycle {
    double range = 0.0; ///< peak-to-valley (same unit as the history)
    double mean = 0.0;  ///< (peak + valley) / 2
    double count = 0.0; ///< 1 for a full cycle, 0.5 for a half cycle
};

/// The turning points of `history` (consecutive equal values merged, the first and last
/// samples kept).
std::vector<double> reversals(const std::vector<double>& history);

/// The cycles of `history` in the order ASTM E1049 §5.4.4 extracts them.
std::vector<RainflowCycle> rainflowCount(const std::vector<double>& history);

} // namespace trackbed
