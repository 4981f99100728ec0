// Output and cache folders are checked when a program starts (common/writable_folder.h): every
// program that writes is given a folder it cannot write and must refuse it at once, with exit
// code 2, one message naming the option, the path and what is wrong, and nothing written.
//
// "At once" is asserted two ways: `trackbed run` must not have printed "preparing track
// model" (the line before the model build), and every command runs under `timeout`, so a
// program that went on to build a track model is stopped and fails the test instead of
// holding it for minutes. The unwritable folder is a path under a regular file: that fails
// for root too (the tests run as root, whom permission bits do not stop), so the read-only
// directory case runs only for other users.
#include "robustness_support.h"

#include "common/input_error.h"
#include "common/writable_folder.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

using namespace trackbed;
using namespace trackbed::robustness;

namespace {

// Long enough for a refusal on a loaded machine (milliseconds when idle), far shorter than a
// track model build (seconds for the test track, minutes for the default one).
constexpr int kTimeoutSeconds = 60;

struct CommandResult {
    int exitCode = -1;
    std::string output; ///< stdout and stderr
};

// Runs `commandLine` (a program and its arguments, shell-quoted) under `timeout`.
CommandResult runCommand(const std::string& commandLine, const std::string& outputFile) {
    const std::string cmd = "timeout -k 5 " + std::to_string(kTimeoutSeconds) + " " + commandLine + " > '" +
                            outputFile + "' 2>&1";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(outputFile)};
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string relativeName(const std::string& dir, const std::string& path) {
    return std::filesystem::relative(path, dir).string();
}

const std::string kSmallTrack = std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml";

// One refused command: what to run and which option the message must name.
struct Refusal {
    std::string tag;
    std::string commandLine;
    std::string option;
    std::string path;    ///< the value the message must quote
    std::string problem; ///< what is wrong, as the message says it
};

// Runs each refusal in `dir`, checks exit 2, the one-line message, that no model was built,
// and that nothing was written: afterwards `dir` holds what it held before plus the logs, and
// `file` (the regular file the unwritable paths lie under) is unchanged.
void expectRefused(const std::vector<Refusal>& refusals, const std::string& dir, const std::string& file) {
    const std::string fileText = readText(file);
    std::vector<std::string> expectedTree = listTree(dir);
    for (const Refusal& r : refusals) {
        const std::string log = dir + "/" + r.tag + ".log";
        const CommandResult run = runCommand(r.commandLine, log);
        expectedTree.push_back(relativeName(dir, log));
        EXPECT_EQ(run.exitCode, 2) << r.tag << ": " << run.output;
        EXPECT_NE(run.output.find(r.option), std::string::npos) << r.tag << ": no '" << r.option << "' in: " << run.output;
        EXPECT_NE(run.output.find("\"" + r.path + "\""), std::string::npos) << r.tag << ": path not quoted in: " << run.output;
        EXPECT_NE(run.output.find(r.problem), std::string::npos) << r.tag << ": no '" << r.problem << "' in: " << run.output;
        EXPECT_EQ(run.output.find("preparing track model"), std::string::npos) << r.tag << ": built a model first";
        EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << r.tag << ": not one line: " << run.output;
        std::sort(expectedTree.begin(), expectedTree.end());
        EXPECT_EQ(listTree(dir), expectedTree) << r.tag << ": something was written";
        EXPECT_EQ(readText(file), fileText) << r.tag << ": the regular file was changed";
    }
}

} // namespace

// --- the check itself --------------------------------------------------------------------

TEST(WritableFolder, CreatesMissingFoldersOrChecksWithoutATrace) {
    const std::string dir = scratchDir("folder_check");
    prepareWritableFolder("--out", dir + "/a/b/c", FolderCreation::Later);
    EXPECT_EQ(listTree(dir), std::vector<std::string>{}) << "a check left folders behind";
    prepareWritableFolder("--out", dir + "/a/b/c");
    EXPECT_EQ(listTree(dir), (std::vector<std::string>{"a/", "a/b/", "a/b/c/"})) << "no probe file may stay";
    prepareFolderForFile("--out", dir + "/d/file.csv");
    EXPECT_EQ(listTree(dir + "/d"), std::vector<std::string>{});
    prepareFolderForFile("--out", "bare-name.csv", FolderCreation::Later); // the current folder
}

