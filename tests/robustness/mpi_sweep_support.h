// Helpers of the distributed-sweep tests (test_mpi_sweep_summary.cpp,
// test_mpi_sweep_interrupted.cpp): a tiny sweep of the small test track (one 30 t wagon,
// smooth rails, 5 km/h and two irregularity seeds at each other speed: cases of 1–10 s) run
// with `mpirun --oversubscribe -n 3` and with --jobs 2, and the means to break an MPI job.
// The small track's reduced model comes from the results_sample fixture's cache (copied), so
// the runs do not build it.
#pragma once

#include "robustness_support.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>

namespace trackbed::robustness::mpi_sweep {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// The speeds of a sweep and two seeds at each (none at 5 km/h: its case is quasi-static).
inline std::string sweepOf(const std::string& speeds) {
    return "--set speeds=" + speeds + " --set irregularity=true --set seeds=2";
}

inline std::string cacheCopy(const std::string& dir) {
    const std::string cache = dir + "/cache";
    fs::create_directories(cache);
    if (fs::exists(RESULTS_SAMPLE_CACHE))
        fs::copy(RESULTS_SAMPLE_CACHE, cache, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    return cache;
}

inline std::string sweepArgs(const std::string& sweep, const std::string& out, const std::string& cache,
                             const std::string& extra = "") {
    return tinyRunArgs(out, sweep + " --cache '" + cache + "' " + extra);
}

// `mpirun --oversubscribe --bind-to none -n 3 trackbed ARGS` through the shell (stdout
// discarded). Unbound: on a machine with 3 cores or more Open MPI would bind each rank to one,
// OpenBLAS would run one thread per rank where the --jobs process runs one per core, and the
// results would differ at round-off (docs/cluster.md).
inline std::string mpirunCommand(const std::string& args, const std::string& errFile) {
    return std::string("exec '") + TRACKBED_MPIEXEC + "' --oversubscribe --bind-to none -n 3 '" + TRACKBED_CLI +
           "' " + args +
           " > /dev/null 2> '" + errFile + "'";
}

inline Outcome runMpi(const std::string& args, const std::string& errFile) {
    const int status = std::system(mpirunCommand(args, errFile).c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(errFile)};
}

inline pid_t spawnMpi(const std::string& args, const std::string& errFile) {
    const pid_t pid = fork();
    if (pid == 0) {
        setpgid(0, 0);
        const std::string cmd = mpirunCommand(args, errFile);
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

// The pid of the process mpirun (`launcher`) started as `rank`, found through /proc: its
// parent is the launcher and its environment holds OMPI_COMM_WORLD_RANK. 0 if none (yet).
inline pid_t rankPid(pid_t launcher, int rank) {
    const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string name = e.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::ifstream stat(e.path() / "stat");
        std::string statText((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
        const size_t close = statText.rfind(')');
        if (close == std::string::npos) continue;
        std::istringstream rest(statText.substr(close + 2));
        std::string state;
        pid_t parent = 0;
        rest >> state >> parent;
        if (parent != launcher) continue;
        const std::string env = readText((e.path() / "environ").string());
        size_t at = 0;
        while (at < env.size()) {
            const size_t end = env.find('\0', at);
            if (env.compare(at, (end == std::string::npos ? env.size() : end) - at, wanted) == 0)
                return static_cast<pid_t>(std::stoi(name));
            if (end == std::string::npos) break;
            at = end + 1;
        }
    }
    return 0;
}

inline std::set<std::string> caseIds(const std::string& summaryText) {
    std::set<std::string> ids;
    const std::string key = "\"id\": \"";
    for (size_t at = summaryText.find(key); at != std::string::npos; at = summaryText.find(key, at + 1)) {
        const size_t start = at + key.size();
        ids.insert(summaryText.substr(start, summaryText.find('"', start) - start));
    }
    return ids;
}

// Finished case folders (summary.json written, the folder renamed from .partial) and the
// modification time of their summary.json.
inline std::map<std::string, fs::file_time_type> finishedCases(const std::string& out, const std::set<std::string>& ids) {
    std::map<std::string, fs::file_time_type> cases;
    for (const auto& id : ids) {
        const fs::path summary = fs::path(out) / id / "summary.json";
        if (fs::exists(summary)) cases[id] = fs::last_write_time(summary);
    }
    return cases;
}

inline bool anyPartial(const std::string& out) {
    std::error_code ec;
    for (fs::directory_iterator it(out, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() > 8 && name.compare(name.size() - 8, 8, ".partial") == 0) return true;
    }
    return false;
}

/// The --jobs 2 reference in `dir`/jobs2 (with a copy of the model cache in `dir`/cache).
struct Reference {
    std::string sweep, dir, cache, summary;
    std::set<std::string> ids;
    /// The arguments of this sweep into `out`.
    std::string args(const std::string& out, const std::string& extra = "") const {
        return sweepArgs(sweep, out, cache, extra);
    }
};

inline Reference runReference(const std::string& name, const std::string& sweep) {
    Reference ref;
    ref.sweep = sweep;
    ref.dir = scratchDir(name);
    ref.cache = cacheCopy(ref.dir);
    const Outcome r = runTrackbed(ref.args(ref.dir + "/jobs2", "--jobs 2"), ref.dir + "/jobs2.err");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    ref.summary = readText(ref.dir + "/jobs2/summary.json");
    ref.ids = caseIds(ref.summary);
    return ref;
}

/// The sweep in `out` is what --jobs 2 wrote: summary.json, report.md and every case's
/// histories.csv byte for byte, and no folder left partial.
inline void expectSameAsJobs2(const Reference& ref, const std::string& out) {
    EXPECT_EQ(readText(out + "/summary.json"), ref.summary);
    EXPECT_EQ(readText(out + "/report.md"), readText(ref.dir + "/jobs2/report.md"));
    for (const auto& id : ref.ids) {
        EXPECT_EQ(readText(out + "/" + id + "/histories.csv"), readText(ref.dir + "/jobs2/" + id + "/histories.csv"))
            << id;
    }
    EXPECT_FALSE(anyPartial(out));
}

} // namespace trackbed::robustness::mpi_sweep
