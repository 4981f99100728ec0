// Helpers of the robustness tests: run the trackbed command, read files, list folders.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace trackbed::robustness {

struct Outcome {
    int exitCode = -1;
    std::string err; ///< what the command wrote to stderr
};

/// A scratch folder for one test, emptied first: <build>/tests/robustness/<name>.
inline std::string scratchDir(const std::string& name) {
    const std::string dir = std::string(TRACKBED_BINARY_DIR) + "/tests/robustness/scratch/" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

/// Runs `trackbed ARGS` (stdout discarded, stderr kept) and returns its exit code.
inline Outcome runTrackbed(const std::string& args, const std::string& errFile) {
    const std::string cmd = std::string("'") + TRACKBED_CLI + "' " + args + " > /dev/null 2> '" + errFile + "'";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(errFile)};
}

/// Every path under `dir` (relative, sorted), folders with a trailing '/'.
inline std::vector<std::string> listTree(const std::string& dir) {
    std::vector<std::string> out;
    if (!std::filesystem::exists(dir)) return out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
        std::string rel = std::filesystem::relative(e.path(), dir).string();
        if (e.is_directory()) rel += "/";
        out.push_back(rel);
    }
    std::sort(out.begin(), out.end());
    return out;
}

/// The arguments of the tiny coupled run of the robustness tests (one car, 30 t, coarse
/// 12 m track, smooth rails): about 20 s for two speeds on one core.
inline std::string tinyRunArgs(const std::string& out, const std::string& extra = "") {
    return "run heavy-haul-study --quiet --set cars=1 --set axle_loads=30 --set irregularity=false"
           " --set track='" + std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml'"
           " --out '" + out + "' " + extra;
}

} // namespace trackbed::robustness
