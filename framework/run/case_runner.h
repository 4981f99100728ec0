// runCase: builds one case (train from its URDF, track coupling from its plugin), integrates
// it in time with Simbody, samples the probes at the output rate and writes the case folder
// atomically (histories.csv, wheel_loads.csv, summary.json).
//
// Data flow: CaseSpec → vehicles::loadVehicle/buildTrain → TrackCoupling::prepare/build →
// Simbody integrator → TrackCoupling::sample at each output time → CaseOutput.
#pragma once

#include "framework/api/scenario.h"

#include <functional>
#include <string>

namespace trackbed {

class Registry;

struct RunSettings {
    std::string outDir;            ///< the sweep folder
    std::string cacheDir;          ///< reduced-model cache
    std::string couplingName = "track_subgrade";
    double leadDistance = 2.0;     ///< m between the front wheel and the FE section at t = 0
    /// Lead distance when the track has an irregularity: room for it to fade in (m).
    double leadDistanceIrregular = 20.0;
    double trailDistance = 12.0;   ///< m the last wheel runs past the farthest probe
};

/// Progress of one case: fraction done in [0, 1] and simulated time.
using ProgressCallback = std::function<void(double fraction, double simulatedTime)>;

/// Everything that defines a case's results, as a JSON object: the spec, the vehicle and track
/// file contents (FNV-1a hash), the hash of the track model built from them, the version.
/// Written into the case's summary.json as "inputs"; a rerun reruns a finished case whose
/// inputs differ instead of reusing it.
std::string caseInputsJson(const CaseSpec& spec, const std::string& trackModelHash);

/// The integration step a case takes (s): `requested`, or the largest step below it that fits
/// a whole number of times into the output interval `outputInterval` (the run stops on every
/// output time, so a step that does not fit would be cut short before each one).
double stepFittingOutput(double requested, double outputInterval);

/// Runs one case; failures (bad input, numerical faults) are returned in CaseResult, not thrown.
CaseResult runCase(const CaseSpec& spec, const RunSettings& settings, Registry& registry,
                   const ProgressCallback& progress);

} // namespace trackbed
