// The output folder of a finished `trackbed run` as the design-code checks read it
// (docs/results-format.md): the sweep summary, each finished case's summary.json read back
// into a CaseSummary, and each case's probes grouped into lines (one lateral offset, top
// down). Everything that is missing or unreadable throws InputError naming the folder, file
// or key. Units as CaseSummary: SI (Pa, m).
#pragma once

#include "framework/api/case_summary.h"
#include "framework/run/subgrade_bed_depth.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace trackbed {

/// One entry of the sweep summary; `summary` and `inputs` are read only for a finished case.
struct ResultsCase {
    std::string id;
    std::string status;        ///< "ok" or "failed"
    std::string error;         ///< why it failed
    std::string summaryFile;   ///< DIR/<id>/summary.json
    CaseSummary summary;
    nlohmann::json inputs;     ///< the recorded inputs (summary.json "inputs")
    bool ok() const { return status == "ok"; }
    /// True when the case is a quasi-static run (inputs.quasi_static): a static reference.
    bool quasiStatic() const;
};

struct ResultsFolder {
    std::string dir;
    std::string scenario;
    std::vector<ResultsCase> cases; ///< in the sweep summary's order
};

/// Reads DIR/summary.json and every finished case's summary.
ResultsFolder readResultsFolder(const std::string& dir);

/// The probes of one lateral offset, top down (maximum σzz in Pa).
struct ProbeLine {
    std::string label;
    double lateral = 0.0;
    std::vector<DepthStress> profile;
};

/// The probe lines of a case, the centreline first, then by |lateral|: the maximum σzz, or
/// with `deviator` the maximum deviator stress σ1 − σ3 (stress_state). Throws InputError
/// (naming `file`) for a null stress or two probes at one depth of a line.
std::vector<ProbeLine> probeLines(const CaseSummary& summary, const std::string& file,
                                  bool deviator = false);

/// Whether every probe of the case carries the deviator stress (a dynamic case of a
/// coupling that recovers stress tensors).
bool hasDeviatorStress(const CaseSummary& summary);

} // namespace trackbed
