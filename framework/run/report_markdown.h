// What the engineering sections of a report (framework/api/engineering_report.h) share: a
// Markdown table, numbers printed as the scenarios' reports print them (4 significant digits),
// and the resolved band a case's wheel–rail forces and car-body motions are judged against.
#pragma once

#include "framework/api/case_summary.h"

#include <string>
#include <vector>

namespace trackbed::report_markdown {

/// `v` with `digits` significant digits; "n/a" for NaN or infinity (a value not judged).
std::string number(double v, int digits = 4);

/// "pass", or "**fail**" so that a failure stands out in the table.
std::string passText(bool pass);

/// The mark after a value whose band reaches beyond the resolved band (the scenarios' reports
/// use the same words), and the note that explains it.
inline const char* const kBeyondMark = " (beyond band)";
inline const char* const kBeyondNote =
    "\"(beyond band)\": the value holds content above the resolved band (Hz, beside it), where "
    "the track model is not verified; it is not a verified result.";

/// True when a band reaching up to `cutoffHz` (infinite: unfiltered) holds content above
/// `bandHz`. A band equal to the cut-off within round-off (1e-9 relative) is not beyond; no
/// band stated (0) is never judged beyond.
bool beyondBand(double cutoffHz, double bandHz);

/// The resolved band (Hz) of a case nearest the rail: that of its shallowest centreline probe
/// (its shallowest probe when none is on the centreline); 0 when the coupling states none.
/// The wheel–rail forces and what the car bodies feel come from the track's response at the
/// rail, which the model verifies no higher than at its top probes.
double bandNearRailHz(const CaseSummary& summary);

/// "(30 t, 100 km/h)".
std::string loadSpeedText(const CaseSummary& summary);

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::string text() const; ///< "| a | b |" lines with the "---" row under the header
};

} // namespace trackbed::report_markdown
