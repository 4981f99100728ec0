// The heavy-haul study's report: tables like the study's Tables 3–7 and the dynamic stress
// coefficient (CSV and Markdown), plots (PNG and SVG, with gnuplot when it is installed),
// and report.md that sets the 30 t results beside the study's (reference/*.csv). Every
// acceleration is headed by its maximum in the probe's resolved band, with the band beside it;
// the unfiltered, 50 Hz and 100 Hz maxima follow, flagged where they reach beyond the band
// (columns: docs/results-format.md, "The heavy-haul study's report").
#pragma once

#include "framework/api/scenario.h"

#include <string>
#include <vector>

namespace trackbed::heavy_haul_study {

void writeStudyReport(const ParameterSet& params, const std::vector<CaseResult>& results,
                      const std::string& outDir, const std::vector<double>& depths);

} // namespace trackbed::heavy_haul_study
