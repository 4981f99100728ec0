#include "framework/run/stress_state_recorder.h"

#include "framework/run/case_output.h"
#include "framework/run/stress_invariants.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace trackbed {

namespace {
std::array<double, 6> component(const std::vector<double>& all, size_t p) {
    std::array<double, 6> v{};
    std::copy_n(all.begin() + static_cast<std::ptrdiff_t>(6 * p), 6, v.begin());
    return v;
}
} // namespace

void StressStateRecorder::record(double time, const CouplingSample& sample) {
    if (sample.probeStress.empty()) return;
    const size_t np = sample.probeStress.size() / 6;
    if (extremes_.empty()) {
        extremes_.resize(np);
        sigmaZZ_.resize(np);
    }
    if (np != extremes_.size() || sample.probeStrain.size() != 6 * np)
        throw std::logic_error("StressStateRecorder: probe tensors changed size during a run");
    for (size_t p = 0; p < np; ++p) {
        const PrincipalValues s = principalValues(component(sample.probeStress, p));
        const PrincipalValues e = principalValues(component(sample.probeStrain, p), true);
        Extremes& x = extremes_[p];
        x.majorPrincipal = std::max(x.majorPrincipal, s.first);
        if (s.deviator() > x.deviator) {
            x.deviator = s.deviator();
            x.timeOfDeviator = time;
        }
        x.octahedral = std::max(x.octahedral, s.octahedralShear());
        x.strainZZ = std::max(x.strainZZ, sample.probeStrain[6 * p + 2]);
        x.shearStrain = std::max(x.shearStrain, e.first - e.third); // γ_max = ε1 − ε3 (engineering)
        sigmaZZ_[p].push_back(sample.probeStress[6 * p + 2]);
    }
}

void StressStateRecorder::finish(std::vector<ProbeResult>& probes) {
    if (empty()) return;
    if (probes.size() != extremes_.size())
        throw std::logic_error("StressStateRecorder: probe count differs from the summary's");
    for (size_t p = 0; p < probes.size(); ++p) {
        const Extremes& x = extremes_[p];
        ProbeResult& r = probes[p];
        r.maxMajorPrincipal = x.majorPrincipal;
        r.maxDeviator = x.deviator;
        r.timeOfMaxDeviator = x.timeOfDeviator;
        r.maxOctahedralShear = x.octahedral;
        r.maxStrainZZ = x.strainZZ;
        r.maxShearStrain = x.shearStrain;
        cycles_.push_back(rainflowCount(sigmaZZ_[p]));
        const std::vector<RainflowCycle>& cycles = cycles_.back();
        double largest = 0.0;
        for (const auto& c : cycles) largest = std::max(largest, c.range);
        double counted = 0.0;
        for (const auto& c : cycles)
            if (c.range >= kRainflowRangeFloor * largest) counted += c.count;
        r.rainflowMaxRange = largest;
        r.rainflowCycles = counted;
    }
}

void writeRainflowCsv(const std::string& path, const StressStateRecorder& recorder,
                      const std::vector<ProbeResult>& probes) {
    CsvWriter csv(path, {"probe", "depth_m", "lateral_m", "x_m", "range_kPa", "mean_kPa", "cycles"});
    for (size_t p = 0; p < probes.size(); ++p)
        for (const auto& c : recorder.rainflow(p))
            csv.row({double(p), probes[p].probe.depth, probes[p].probe.lateral, probes[p].probe.x,
                     c.range / 1e3, c.mean / 1e3, c.count});
    csv.close();
}

} // namespace trackbed
