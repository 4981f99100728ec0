// Bad track descriptions through the command line: `trackbed describe track` and
// `trackbed static` refuse each with one message naming the file and key, and exit code 2.
#include "track_text.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace trackbed::track::testing;

namespace {
struct Outcome {
    int exitCode;
    std::string stderrText;
};

Outcome runCli(const std::string& args, const std::string& tag) {
    const std::string dir = std::string(TRACKBED_BINARY_DIR) + "/tests/unit/track";
    const std::string err = dir + "/cli_" + tag + ".err";
    const std::string cmd = std::string("'") + TRACKBED_CLI + "' " + args + " > /dev/null 2> '" + err + "'";
    const int status = std::system(cmd.c_str());
    std::ifstream in(err);
    std::ostringstream s;
    s << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
}

std::string writeTrack(const std::string& text, const std::string& tag) {
    const std::string path = std::string(TRACKBED_BINARY_DIR) + "/tests/unit/track/bad_" + tag + ".toml";
    std::ofstream(path) << text;
    return path;
}
} // namespace

TEST(TrackCli, BadDescriptionsExitWithCode2AndAMessage) {
    const std::string good = heavyHaulText();
    struct Case {
        const char* tag;
        std::string text;
        const char* key;
    };
    const Case cases[] = {
        {"negative_thickness", withValue(good, "layers.ballast", "thickness", "-0.35"), "layers.ballast.thickness"},
        {"crossing_slopes", withValue(good, "layers.bedding_surface", "top_width", "4.0"), "layers.bedding_surface.top_width"},
        {"zero_modulus", withValue(good, "foundation", "youngs_modulus", "0"), "foundation.youngs_modulus"},
        {"poisson_half", withValue(good, "sleeper", "poisson_ratio", "0.5"), "sleeper.poisson_ratio"},
        {"mesh_too_coarse", withValue(good, "mesh", "size_under_track", "0.4"), "mesh.size_under_track"},
        {"typo", withRenamedKey(good, "mesh", "growth", "grow"), "mesh.grow"},
    };
    for (const Case& c : cases) {
        const std::string path = writeTrack(c.text, c.tag);
        const Outcome o = runCli("describe track '" + path + "'", c.tag);
        EXPECT_EQ(o.exitCode, 2) << c.tag << ": " << o.stderrText;
        EXPECT_NE(o.stderrText.find(path), std::string::npos) << o.stderrText;
        EXPECT_NE(o.stderrText.find(c.key), std::string::npos) << o.stderrText;
    }
}

TEST(TrackCli, BadWheelLoadExitsWithCode2) {
    const std::string path = std::string(TRACKBED_SOURCE_DIR) + "/tracks/heavy-haul.toml";
    const Outcome o = runCli("static '" + path + "' --wheel-load 20.1-147", "wheel_load");
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_NE(o.stderrText.find("--wheel-load"), std::string::npos) << o.stderrText;
    const Outcome off = runCli("static '" + path + "' --wheel-load 99:147", "wheel_load_off");
    EXPECT_EQ(off.exitCode, 2);
    EXPECT_NE(off.stderrText.find("[0, 40.2]"), std::string::npos) << off.stderrText;
}
