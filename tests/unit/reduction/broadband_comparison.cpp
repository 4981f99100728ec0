// Reduced model against full order under broadband wheel forces; see broadband_comparison.h.
#include "broadband_comparison.h"

#include "contact/band_pass.h"
#include "track/newmark.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace trackbed::track::testing {

// Below 50 Hz split in five: a band's RMS is dominated by its loudest part, so an error in
// 10–20 Hz hid inside a passing 1–50 Hz band (docs/reduction.md, "Verified band").
std::vector<std::pair<double, double>> verificationBands() {
    return {{1.0, 5.0},    {5.0, 10.0},    {10.0, 20.0},   {20.0, 30.0},
            {30.0, 50.0},  {50.0, 100.0},  {100.0, 200.0}, {200.0, 300.0}};
}

namespace {

// Independent band-limited Gaussian records, one column per wheel, each scaled to rmsN
// exactly and faded in by a smoothstep.
Eigen::MatrixXd broadbandForces(int wheels, int samples, const BroadbandLoadSettings& s) {
    std::mt19937 rng(s.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::MatrixXd f(samples, wheels);
    const double rate = 1.0 / s.timeStep;
    for (int w = 0; w < wheels; ++w) {
        std::vector<double> white(static_cast<size_t>(samples));
        for (double& v : white) v = normal(rng);
        std::vector<double> band = contact::bandPass(white, rate, s.lowHz, s.highHz);
        double sum = 0.0;
        for (double v : band) sum += v * v;
        const double scale = s.forceRmsN / std::sqrt(sum / static_cast<double>(samples));
        for (int k = 0; k < samples; ++k) {
            const double u = std::min(1.0, k * s.timeStep / s.fadeIn);
            f(k, w) = scale * band[static_cast<size_t>(k)] * u * u * (3.0 - 2.0 * u);
        }
    }
    return f;
}

// The record of one probe column after the fade-in.
std::vector<double> after(const Eigen::MatrixXd& h, Eigen::Index column, int first) {
    std::vector<double> y;
    for (Eigen::Index k = first; k < h.rows(); ++k) y.push_back(h(k, column));
    return y;
}

} // namespace

std::vector<std::vector<BandResult>> compareUnderBroadbandForces(
    const FullModel& full, const std::vector<const ReducedModel*>& reducedModels,
    const std::vector<double>& resolvedBandHz, const BroadbandLoadSettings& s) {
    const double x = full.probes.front().x;
    MovingAxleLoads loads;
    loads.axleOffsets = {0.0, -1.83};
    loads.leadPositionAtStart = x + 0.915;
    loads.speed = 0.0;
    loads.wheelLoad = 1.5e5;
    const int samples = static_cast<int>(std::ceil(s.duration / s.timeStep)) + 2;
    loads.forceFluctuations = broadbandForces(4, samples, s);
    loads.fluctuationTimeStep = s.timeStep;
    NewmarkSettings ns;
    ns.timeStep = s.timeStep;
    ns.duration = s.duration;
    const ProbeHistories f = runFullOrderNewmark(full, loads, ns);
    std::printf("full order %d DOF: %.1f s\n", full.dofCount, f.wallSeconds);
    std::vector<std::vector<BandResult>> all;
    for (const ReducedModel* reduced : reducedModels) {
        const ProbeHistories r = runReducedNewmark(*reduced, loads, ns);
        std::printf("reduced %d (%d dynamic): %.2f s\n", reduced->size(), reduced->dynamicCount,
                    r.wallSeconds);
        const int first = static_cast<int>(std::ceil(s.fadeIn / s.timeStep));
        const double rate = 1.0 / s.timeStep;
        std::vector<BandResult> out;
        for (size_t p = 0; p < full.probes.size(); ++p) {
            const Eigen::Index c = static_cast<Eigen::Index>(p);
            const auto fa = after(f.accelerationZ, c, first), ra = after(r.accelerationZ, c, first);
            const auto fs = after(f.stressZZ, c, first), rs = after(r.stressZZ, c, first);
            for (auto [lo, hi] : verificationBands()) {
                std::vector<std::pair<std::pair<double, double>, bool>> parts;
                const double limit = resolvedBandHz[p];
                if (hi <= limit) parts.push_back({{lo, hi}, true});
                else if (lo < limit) {
                    parts.push_back({{lo, limit}, true});
                    parts.push_back({{limit, hi}, false});
                } else parts.push_back({{lo, hi}, false});
                for (const auto& [band, resolved] : parts) {
                    BandResult b;
                    b.probe = static_cast<int>(p);
                    b.label = full.probes[p].label;
                    b.depth = full.probes[p].depth;
                    b.lowHz = band.first;
                    b.highHz = band.second;
                    b.resolved = resolved;
                    b.estimable = band.second - band.first >= kMinimumBins / (s.duration - s.fadeIn);
                    b.fullAz = contact::bandRms(fa, rate, band.first, band.second);
                    b.reducedAz = contact::bandRms(ra, rate, band.first, band.second);
                    b.fullSzz = contact::bandRms(fs, rate, band.first, band.second);
                    b.reducedSzz = contact::bandRms(rs, rate, band.first, band.second);
                    out.push_back(b);
                }
            }
        }
        all.push_back(std::move(out));
    }
    return all;
}

void printBandResults(const std::vector<BandResult>& results) {
    std::printf("probe            depth   band (Hz)   resolved  az full (m/s2)  az red/full  "
                "szz full (Pa)  szz red/full\n");
    for (const auto& b : results)
        std::printf("%-14s %6.2f  %6.1f-%-6.1f %-8s  %12.4g  %10.3f  %12.4g  %10.3f\n",
                    b.label.c_str(), b.depth, b.lowHz, b.highHz,
                    !b.estimable ? "(narrow)" : b.resolved ? "yes" : "no",
                    b.fullAz, b.reducedAz / b.fullAz, b.fullSzz, b.reducedSzz / b.fullSzz);
}

} // namespace trackbed::track::testing
