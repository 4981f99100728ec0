// runSweep: runs a scenario's cases, `jobs` at a time, skipping cases whose folder is already
// finished; prints progress with an ETA per case and for the sweep; writes the sweep's
// summary.json (atomically) and asks the scenario for its report.
#pragma once

#include "framework/api/scenario.h"
#include "framework/run/case_runner.h"

#include <string>

namespace trackbed {

struct SweepOptions {
    RunSettings run;
    int jobs = 0;          ///< 0: all cores
    bool quiet = false;
    std::string scenarioName;
};

/// The first input that differs between a finished case's summary.json text and
/// caseInputsJson() of the case as specified now (with its track model's hash), as
/// "key old -> new"; "" when they agree.
/// An unreadable summary, or one without recorded inputs, counts as differing.
std::string changedInput(const std::string& summaryText, const std::string& inputsText);

/// Returns the number of failed cases.
int runSweep(const Scenario& scenario, const ParameterSet& params, const SweepOptions& options,
             Registry& registry);

} // namespace trackbed
