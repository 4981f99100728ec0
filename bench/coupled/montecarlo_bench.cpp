// trackbed bench montecarlo: a Monte Carlo sweep of heavy-haul-study (axle loads × speeds ×
// irregularity seeds) run twice on the same cases with the same `trackbed` command line —
// once as one process with --jobs R, once as `mpirun -n R` (one case at a time per rank) —
// into fresh folders. Prints each run's wall time, cases per hour and per hour per core, the
// MPI efficiency (wall with --jobs R / wall with R ranks), whether the two sweep summaries
// are byte-identical, each run's peak memory per process, and the wall time of the full
// Monte Carlo (every axle load and speed of the study × --full-seeds seeds) extrapolated
// from the sample; then one JSON line. With --repeat N each side runs N times, in
// alternating order, and the figures are medians.
//
// The default sample is one axle load (30 t) at every speed of the study with one seed: it
// finishes in minutes on 2 cores and holds the study's mix of case lengths (a case's wall
// time depends on its speed far more than on its axle load or seed). The extrapolation
// scales the --jobs R wall by the ratio of dynamic cases (the 5 km/h static references,
// under a second each, are not counted) and assumes that case times do not depend on the
// axle load or the seed; it is an estimate, printed as one.
#include "bench/coupled/bench_support.h"

#include "common/input_error.h"
#include "common/writable_folder.h"
#include "framework/api/scenario.h"
#include "framework/plugin/plugin_host.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace trackbed::bench {

