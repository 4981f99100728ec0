// Numerical faults in a sweep (label validation: coupled runs of a few seconds each). A case
// whose step the integrators cannot take is refused before it runs, naming the key and the
// limits; a case that fails during the run stops with what went wrong, when (t) and where (x
// or wheel). Either way the sweep runs the other cases, exits 1, and its summary.json marks
// the failed case with that message.
#include "../unit/track/track_text.h"
#include "robustness_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <string>
#include <vector>

using namespace trackbed::robustness;
using trackbed::track::testing::withValue;

namespace {

// Runs the tiny sweep with speeds 5 (quasi-static reference: no time integration, so it
// cannot diverge) and `fastSpeed`; returns the sweep summary.
nlohmann::json runTwoCaseSweep(const std::string& dir, const std::string& extra, Outcome& o) {
    o = runTrackbed(tinyRunArgs(dir + "/out", "--jobs 1 " + extra), dir + "/err.txt");
    const std::string text = readText(dir + "/out/summary.json");
    return text.empty() ? nlohmann::json() : nlohmann::json::parse(text);
}

// The failed case: status "failed", a message matching every pattern (what, when, where);
// the other case ran.
void expectOneFailedCaseWithItsMessage(const nlohmann::json& summary, const Outcome& o,
                                       const std::string& dir, const std::string& failedId,
                                       const std::vector<std::string>& patterns) {
    EXPECT_EQ(o.exitCode, 1) << o.err;
    ASSERT_TRUE(summary.contains("cases")) << o.err;
    ASSERT_EQ(summary["cases"].size(), 2u);
    for (const auto& c : summary["cases"]) {
        const std::string id = c["id"];
        if (id == failedId) {
            EXPECT_EQ(c["status"], "failed");
            const std::string message = c.value("error", "");
            for (const std::string& p : patterns)
                EXPECT_TRUE(std::regex_search(message, std::regex(p))) << p << " in: " << message;
            EXPECT_NE(o.err.find(message), std::string::npos) << "the message is printed too: " << o.err;
            EXPECT_FALSE(std::filesystem::exists(dir + "/out/" + id)) << "a failed case left a folder";
            EXPECT_FALSE(std::filesystem::exists(dir + "/out/" + id + ".partial"));
        } else {
            EXPECT_EQ(c["status"], "ok") << c.dump();
            EXPECT_TRUE(std::filesystem::exists(dir + "/out/" + id + "/summary.json"));
        }
    }
}

// When (a time) and where (a position or a wheel): what a fault during the run must say.
const std::vector<std::string> kWhenAndWhere = {"t = [0-9.e+-]+ s", "x = [0-9.e+-]+ m|wheel"};

} // namespace

// A time step 20 times the default (2.5e-4 s) is outside both integrators' stability region
// for the track model: the run loop refuses it before integrating (framework/run/
// integrator_stability.h), naming the key, the value and the largest steps each method
// takes. The run loop steps to every output time, so the step is at most the output
// interval: a 100 Hz output rate (10 ms between samples) lets the 5 ms step be asked for.
TEST(RunFaults, TooLargeTimeStepIsRefusedForThatCaseOnly) {
    const std::string dir = scratchDir("fault_time_step");
    Outcome o;
    const auto summary =
        runTwoCaseSweep(dir, "--set speeds=5,100 --set time_step=5e-3 --set output_rate_hz=100", o);
    expectOneFailedCaseWithItsMessage(summary, o, dir, "30t_100kmh_seed1",
                                      {"time_step = 0.005 s", "up to [0-9.e-]+ s with verlet",
                                       "[0-9.e-]+ s with rk3"});
}

// A fastener stiffness typed 1000 times too large (120e9 instead of 120e6 N/m). The quasi-
// static split keeps such a stiff track stable, so the typo cannot be left to divergence:
// either the reader refuses the implausible value (exit 2, naming the key) or the case fails
// with its message. Silently finishing with a 1000x stiffer track is the failure.
TEST(RunFaults, FastenerStiffnessTypoIsRefusedOrStopsThatCase) {
    const std::string dir = scratchDir("fault_fastener");
    const std::string track = dir + "/stiff-track.toml";
    writeText(track, withValue(readText(std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml"),
                               "fastener", "stiffness_vertical", "120e9"));
    Outcome o;
    const auto summary = runTwoCaseSweep(dir, "--set speeds=5,100 --set track='" + track + "'", o);
    if (o.exitCode == 2) {
        EXPECT_NE(o.err.find("fastener.stiffness_vertical"), std::string::npos) << o.err;
        return;
    }
    expectOneFailedCaseWithItsMessage(summary, o, dir, "30t_100kmh_seed1", kWhenAndWhere);
}

// Rails far rougher than any class (the largest Sato coefficient the scenario allows, FRA
// class 1) at the top speed: the wheels jump off the rails.
TEST(RunFaults, WheelLeavingTheRailStopsThatCaseOnly) {
    const std::string dir = scratchDir("fault_contact");
    Outcome o;
    const auto summary = runTwoCaseSweep(
        dir, "--set speeds=5,120 --set irregularity=true --set fra_class=1 --set sato_A=1e-5", o);
    expectOneFailedCaseWithItsMessage(summary, o, dir, "30t_120kmh_seed1", kWhenAndWhere);
}
