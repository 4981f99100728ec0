// The engineering sections of a scenario's report (docs/results-format.md, "Engineering
// sections"): running safety and ride of every dynamic case, the stress state at the probes,
// the design-code checks of `trackbed check` with its defaults and, when the run names a
// settlement input, the settlement over the design life. Markdown, numbers with their units;
// the framework renders them from the finished cases' summaries (CaseResult::summary) and from
// the results folder (its sweep summary.json, which the run loop writes before it calls
// Scenario::report), so every scenario that calls them reports the same quantities the same
// way. A scenario's report() calls engineeringSections() and writes the text where its page
// wants it; appending settlementInputParameter() to parameters() and calling
// checkSettlementInput() from cases() lets a run carry a settlement input.
//
// Why functions the scenario calls rather than sections the run loop appends to report.md:
// the report's files and layout belong to the scenario (docs/results-format.md: "the report
// files belong to the scenario"), a scenario may write no report.md or several pages, and only
// the scenario knows its parameters (the settlement input among them). Why not an interface
// object handed to report(): that would change Scenario::report and its port for every plugin,
// in and out of tree. These are plain functions of the framework library every plugin links
// already (as writeFileAtomically and readResultTable are); what they throw reaches the
// plugin's report(), whose port catches it on the plugin's side of the boundary like any of its
// own exceptions. The checks themselves stay in the framework (framework/run/code_checks.h),
// which scenario plugins do not include.
#pragma once

#include "framework/api/case_spec.h"
#include "framework/api/parameters.h"
#include "framework/api/scenario.h"

#include <string>
#include <vector>

namespace trackbed {

inline const char* const kSettlementInputKey = "settlement";

/// The `settlement` parameter: the path of a settlement input file (TOML, docs/settlement.md);
/// "" (the default): the run's report has no settlement, only how to get one.
ParameterSpec settlementInputParameter();

/// Reads and checks the settlement input `file` against the cases a run is about to make:
/// every key as `trackbed check --settlement` checks it, the soil layers against those of the
/// cases' track, and every traffic share's axle load and speed against the cases'. Throws
/// InputError naming the file, line and key (or the parameter when the file is missing); does
/// nothing when `file` is empty. Call it from cases(), so that a bad input stops the run
/// before any case runs.
void checkSettlementInput(const std::string& file, const std::vector<CaseSpec>& cases);

struct EngineeringReportOptions {
    std::string settlementFile; ///< a settlement input; "" for none
};

/// Markdown sections, each starting with a "## " heading and ending with a blank line.
struct EngineeringSections {
    std::string runningSafety; ///< Y/Q, ΔQ/Q0, ΣY per dynamic case against their limits
    std::string ride;          ///< Sperling's Wz and EN 12299's Cc per dynamic case
    std::string stressState;   ///< σ1, σ1 − σ3, τ_oct, ε_zz, rainflow per centreline depth
    std::string codeChecks;    ///< `trackbed check` with its defaults
    std::string settlement;    ///< Li–Selig over the design life, or how to get it
    std::string markdown() const { return runningSafety + ride + stressState + codeChecks + settlement; }
};

/// The sections for the finished cases of `results` and the results folder `resultsDir`.
/// A check the folder does not allow (no sweep summary, a case the checks cannot read, a
/// settlement input that names no finished case) is not made: its section says why, in the
/// words of the InputError `trackbed check` would print, and the rest of the report stands.
EngineeringSections engineeringSections(const std::vector<CaseResult>& results, const std::string& resultsDir,
                                        const EngineeringReportOptions& options = {});

} // namespace trackbed