TEST(WritableFolder, RefusesAPathUnderAFileAFileAndADirectoryAsFile) {
    const std::string dir = scratchDir("folder_refusals");
    const std::string file = dir + "/plain-file";
    writeText(file, "x\n");
    const auto expectRefusal = [](const std::function<void()>& check, const std::vector<std::string>& fragments) {
        try {
            check();
            ADD_FAILURE() << "accepted";
        } catch (const InputError& e) {
            for (const auto& f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
        }
    };
    expectRefusal([&] { prepareWritableFolder("--cache", file + "/cache/x"); },
                  {"command line", "--cache", "\"" + file + "/cache/x\"", "cannot be created", file + " is a file"});
    expectRefusal([&] { prepareWritableFolder("--out", file); }, {"--out", "not a directory"});
    expectRefusal([&] { prepareFolderForFile("--out", file + "/x.csv"); }, {"--out", "its folder", "not a directory"});
    expectRefusal([&] { prepareFolderForFile("--out", file + "/sub/x.csv"); }, {"--out", "its folder", "cannot be created"});
    expectRefusal([&] { prepareFolderForFile("--out", dir); }, {"--out", "a directory", "expected a file name"});
    expectRefusal([&] { prepareWritableFolder("--out", ""); }, {"--out", "an empty path"});
    EXPECT_EQ(listTree(dir), std::vector<std::string>{"plain-file"});
}

TEST(WritableFolder, RefusesAReadOnlyDirectoryWhenPermissionsApply) {
    if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories; the path-under-a-file cases cover root";
    const std::string dir = scratchDir("folder_read_only");
    ASSERT_EQ(::chmod(dir.c_str(), 0555), 0);
    try {
        prepareWritableFolder("--out", dir + "/out");
        ADD_FAILURE() << "a folder in a read-only directory was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot be created"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
    }
    try {
        prepareWritableFolder("--out", dir);
        ADD_FAILURE() << "a read-only directory was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not writable"), std::string::npos) << e.what();
    }
    ::chmod(dir.c_str(), 0755);
}

// --- every program that writes -------------------------------------------------------------

TEST(WritableFolderPrograms, TrackbedRefusesEveryUnwritableOutputAndCacheFolder) {
    const std::string dir = scratchDir("folder_programs");
    const std::string file = dir + "/plain-file";
    writeText(file, "not a folder\n");
    const std::string cli = quoted(TRACKBED_CLI);
    const std::string under = file + "/sub";
    const std::string okOut = dir + "/never-created";
    const std::string outWithFile = dir + "/earlier-out";
    std::filesystem::create_directories(outWithFile);
    writeText(outWithFile + "/cache", "a file where the cache folder would be\n");
    const std::string run = cli + " run heavy-haul-study --set cars=1 --set axle_loads=30 --set speeds=50"
                                  " --set irregularity=false --set track=" + quoted(kSmallTrack);
    const std::vector<Refusal> refusals = {
        {"run_out", run + " --out " + quoted(under), "--out", under, "cannot be created"},
        {"run_out_is_file", run + " --out " + quoted(file), "--out", file, "not a directory"},
        {"run_cache", run + " --out " + quoted(okOut) + " --cache " + quoted(under), "--cache", under,
         "cannot be created"},
        // Without --cache the cache is OUT/cache: a file in its place is refused as well.
        {"run_default_cache_is_file", run + " --out " + quoted(outWithFile), "--cache", outWithFile + "/cache",
         "not a directory"},
        {"export", cli + " export " + quoted(kSmallTrack) + " --format vtk --out " + quoted(under + "/m.vtu"), "--out",
         under + "/m.vtu", "cannot be created"},
        {"export_inp", cli + " export " + quoted(kSmallTrack) + " --format inp --out " + quoted(under + "/m.inp"),
         "--out", under + "/m.inp", "cannot be created"},
        {"irregularity", cli + " irregularity --class 6 --length 100 --dx 0.1 --seed 1 --out " + quoted(under + "/i.csv"),
         "--out", under + "/i.csv", "cannot be created"},
        {"describe_reduce", cli + " describe track " + quoted(kSmallTrack) + " --reduce --cache " + quoted(under),
         "--cache", under, "cannot be created"},
    };
    expectRefused(refusals, dir, file);
}