namespace {

struct MonteCarloOptions {
    std::string axleLoads = "30";
    std::string speeds; ///< empty: the study's own
    int seeds = 1;
    int fullSeeds = 20;
    int ranks = 2;
    int repeat = 1;
    std::string cache = "bench-cache";
    std::string out;
    std::string mpiexec =
#ifdef TRACKBED_MPIEXEC
        TRACKBED_MPIEXEC;
#else
        "mpirun";
#endif
    // Open MPI binds each rank to a core when there are no more ranks than cores; OpenBLAS
    // (CHOLMOD's solves) then runs one thread per rank where the --jobs process runs one per
    // core, and sums in another order: results differ at round-off (docs/cluster.md).
    // Unbound, the ranks see the cores the --jobs process sees and write the same bytes.
    std::string mpiArgs = "--bind-to none";
    std::vector<std::string> sets;
};

/// One command run to its end: wall time, exit code, and the peak resident set of the
/// largest process it started (getrusage RUSAGE_CHILDREN of a child that runs it alone, so
/// each run is measured apart).
struct Measured {
    double wallSeconds = 0;
    int exitCode = -1;
    double peakRssGiB = 0;
};

Measured runMeasured(const std::string& command) {
    int pipeEnds[2];
    if (pipe(pipeEnds) != 0) throw std::runtime_error("montecarlo: pipe failed");
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t child = fork();
    if (child < 0) throw std::runtime_error("montecarlo: fork failed");
    if (child == 0) {
        close(pipeEnds[0]);
        const int status = std::system(command.c_str());
        struct rusage u {};
        getrusage(RUSAGE_CHILDREN, &u);
        const long values[2] = {WIFEXITED(status) ? WEXITSTATUS(status) : -1, u.ru_maxrss};
        if (write(pipeEnds[1], values, sizeof values) != sizeof values) _exit(1);
        _exit(0);
    }
    close(pipeEnds[1]);
    long values[2] = {-1, 0};
    const ssize_t got = read(pipeEnds[0], values, sizeof values);
    close(pipeEnds[0]);
    waitpid(child, nullptr, 0);
    Measured m;
    m.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (got == static_cast<ssize_t>(sizeof values)) {
        m.exitCode = static_cast<int>(values[0]);
        m.peakRssGiB = values[1] / (1024.0 * 1024.0); // ru_maxrss: KiB on Linux
    }
    return m;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// `trackbed` beside this program (both are built into BUILD/bin and installed together).
std::string trackbedProgram() {
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    if (error) throw std::runtime_error("montecarlo: cannot locate the running program (/proc/self/exe)");
    const fs::path program = self.parent_path() / "trackbed";
    if (!fs::exists(program)) throw std::runtime_error("montecarlo: " + program.string() + " is missing");
    return program.string();
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

/// The number of dynamic (seeded) and static cases the scenario makes from `sets`.
struct CaseCount {
    size_t dynamic = 0, quasiStatic = 0;
    size_t all() const { return dynamic + quasiStatic; }
};

CaseCount countCases(Registry& registry, const std::vector<std::pair<std::string, std::string>>& sets) {
    std::unique_ptr<Scenario> study = registry.makeScenario(kStudyScenario);
    ParameterSet params(study->parameters());
    for (const auto& [key, value] : sets) params.set(key, value, "bench montecarlo");
    CaseCount n;
    for (const CaseSpec& c : study->cases(params)) (c.quasiStatic ? n.quasiStatic : n.dynamic) += 1;
    return n;
}

void runMonteCarlo(const MonteCarloOptions& o) {
    prepareWritableFolder("--cache", o.cache, FolderCreation::Later);
    const fs::path out = o.out.empty() ? fs::path(scratchFolder("trackbed-bench-montecarlo")) : fs::path(o.out);
    prepareWritableFolder("--out", out.string(), FolderCreation::Later);
    PluginHost& host = PluginHost::instance();
    host.loadAll();
    Registry& registry = host.registry();

    std::vector<std::pair<std::string, std::string>> sample = {{"axle_loads", o.axleLoads},
                                                               {"seeds", std::to_string(o.seeds)}};
    if (!o.speeds.empty()) sample.emplace_back("speeds", o.speeds);
    for (const auto& kv : o.sets) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(InputLocation{"command line", 0, "--set"}, "\"" + kv + "\"", "key=value");
        sample.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    }
    const CaseCount sampleCount = countCases(registry, sample); // checks every value (InputError)
    std::vector<std::pair<std::string, std::string>> full = {{"seeds", std::to_string(o.fullSeeds)}};
    for (const auto& kv : sample)
        if (kv.first != "axle_loads" && kv.first != "speeds" && kv.first != "seeds") full.push_back(kv);
    const CaseCount fullCount = countCases(registry, full);
    full.front().second = "1";
    const size_t studyCases = countCases(registry, full).all(); // the study's loads × speeds
    if (sampleCount.dynamic == 0)
        throw InputError(InputLocation{"command line", 0, "--speeds"}, o.speeds,
                         "at least one speed above the static reference");

    std::string sets;
    for (const auto& [key, value] : sample) sets += " --set " + quoted(key + "=" + value);
    const std::string trackbed = trackbedProgram();
    const std::string cacheArg = " --cache " + quoted(o.cache);
    fs::remove_all(out);
    fs::create_directories(out);
    auto runCommand = [&](const std::string& prefix, const std::string& name, const std::string& extra) {
        return prefix + quoted(trackbed) + " run " + kStudyScenario + " --quiet" + sets + cacheArg + " --out " +
               quoted((out / name).string()) + extra + " > /dev/null 2> " + quoted((out / (name + ".err")).string());
    };

    // 1. The reduced model, built or loaded once, apart from the timed sweeps: the sample's
    //    static reference alone (under a second once the model is there).
    std::string prepareSets;
    for (const auto& [key, value] : sample)
        if (key != "speeds" && key != "seeds") prepareSets += " --set " + quoted(key + "=" + value);
    const Measured prepare =
        runMeasured(quoted(trackbed) + " run " + kStudyScenario + " --quiet --set speeds=5" + prepareSets + cacheArg +
                    " --out " + quoted((out / "prepare").string()) + " 2> " + quoted((out / "prepare.err").string()));
    if (prepare.exitCode != 0)
        throw std::runtime_error("montecarlo: preparing the model failed: " + readText(out / "prepare.err"));

    // 2. The same cases as one process with --jobs R, and as R ranks of one case each.
    //    With --repeat N the pair runs N times, in alternating order (--jobs first, then MPI
    //    first, …) so that a change of the machine's load does not favour one side; each run
    //    writes a fresh folder and the medians are reported.
    const std::string jobsName = "jobs" + std::to_string(o.ranks);
    const std::string mpiName = "mpi" + std::to_string(o.ranks);
    std::vector<double> jobsWalls, mpiWalls, efficiencies;
    Measured jobs, mpi;
    bool sameSummary = true;
    for (int round = 0; round < o.repeat; ++round) {
        auto runJobs = [&] {
            fs::remove_all(out / jobsName);
            jobs = runMeasured(runCommand("", jobsName, " --jobs " + std::to_string(o.ranks)));
            if (jobs.exitCode != 0)
                throw std::runtime_error("montecarlo: the --jobs run failed: " + readText(out / (jobsName + ".err")));
        };
        auto runMpi = [&] {
            fs::remove_all(out / mpiName);
            mpi = runMeasured(
                runCommand(quoted(o.mpiexec) + " -n " + std::to_string(o.ranks) + " " + o.mpiArgs + " ", mpiName, ""));
            if (mpi.exitCode != 0)
                throw std::runtime_error("montecarlo: the MPI run failed (exit " + std::to_string(mpi.exitCode) +
                                         "): " + readText(out / (mpiName + ".err")));
        };
        if (round % 2 == 0) {
            runJobs();
            runMpi();
        } else {
            runMpi();
            runJobs();
        }
        sameSummary = sameSummary &&
                      readText(out / jobsName / "summary.json") == readText(out / mpiName / "summary.json");
        jobsWalls.push_back(jobs.wallSeconds);
        mpiWalls.push_back(mpi.wallSeconds);
        efficiencies.push_back(jobs.wallSeconds / mpi.wallSeconds);
        std::printf("  round %d: --jobs %d %.1f s, %d ranks %.1f s, efficiency %.3f\n", round + 1, o.ranks,
                    jobs.wallSeconds, o.ranks, mpi.wallSeconds, efficiencies.back());
    }
    jobs.wallSeconds = median(jobsWalls);
    mpi.wallSeconds = median(mpiWalls);

    // 3. Figures.
    const double cores = o.ranks;
    const double jobsPerHour = sampleCount.all() / jobs.wallSeconds * 3600;
    const double mpiPerHour = sampleCount.all() / mpi.wallSeconds * 3600;
    const double efficiency = median(efficiencies);
    const double fullEstimate = jobs.wallSeconds * double(fullCount.dynamic) / double(sampleCount.dynamic);
    std::printf("montecarlo: %zu cases (%zu dynamic: axle loads %s, %d seed(s)), model prepared in %.1f s\n",
                sampleCount.all(), sampleCount.dynamic, o.axleLoads.c_str(), o.seeds, prepare.wallSeconds);
    std::printf("  medians of %d round(s):\n", o.repeat);
    std::printf("  --jobs %d:   %7.1f s wall, %6.0f cases/h (%5.0f per core), peak RSS %.2f GiB\n", o.ranks,
                jobs.wallSeconds, jobsPerHour, jobsPerHour / cores, jobs.peakRssGiB);
    std::printf("  mpirun -n %d: %7.1f s wall, %6.0f cases/h (%5.0f per core), peak RSS %.2f GiB per rank\n",
                o.ranks, mpi.wallSeconds, mpiPerHour, mpiPerHour / cores, mpi.peakRssGiB);
    std::printf("  MPI efficiency (wall --jobs %d / wall %d ranks, median of %d): %.3f; sweep summaries %s\n",
                o.ranks, o.ranks, o.repeat, efficiency, sameSummary ? "byte-identical" : "DIFFER");
    std::printf("  full Monte Carlo: %zu cases (%zu dynamic, %d seeds; %zu x %d = %zu nominal, the static "
                "references unseeded): about %.0f s (%.1f h) with --jobs %d, extrapolated from this sample's "
                "wall by the ratio of dynamic cases\n",
                fullCount.all(), fullCount.dynamic, o.fullSeeds, studyCases, o.fullSeeds, studyCases * o.fullSeeds,
                fullEstimate, fullEstimate / 3600, o.ranks);

    nlohmann::json j;
    j["benchmark"] = "montecarlo";
    j["cases"] = sampleCount.all();
    j["dynamic_cases"] = sampleCount.dynamic;
    j["axle_loads"] = o.axleLoads;
    j["seeds"] = o.seeds;
    j["ranks"] = o.ranks;
    j["repeat"] = o.repeat;
    j["jobs_walls_s"] = jobsWalls;
    j["mpi_walls_s"] = mpiWalls;
    j["model_prepare_s"] = prepare.wallSeconds;
    j["jobs_wall_s"] = jobs.wallSeconds;
    j["mpi_wall_s"] = mpi.wallSeconds;
    j["jobs_cases_per_hour"] = jobsPerHour;
    j["mpi_cases_per_hour"] = mpiPerHour;
    j["cases_per_hour_per_core"] = jobsPerHour / cores;
    j["mpi_efficiency"] = efficiency;
    j["same_summary"] = sameSummary;
    j["jobs_peak_rss_GiB"] = jobs.peakRssGiB;
    j["mpi_peak_rss_per_rank_GiB"] = mpi.peakRssGiB;
    j["full_cases"] = fullCount.all();
    j["full_dynamic_cases"] = fullCount.dynamic;
    j["full_seeds"] = o.fullSeeds;
    j["full_estimate_s"] = fullEstimate;
    std::printf("%s\n", j.dump().c_str());
    if (!sameSummary) throw std::runtime_error("the --jobs and MPI sweep summaries differ: see " + out.string());
}

} // namespace

void addMonteCarloBench(CLI::App& bench) {
    auto o = std::make_shared<MonteCarloOptions>();
    CLI::App* mc = bench.add_subcommand(
        "montecarlo", "A Monte Carlo sweep with --jobs R and with mpirun -n R: wall, cases/h, MPI efficiency, "
                      "the full 20-seed study extrapolated");
    mc->add_option("--axle-loads", o->axleLoads, "axle loads (t) of the sample, comma-separated (default 30)");
    mc->add_option("--speeds", o->speeds, "speeds (km/h) of the sample (default: the study's)");
    mc->add_option("--seeds", o->seeds, "irregularity seeds per dynamic case (default 1)")->check(CLI::Range(1, 1000));
    mc->add_option("--full-seeds", o->fullSeeds, "seeds of the full Monte Carlo extrapolated to (default 20)")
        ->check(CLI::Range(1, 1000));
    mc->add_option("--ranks", o->ranks, "MPI ranks, and --jobs of the single-process run (default 2)")
        ->check(CLI::Range(1, 256));
    mc->add_option("--repeat", o->repeat, "runs of each side, alternating which goes first; medians (default 1)")
        ->check(CLI::Range(1, 100));
    mc->add_option("--cache", o->cache, "reduced-model cache folder");
    mc->add_option("--out", o->out, "output folder (default: a fresh temporary folder)");
    mc->add_option("--mpiexec", o->mpiexec, "the MPI launcher (default: the one CMake found)");
    mc->add_option("--mpi-args", o->mpiArgs,
                   "launcher arguments (default --bind-to none; as root add --allow-run-as-root)");
    mc->add_option("--set", o->sets, "another scenario parameter key=value for both runs (repeatable)");
    mc->callback([o] { runMonteCarlo(*o); });
}

} // namespace trackbed::bench
