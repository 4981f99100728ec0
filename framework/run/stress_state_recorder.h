// StressStateRecorder: what the run loop keeps of every output sample's probe stress and
// strain tensors (CouplingSample::probeStress, probeStrain): per probe the largest major
// principal stress, deviator σ1 − σ3, octahedral shear stress, vertical strain and maximum
// shear strain, and the σzz history for a rainflow count (ASTM E1049, rainflow_count.h).
// Compression positive throughout, as the samples are. Nothing is kept when the coupling gives
// no tensors (the fields of ProbeResult then stay NaN).
#pragma once

#include "framework/api/case_summary.h"
#include "framework/api/track_coupling.h"
#include "framework/run/rainflow_count.h"

#include <string>
#include <vector>

namespace trackbed {

class StressStateRecorder {
public:
    void record(double time, const CouplingSample& sample);
    /// Counts each probe's σzz history by rainflow and writes the maxima and rainflow
    /// summaries into `probes` (same order as the samples').
    void finish(std::vector<ProbeResult>& probes);
    /// The rainflow cycles of probe p's σzz history (Pa), after finish().
    const std::vector<RainflowCycle>& rainflow(size_t probe) const { return cycles_.at(probe); }
    bool empty() const { return sigmaZZ_.empty(); }

private:
    struct Extremes {
        double majorPrincipal = 0.0, deviator = 0.0, timeOfDeviator = 0.0, octahedral = 0.0;
        double strainZZ = 0.0, shearStrain = 0.0;
    };
    std::vector<Extremes> extremes_;
    std::vector<std::vector<double>> sigmaZZ_; ///< per probe, the tensor's σzz at each sample
    std::vector<std::vector<RainflowCycle>> cycles_; ///< per probe, set by finish()
};

/// Ranges of cycles smaller than this fraction of a probe's largest range are left out of
/// `rainflow_cycles` (the counted load cycles): the ripple the irregularity puts on a passing
/// load would otherwise count as cycles. A reporting choice, not a material law: rainflow.csv
/// lists every cycle, and docs/results-format.md says how the count is formed.
constexpr double kRainflowRangeFloor = 0.05;

/// Writes `rainflow.csv` (probe index, depth, lateral, x, range kPa, mean kPa, cycles) into
/// the case folder path given.
void writeRainflowCsv(const std::string& path, const StressStateRecorder& recorder,
                      const std::vector<ProbeResult>& probes);

} // namespace trackbed