#ifdef TRACKBED_BENCH_COUPLED
// `trackbed bench …` runs the coupled-run benchmark program (bench/coupled/), which is built
// only with the benchmarks.
TEST(WritableFolderPrograms, TrackbedBenchRefusesEveryUnwritableOutputAndCacheFolder) {
    const std::string dir = scratchDir("folder_programs_bench");
    const std::string file = dir + "/plain-file";
    writeText(file, "not a folder\n");
    const std::string cli = quoted(TRACKBED_CLI);
    const std::string under = file + "/sub";
    const std::string okOut = dir + "/never-created";
    const std::vector<Refusal> refusals = {
        {"bench_coupled", cli + " bench coupled --cars 1 --smooth --track " + quoted(kSmallTrack) + " --cache " +
                              quoted(under), "--cache", under, "cannot be created"},
        {"bench_coupled_tmpdir", "env TMPDIR=" + quoted(under) + " " + cli + " bench coupled --cars 1 --smooth" +
                                     " --track " + quoted(kSmallTrack) + " --cache " + quoted(okOut),
         "environment: TMPDIR", under, "cannot be created"},
        {"bench_study_cache", cli + " bench study --set preset=quick --set cars=1 --set track=" + quoted(kSmallTrack) +
                                  " --cache " + quoted(under), "--cache", under, "cannot be created"},
        {"bench_study_out", cli + " bench study --set preset=quick --set cars=1 --set track=" + quoted(kSmallTrack) +
                                " --cache " + quoted(okOut) + " --out " + quoted(under), "--out", under,
         "cannot be created"},
        {"bench_scaling", cli + " bench scaling --cars 1 --length-factors 1 --track " + quoted(kSmallTrack) +
                              " --cache " + quoted(under), "--cache", under, "cannot be created"},
    };
    expectRefused(refusals, dir, file);
}
#endif

#ifdef TRACKBED_BENCH_REDUCTION
// The benchmark that once built for minutes and then died of an uncaught exception.
TEST(WritableFolderPrograms, BenchReductionRefusesItsCacheFolderAtOnce) {
    const std::string dir = scratchDir("folder_bench_reduction");
    const std::string file = dir + "/plain-file";
    writeText(file, "not a folder\n");
    const std::string under = file + "/cache";
    expectRefused({{"bench_reduction", quoted(TRACKBED_BENCH_REDUCTION) + " " + quoted(kSmallTrack) +
                                           " --cache-dir " + quoted(under), "--cache-dir", under, "cannot be created"}},
                  dir, file);
}

// No program ends by an uncaught exception: a missing input file is bad input (exit 2, one
// message), where the vehicle benchmark used to abort (signal 6).
TEST(WritableFolderPrograms, BenchProgramsEndBadInputWithExitCode2) {
    const std::string dir = scratchDir("bench_bad_input");
    const std::vector<std::pair<std::string, std::string>> programs = {
        {"bench_reduction", TRACKBED_BENCH_REDUCTION},
        {"bench_track_model", TRACKBED_BENCH_TRACK_MODEL},
        {"bench_vehicles", TRACKBED_BENCH_VEHICLES},
    };
    for (const auto& [name, program] : programs) {
        const CommandResult run = runCommand(quoted(program) + " /nonexistent/input-file", dir + "/" + name + ".log");
        EXPECT_EQ(run.exitCode, 2) << name << ": " << run.output;
        EXPECT_NE(run.output.find(name + ": "), std::string::npos) << name << ": " << run.output;
        EXPECT_NE(run.output.find("/nonexistent/input-file"), std::string::npos) << name << ": " << run.output;
    }
}
#endif

