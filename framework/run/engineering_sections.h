// The sections of framework/api/engineering_report.h that are rendered from the cases'
// summaries alone (the design-code checks and the settlement read the results folder:
// engineering_report.cpp). Each returns Markdown under a "## " heading, ending with a blank
// line; failed cases are skipped, cases without the quantity are named as such.
#pragma once

#include "framework/api/scenario.h"

#include <string>
#include <vector>

namespace trackbed {

/// Per dynamic case: max Y/Q, ΔQ/Q0 and ΣY against their limits, the worst case named.
std::string runningSafetySection(const std::vector<CaseResult>& results);

/// Per dynamic case: the largest Sperling Wz and EN 12299 Cc over its car-body points.
std::string rideSection(const std::vector<CaseResult>& results);

/// Per centreline depth of the case with the largest deviator stress: σ1, σ1 − σ3, τ_oct,
/// ε_zz and the rainflow count of σzz.
std::string stressStateSection(const std::vector<CaseResult>& results);

} // namespace trackbed
