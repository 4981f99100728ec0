// Wheel loads from the command line: "X_M:KN" = a vertical load of KN kilonewtons on each
// rail at x = X_M metres along the track (track frame, full_model.h).
#pragma once

#include "track/static_response.h"

#include <string>
#include <vector>

namespace trackbed::track {

/// Parses the specs into loads on both rails (N, downward). Throws InputError naming the
/// option and the bad text.
std::vector<WheelLoad> parseWheelLoads(const std::vector<std::string>& specs,
                                       const std::string& option = "--wheel-load");

/// Parses "D1,D2,…" (metres, ≥ 0). Throws InputError.
std::vector<double> parseDepthList(const std::string& text, const std::string& option = "--probes");

} // namespace trackbed::track
