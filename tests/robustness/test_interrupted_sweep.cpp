// Interrupted sweeps and determinism (label validation: several tiny coupled sweeps).
// A sweep killed with SIGKILL at random moments and rerun: no case folder is ever partial,
// finished cases are not redone (their summary.json keeps its bytes and mtime), and the
// final summary.json equals that of an uninterrupted run. The same inputs give the same
// summary with --jobs 1 and --jobs 2.
#include "robustness_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <random>
#include <set>
#include <thread>

using namespace trackbed::robustness;
namespace fs = std::filesystem;

namespace {

const std::string kSweep = "--set speeds=5,50,100 --jobs 1";

// Case folders (not .partial, not the cache) and their summary.json text and mtime.
struct Finished {
    std::string summary;
    fs::file_time_type mtime;
};
// `ids`: the sweep's case ids (other folders are the report's tables/, plots/, cache/).
std::map<std::string, Finished> finishedCases(const std::string& out, const std::set<std::string>& ids) {
    std::map<std::string, Finished> cases;
    if (!fs::exists(out)) return cases;
    for (const auto& e : fs::directory_iterator(out)) {
        const std::string name = e.path().filename().string();
        if (!e.is_directory() || !ids.count(name)) continue;
        // Every case folder is complete: summary.json (written last) and both tables.
        EXPECT_TRUE(fs::exists(e.path() / "summary.json")) << name << " is partial";
        EXPECT_TRUE(fs::exists(e.path() / "histories.csv")) << name << " is partial";
        if (!fs::exists(e.path() / "summary.json")) continue;
        cases[name] = {readText((e.path() / "summary.json").string()),
                       fs::last_write_time(e.path() / "summary.json")};
    }
    return cases;
}

// The sweep summary without what may differ between equal runs: per-case wall time is
// already dropped by the sweep; nothing else should differ.
nlohmann::json sweepSummary(const std::string& out) {
    const std::string text = readText(out + "/summary.json");
    return text.empty() ? nlohmann::json() : nlohmann::json::parse(text);
}

// Starts `trackbed ARGS` in its own process group; returns its pid.
pid_t spawnTrackbed(const std::string& args, const std::string& errFile) {
    const pid_t pid = fork();
    if (pid == 0) {
        setpgid(0, 0);
        const std::string cmd = std::string("exec '") + TRACKBED_CLI + "' " + args + " > /dev/null 2> '" + errFile + "'";
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

} // namespace

TEST(InterruptedSweep, KilledAtRandomMomentsThenRerunEqualsAnUninterruptedRun) {
    const std::string dir = scratchDir("interrupted");
    // Reference: uninterrupted, timed (the kill moments are drawn inside its duration).
    const auto start = std::chrono::steady_clock::now();
    const Outcome ref = runTrackbed(tinyRunArgs(dir + "/reference", kSweep), dir + "/ref.err");
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(ref.exitCode, 0) << ref.err;
    const nlohmann::json expected = sweepSummary(dir + "/reference");
    ASSERT_EQ(expected["cases"].size(), 3u);
    std::set<std::string> ids;
    for (const auto& c : expected["cases"]) ids.insert(c["id"].get<std::string>());

    // Fixed seed: the kill moments are random but the test is repeatable.
    std::mt19937 rng(20240611u);
    // Early moments: a killed run must not get to finish (its speed varies with the load).
    std::uniform_real_distribution<double> moment(0.02 * wall, 0.4 * wall);
    bool interruptedMidSweep = false;
    const std::string out = dir + "/killed";
    std::map<std::string, Finished> before;
    for (int round = 0; round < 3; ++round) {
        const pid_t pid = spawnTrackbed(tinyRunArgs(out, kSweep), dir + "/killed.err");
        ASSERT_GT(pid, 0);
        std::this_thread::sleep_for(std::chrono::duration<double>(moment(rng)));
        kill(-pid, SIGKILL);
        int status = 0;
        waitpid(pid, &status, 0);
        const auto now = finishedCases(out, ids);
        // Cases finished in an earlier round were not redone.
        for (const auto& [id, f] : before) {
            ASSERT_TRUE(now.count(id)) << id << " disappeared";
            EXPECT_EQ(now.at(id).summary, f.summary) << id << " was redone";
            EXPECT_EQ(now.at(id).mtime, f.mtime) << id << " was rewritten";
        }
        interruptedMidSweep = interruptedMidSweep || now.size() < 3;
        before = now;
        std::printf("round %d: killed after %zu finished case(s)\n", round, now.size());
    }
    EXPECT_TRUE(interruptedMidSweep) << "no kill landed before the sweep finished: the test checked nothing";
    const Outcome last = runTrackbed(tinyRunArgs(out, kSweep), dir + "/last.err");
    ASSERT_EQ(last.exitCode, 0) << last.err;
    const auto after = finishedCases(out, ids);
    for (const auto& [id, f] : before) {
        EXPECT_EQ(after.at(id).mtime, f.mtime) << id << " was redone by the last run";
    }
    EXPECT_EQ(after.size(), 3u);
    EXPECT_EQ(sweepSummary(out), expected);
    for (const auto& e : fs::directory_iterator(out))
        EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
}

TEST(Determinism, SameInputsSameSummaryWithOneOrTwoJobs) {
    const std::string dir = scratchDir("determinism");
    // Irregularity on: the seed path (random phases) is part of what must repeat.
    const std::string sweep = "--set speeds=5,50,100 --set irregularity=true --set seeds=3";
    const Outcome a = runTrackbed(tinyRunArgs(dir + "/jobs1", sweep + " --jobs 1"), dir + "/a.err");
    const Outcome b = runTrackbed(tinyRunArgs(dir + "/jobs2", sweep + " --jobs 2"), dir + "/b.err");
    const Outcome c = runTrackbed(tinyRunArgs(dir + "/jobs1again", sweep + " --jobs 1"), dir + "/c.err");
    ASSERT_EQ(a.exitCode, 0) << a.err;
    ASSERT_EQ(b.exitCode, 0) << b.err;
    ASSERT_EQ(c.exitCode, 0) << c.err;
    const auto s1 = sweepSummary(dir + "/jobs1");
    EXPECT_EQ(s1["cases"].size(), 3u);
    EXPECT_EQ(sweepSummary(dir + "/jobs2"), s1);
    EXPECT_EQ(sweepSummary(dir + "/jobs1again"), s1);
    // The case tables too, byte for byte.
    for (const auto& entry : s1["cases"]) {
        const std::string id = entry["id"];
        EXPECT_EQ(readText(dir + "/jobs2/" + id + "/histories.csv"),
                  readText(dir + "/jobs1/" + id + "/histories.csv")) << id;
    }
}
