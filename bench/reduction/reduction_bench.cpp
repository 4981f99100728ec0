// Reduction benchmark (not a test). Run:
//   bench_reduction [TRACK.toml] [--newmark-seconds S] [--newmark-entry] [--cache-dir DIR]
// For the track (default tracks/heavy-haul.toml): DOF, mesh + assembly time, reduction
// build time, cached save/load time, peak memory, time per reduced-model derivative
// evaluation with 64 wheel loads, and (if S > 0) full-order versus reduced Newmark over S
// seconds of a four-axle load at 100 km/h: wall-time ratio and peak probe errors.
// Ends with one JSON line.
#include "common/entry_point.h"
#include "common/writable_folder.h"
#include "track/assembly.h"
#include "track/model_reduction.h"
#include "track/newmark.h"
#include "track/reduced_model_cache.h"
#include "track/track_description.h"

#include <sys/resource.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
double peakRssGiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0 / 1024.0; // ru_maxrss is in KiB on Linux
}
} // namespace

static int benchmark(int argc, char** argv) {
    using namespace trackbed::track;
    // Line-buffered even into a file: a long run shows how far it got.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    std::string trackFile = std::string(TRACKBED_SOURCE_DIR) + "/tracks/heavy-haul.toml";
    std::string cacheDir = "/tmp";
    double newmarkSeconds = 0.0;
    double newmarkStep = 2.5e-4;
    bool newmarkEntry = false;
    ReductionSettings settings;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool more = i + 1 < argc;
        if (a == "--newmark-seconds" && more) newmarkSeconds = std::atof(argv[++i]);
        else if (a == "--newmark-step" && more) newmarkStep = std::atof(argv[++i]);
        else if (a == "--newmark-entry") newmarkEntry = true;
        else if (a == "--cache-dir" && more) cacheDir = argv[++i];
        else if (a == "--blocks" && more) settings.krylovBlocks = std::atoi(argv[++i]);
        else if (a == "--block-size" && more) settings.krylovBlockSize = std::atoi(argv[++i]);
        else if (a == "--cutoff" && more) settings.dynamicCutoffHz = std::atof(argv[++i]);
        else if (a == "--tolerance" && more) settings.deflationTolerance = std::atof(argv[++i]);
        else if (a == "--shifts" && more) {
            // Comma-separated frequencies (Hz); "none" for shift 0 only.
            settings.shiftFrequenciesHz.clear();
            const std::string list = argv[++i];
            size_t p0 = 0;
            while (list != "none" && p0 < list.size()) {
                const size_t p1 = list.find(',', p0);
                settings.shiftFrequenciesHz.push_back(std::atof(list.substr(p0, p1 - p0).c_str()));
                if (p1 == std::string::npos) break;
                p0 = p1 + 1;
            }
        } else if (a.rfind("--", 0) == 0) {
            std::fprintf(stderr, "bench_reduction: unknown option %s\n", a.c_str());
            return 2;
        } else trackFile = a;
    }
    // The cache folder is created (or refused) before minutes of reduction, not after.
    trackbed::prepareWritableFolder("--cache-dir", cacheDir);
    // 1. Full-order model with probes under the track centreline and the left rail.
    auto t0 = Clock::now();
    const TrackDescription track = readTrackDescription(trackFile);
    const double mid = 0.5 * track.modelLength;
    std::vector<ProbePoint> probes;
    for (double lateral : {0.0, 0.75})
        for (double depth : {0.3, 0.7, 1.5, 3.0})
            probes.push_back({depth, lateral, mid, lateral == 0.0 ? "centreline" : "left"});
    const FullModel full = buildFullModel(track, probes);
    const double buildSeconds = since(t0);
    std::printf("track %s: %d DOF, mesh + assembly %.1f s\n", trackFile.c_str(), full.dofCount,
                buildSeconds);

    // 2. Reduction.
    ReductionStatistics stats;
    const ReducedModel red = reduceModel(full, settings, &stats);
    std::printf("reduction: %s\n  factor %.1f s (%.2f GB), static solves %.1f s, Krylov %.1f s, "
                "Rayleigh-Ritz %.1f s, total %.1f s\n  shifted LDLt factors %.1f s (largest %.2f GB); "
                "%d coordinates, %d dynamic, highest dynamic %.0f Hz, highest %.0f Hz\n",
                red.method.c_str(), stats.factorSeconds, stats.factorBytes / 1e9,
                stats.staticSolveSeconds, stats.krylovSeconds, stats.rayleighRitzSeconds,
                stats.totalSeconds, stats.shiftFactorSeconds, stats.shiftFactorBytes / 1e9,
                red.size(), red.dynamicCount,
                red.dynamicCount > 0 ? std::sqrt(red.omegaSquared[red.dynamicCount - 1]) / (2 * M_PI) : 0.0,
                std::sqrt(red.omegaSquared[red.size() - 1]) / (2 * M_PI));

    // 3. Cache.
    const std::string path = reducedModelCachePath(cacheDir, red.hash);
    t0 = Clock::now();
    saveReducedModel(red, path);
    const double saveSeconds = since(t0);
    t0 = Clock::now();
    const auto loaded = loadReducedModel(path, red.hash);
    const double loadSeconds = since(t0);
    std::printf("cache %s: save %.3f s, load %.3f s (%s)\n", path.c_str(), saveSeconds,
                loadSeconds, loaded ? "ok" : "MISS");

    // 4. One derivative evaluation as the coupled force element does it: 64 wheel loads
    //    (32 axles, both rails) → generalized force of the dynamic coordinates, then
    //    q̈_d = g_d − D q̇_d − Λ_d q_d.
    const int nd = red.dynamicCount;
    Eigen::VectorXd q = Eigen::VectorXd::Random(nd), v = Eigen::VectorXd::Random(nd);
    Eigen::VectorXd g(nd), acc(nd);
    Eigen::RowVectorXd row(red.size());
    const int repeats = 200;
    t0 = Clock::now();
    for (int k = 0; k < repeats; ++k) {
        g.setZero();
        for (int w = 0; w < 32; ++w)
            for (int r = 0; r < 2; ++r) {
                const double x = red.railStart(r) +
                                 (red.railEnd(r) - red.railStart(r)) * (w + 0.37 * k / repeats) / 32.0;
                double a[4];
                const int n0 = red.railHermite(r, x, a);
                const auto& rail = red.rails[r];
                g -= 1.5e5 * (a[0] * rail.uzRows.row(n0).head(nd) + a[1] * rail.thetaYRows.row(n0).head(nd) +
                              a[2] * rail.uzRows.row(n0 + 1).head(nd) +
                              a[3] * rail.thetaYRows.row(n0 + 1).head(nd)).transpose();
            }
        acc = g - red.damping * v - red.omegaSquared.head(nd).cwiseProduct(q);
    }
    const double derivativeSeconds = since(t0) / repeats;
    std::printf("derivative evaluation, 64 wheel loads, %d dynamic coordinates: %.1f us\n", nd,
                derivativeSeconds * 1e6);

    // Explicit-step limits the dynamic coordinates set for the coupled run's RK3 (stability
    // interval on the imaginary axis √3, on the negative real axis 2.51; Hairer & Wanner,
    // Solving ODEs II, §IV.2): oscillation ω_max·h ≤ √3, the fastest damping rate ≤ 2.51.
    const double omegaMax = nd > 0 ? std::sqrt(red.omegaSquared[nd - 1]) : 0.0;
    const double dampingMax =
        nd > 0 ? Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(red.damping, Eigen::EigenvaluesOnly)
                     .eigenvalues()
                     .maxCoeff()
               : 0.0;
    const double rk3Step = std::min(std::sqrt(3.0) / omegaMax, 2.51 / dampingMax);
    std::printf("dynamic coordinates: highest %.0f Hz, largest damping rate %.0f 1/s, RK3 step "
                "limit from the track ~%.2g s\n",
                omegaMax / (2 * M_PI), dampingMax, rk3Step);

    // 5. Optional Newmark comparison.
    double ratio = 0, stressErr = 0, accErr = 0;
    if (newmarkSeconds > 0) {
        MovingAxleLoads loads;
        loads.axleOffsets = {0.0, -1.83, -4.03, -5.86};
        loads.wheelLoad = 1.5e5;
        loads.speed = 100.0 / 3.6;
        // Default: the bogie pair's centre passes mid-length at half the run (the loads start
        // on the rails, at full value, at t = 0). --newmark-entry: the pair enters at the
        // model's start face with the coupled run's 3 m load ramp, from an unloaded track.
        loads.leadPositionAtStart = mid - 0.5 * loads.speed * newmarkSeconds + 2.93;
        if (newmarkEntry) {
            loads.leadPositionAtStart = 0.0;
            loads.rampLength = 3.0;
        }
        NewmarkSettings ns;
        ns.timeStep = newmarkStep;
        ns.duration = newmarkSeconds;
        const ProbeHistories f = runFullOrderNewmark(full, loads, ns);
        const ProbeHistories r = runReducedNewmark(red, loads, ns);
        const Eigen::MatrixXd af = trackbed::lowPassZeroPhase(f.accelerationZ, ns.timeStep, 100.0);
        const Eigen::MatrixXd ar = trackbed::lowPassZeroPhase(r.accelerationZ, ns.timeStep, 100.0);
        for (Eigen::Index p = 0; p < f.stressZZ.cols(); ++p) {
            const double sf = f.stressZZ.col(p).cwiseAbs().maxCoeff();
            const double sr = r.stressZZ.col(p).cwiseAbs().maxCoeff();
            const double pf = af.col(p).cwiseAbs().maxCoeff(), pr = ar.col(p).cwiseAbs().maxCoeff();
            stressErr = std::max(stressErr, std::abs(sr - sf) / sf);
            accErr = std::max(accErr, std::abs(pr - pf) / pf);
            std::printf("  probe %-10s %.1f m: peak stress %+.2f %%, peak accel %+.1f %%\n",
                        probes[p].label.c_str(), probes[p].depth, 100 * (sr - sf) / sf,
                        100 * (pr - pf) / pf);
        }
        ratio = r.wallSeconds / f.wallSeconds;
        std::printf("Newmark %.2f s: full %.1f s, reduced %.3f s (ratio %.4f)\n", newmarkSeconds,
                    f.wallSeconds, r.wallSeconds, ratio);
    }
    std::printf("{\"bench\":\"reduction\",\"dof\":%d,\"build_full_s\":%.2f,\"reduced_dof\":%d,"
                "\"dynamic_dof\":%d,\"reduction_s\":%.2f,\"factor_GB\":%.3f,\"cache_save_s\":%.3f,"
                "\"cache_load_s\":%.3f,\"peak_rss_GiB\":%.2f,\"derivative_64_loads_us\":%.2f,"
                "\"newmark_s\":%.2f,\"newmark_wall_ratio\":%.5f,\"newmark_peak_stress_err\":%.4f,"
                "\"newmark_peak_accel_err\":%.4f,\"max_dynamic_hz\":%.1f,\"rk3_step_limit_s\":%.3g,"
                "\"krylov_vectors\":%d,\"static_vectors\":%d}\n",
                full.dofCount, buildSeconds, red.size(), nd, stats.totalSeconds,
                stats.factorBytes / 1e9, saveSeconds, loadSeconds, peakRssGiB(),
                derivativeSeconds * 1e6, newmarkSeconds, ratio, stressErr, accErr,
                omegaMax / (2 * M_PI), rk3Step, stats.krylovVectors, stats.staticVectors);
    return loaded ? 0 : 1;
}

int main(int argc, char** argv) {
    return trackbed::runEntryPoint("bench_reduction", [argc, argv] { return benchmark(argc, argv); });
}
