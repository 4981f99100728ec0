// `trackbed modes FILE --count N [--json]`: the N lowest natural frequencies of the
// full-order track–subgrade model (undamped, fixed base), by shift-invert Lanczos with a
// CHOLMOD factor (track/eigen_solver.h).
#include "framework/cli/commands.h"

#include "common/input_error.h"
#include "track/assembly.h"
#include "track/eigen_solver.h"
#include "track/track_description.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace trackbed::cli {

namespace {

void runModes(const std::string& file, int count, bool json) {
    using namespace trackbed::track;
    const TrackDescription track = readTrackDescription(file);
    const FullModel full = buildFullModel(track, {});
    if (count < 1 || count >= full.dofCount)
        throw InputError(InputLocation{"command line", 0, "--count"}, std::to_string(count),
                         "an integer from 1 to " + std::to_string(full.dofCount - 1) +
                             " (the model's free DOF minus one)");
    EigenSettings settings;
    settings.computeVectors = false;
    const EigenPairs pairs = lowestEigenpairs(full.stiffness, full.mass, count, settings);
    const Eigen::VectorXd f = pairs.frequenciesHz();
    if (json) {
        nlohmann::json out = {{"track", file},
                              {"dof", full.dofCount},
                              {"count", count},
                              {"frequencies_Hz", std::vector<double>(f.data(), f.data() + f.size())},
                              {"solve_seconds", pairs.solveSeconds}};
        std::printf("%s\n", out.dump(2).c_str());
        return;
    }
    std::printf("%s: %d free DOF, %d lowest natural frequencies (%.1f s)\n", file.c_str(),
                full.dofCount, count, pairs.solveSeconds);
    for (int i = 0; i < count; ++i) std::printf("%5d  %10.4f Hz\n", i + 1, f[i]);
}

} // namespace

void addModesCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("modes", "lowest natural frequencies of a track model");
    auto file = std::make_shared<std::string>();
    auto count = std::make_shared<int>(10);
    auto json = std::make_shared<bool>(false);
    cmd->add_option("FILE", *file, "track description (.toml)")->required();
    cmd->add_option("--count", *count, "how many frequencies")->required();
    cmd->add_flag("--json", *json, "print JSON");
    cmd->callback([file, count, json] { runModes(*file, *count, *json); });
}

} // namespace trackbed::cli
