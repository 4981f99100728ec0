// runSweep: runs a scenario's cases, `jobs` at a time, skipping cases whose folder is already
// finished; prints progress with an ETA per case and for the sweep; writes the sweep's
// summary.json (atomically) and asks the scenario for its report.
// Who runs the cases of a batch is a CaseScheduler: by default threads of this process; a
// distributed sweep (framework/mpi/, docs/cluster.md) hands them to other processes, which
// make the same case list with sweepCases() and run each with runCase().
#pragma once

#include "framework/api/scenario.h"
#include "framework/run/case_runner.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace trackbed {

/// The cases of one batch that have to run: indices `todo` into `cases`, made from `params`
/// (with the seed stopping rule, each batch has its own seed list). A scheduler fills
/// `results[i]` for every i in `todo`.
struct CaseBatch {
    const ParameterSet& params;
    const std::vector<CaseSpec>& cases;
    const std::vector<size_t>& todo;
    std::vector<CaseResult>& results;
};

using CaseScheduler = std::function<void(const CaseBatch& batch, const RunSettings& run, Registry& registry)>;

struct SweepOptions {
    RunSettings run;
    int jobs = 0;          ///< 0: all cores
    bool quiet = false;
    std::string scenarioName;
    /// Empty: the cases run `jobs` at a time as threads of this process.
    CaseScheduler scheduler;
};

/// A sweep's scenario, parameters and options, read from the command line (or elsewhere),
/// with the registry its plugins are in.
struct SweepInputs {
    std::unique_ptr<Scenario> scenario;
    ParameterSet params;
    SweepOptions options;
    Registry* registry = nullptr;
};

/// The cases `params` make, each vehicle, consist and track named by a path, their ids
/// checked distinct (InputError otherwise): every process of a distributed sweep makes the
/// same list from the same parameters.
std::vector<CaseSpec> sweepCases(const Scenario& scenario, const ParameterSet& params,
                                 const std::string& scenarioName);

/// The result of a case whose finished folder `outDir`/<id> holds its summary.json (throws
/// std::runtime_error when that summary cannot be read back).
CaseResult finishedCaseResult(const CaseSpec& spec, const std::string& outDir);

/// The first input that differs between a finished case's summary.json text and
/// caseInputsJson() of the case as specified now (with its track model's hash), as
/// "key old -> new"; "" when they agree.
/// An unreadable summary, or one without recorded inputs, counts as differing.
std::string changedInput(const std::string& summaryText, const std::string& inputsText);

/// Returns the number of failed cases.
int runSweep(const Scenario& scenario, const ParameterSet& params, const SweepOptions& options,
             Registry& registry);

} // namespace trackbed
