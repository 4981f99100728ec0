// runCase: builds one case (train from its URDF or consist file, the track coupling the case
// names), integrates it in time with Simbody (or moves the static loads for a quasi-static
// case), samples the probes at the output rate and writes the case folder atomically
// (histories.csv and wheel_loads.csv or results.h5, summary.json; docs/results-format.md).
//
// Steps of a case, each a function in case_runner.cpp:
//   loadCaseConsist → prepare the coupling → placeTrain → runQuasiStatic | runDynamic
//   (buildCoupledSystem, chooseIntegrator, the output loop) → lowPassMaxima → makeSummary.
#pragma once

#include "framework/api/model_store.h"
#include "framework/api/scenario.h"

#include <functional>
#include <string>

namespace trackbed {

class Registry;

struct RunSettings {
    std::string outDir;            ///< the sweep folder
    std::string cacheDir;          ///< the couplings' on-disk model cache
    /// Models shared by the cases of this process (host-owned; null: one store per case).
    ModelStore* models = nullptr;
};

/// Progress of one case: fraction done in [0, 1] and simulated time.
using ProgressCallback = std::function<void(double fraction, double simulatedTime)>;

/// Everything that defines a case's results, as a JSON object: the spec, the vehicle, consist
/// and track file contents (FNV-1a), the hash of the track model built from them, the
/// version. Written into the case's summary.json as "inputs"; a rerun reruns a finished case
/// whose inputs differ instead of reusing it.
std::string caseInputsJson(const CaseSpec& spec, const std::string& trackModelHash);

/// The integration step a case takes (s): `requested`, or the largest step below it that fits
/// a whole number of times into the output interval `outputInterval` (the run stops on every
/// output time, so a step that does not fit would be cut short before each one).
double stepFittingOutput(double requested, double outputInterval);

/// Runs one case; failures (bad input, numerical faults) are returned in CaseResult, not thrown.
CaseResult runCase(const CaseSpec& spec, const RunSettings& settings, Registry& registry,
                   const ProgressCallback& progress);

} // namespace trackbed
