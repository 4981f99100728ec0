// trackbed run SCENARIO [--set k=v …] [--params FILE] [--out DIR] [--jobs N] [--cache DIR]
//               [--rank-timeout S]
// Loads the scenario plugin by name, checks its parameters, runs its cases (in parallel,
// skipping finished ones) and writes its report. Exit 2 on bad input, 1 if any case failed.
// Started by mpirun (or srun) with several ranks, the ranks share the cases as a task farm
// (framework/mpi/distributed_sweep.h, docs/cluster.md).
#include "framework/cli/commands.h"
#include "framework/cli/mpi_launch.h"

#include "common/input_error.h"
#include "common/toml_input.h"
#include "common/writable_folder.h"
#include "framework/plugin/plugin_host.h"
#include "framework/run/sweep_runner.h"
#ifdef TRACKBED_HAVE_MPI
#include "framework/mpi/distributed_sweep.h"
#include "framework/mpi/mpi_session.h"
#endif

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

namespace trackbed::cli {

namespace {

struct RunOptions {
    std::string scenario;
    std::vector<std::string> sets;
    std::string paramsFile;
    std::string outDir = "trackbed-out";
    std::string cacheDir;
    int jobs = 0;
    int rankTimeoutSeconds = 120;
    bool quiet = false;
};

// A seed list in TOML: a string in the --set syntax ("1..20"), a count (20) or an array of
// seeds ([1, 2, 3]; [7] is seed 7 alone, "7..7").
std::string seedListFromToml(TomlTable& table, const std::string& key) {
    try {
        return table.string(key);
    } catch (const InputError&) {
    }
    try {
        const std::vector<double> seeds = table.numbers(key);
        std::string text;
        for (double v : seeds) text += (text.empty() ? "" : ",") + formatValue(v);
        return seeds.size() == 1 ? text + ".." + text : text;
    } catch (const InputError&) {
    }
    try {
        return formatValue(table.number(key));
    } catch (const InputError&) {
        throw InputError(table.locationOf(key), "(not a string, an array or a number)",
                         "a count (20), a range as text (\"1..20\") or an array of seeds ([1, 2, 3])");
    }
}

// A parameter file is TOML with one key per scenario parameter; lists as arrays.
void applyParameterFile(ParameterSet& params, const std::string& path) {
    TomlTable table = TomlTable::parseFile(path);
    for (const auto& spec : params.specs()) {
        if (!table.has(spec.name)) continue;
        const InputLocation where = table.locationOf(spec.name);
        const std::string source = where.file + ":" + std::to_string(where.line);
        switch (spec.type) {
        case ParameterSpec::Type::NumberList: {
            std::string text;
            for (double v : table.numbers(spec.name)) text += (text.empty() ? "" : ",") + formatValue(v);
            params.set(spec.name, text, source);
            break;
        }
        case ParameterSpec::Type::String: params.set(spec.name, table.string(spec.name), source); break;
        case ParameterSpec::Type::SeedList: params.set(spec.name, seedListFromToml(table, spec.name), source); break;
        case ParameterSpec::Type::Boolean:
            params.set(spec.name, table.boolean(spec.name) ? "true" : "false", source);
            break;
        default: params.set(spec.name, formatValue(table.number(spec.name)), source); break;
        }
    }
    table.finish();
}

// Everything a sweep needs from the command line, read and checked: the folders first (a
// model build of minutes must not end in a folder it cannot write; checked only, the sweep
// creates them once every input has been read), then the scenario and its parameters.
SweepInputs loadInputs(const RunOptions& o, bool checkFolders) {
    const std::string cacheDir = o.cacheDir.empty() ? o.outDir + "/cache" : o.cacheDir;
    if (checkFolders) {
        prepareWritableFolder("--out", o.outDir, FolderCreation::Later);
        prepareWritableFolder("--cache", cacheDir, FolderCreation::Later);
    }
    PluginHost& host = PluginHost::instance();
    host.loadAll();
    SweepInputs in{host.registry().makeScenario(o.scenario), ParameterSet{}, SweepOptions{}, &host.registry()};
    in.params = ParameterSet(in.scenario->parameters());
    if (!o.paramsFile.empty()) applyParameterFile(in.params, o.paramsFile);
    for (const auto& kv : o.sets) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) {
            throw InputError(InputLocation{"command line", 0, "--set"}, "\"" + kv + "\"",
                             "key=value");
        }
        in.params.set(kv.substr(0, eq), kv.substr(eq + 1), "command line --set");
    }
    in.options.scenarioName = o.scenario;
    in.options.jobs = o.jobs;
    in.options.quiet = o.quiet;
    in.options.run.outDir = o.outDir;
    in.options.run.cacheDir = cacheDir;
    return in;
}

struct SweepOutcome {
    int failed = 0;         ///< failed cases (known to the process that wrote the summary)
    bool summarised = true; ///< false on the ranks that only ran cases
};

// The sweep, by this process alone or, under an MPI launcher with several ranks, shared
// among them. Rank 0 alone reads and checks the inputs (one message for bad input, one check
// of the folders); each rank runs --jobs cases at a time, 1 unless given (a rank is one core
// of the allocation).
SweepOutcome runSweepOnRanks(const RunOptions& o) {
    auto alone = [&o] {
        SweepInputs in = loadInputs(o, true);
        return SweepOutcome{runSweep(*in.scenario, in.params, in.options, *in.registry), true};
    };
    if (!launchedByMpi()) return alone();
#ifdef TRACKBED_HAVE_MPI
    mpi::MpiSession session(std::chrono::seconds(o.rankTimeoutSeconds));
    if (session.size() == 1) return alone();
    RunOptions perRank = o;
    perRank.jobs = o.jobs > 0 ? o.jobs : 1;
    const bool coordinator = session.rank() == 0;
    if (!coordinator) perRank.quiet = true; // rank 0 reports the progress of every rank
    const int failed = mpi::runDistributedSweep(
        [perRank, coordinator] { return loadInputs(perRank, coordinator); }, perRank.jobs,
        std::chrono::seconds(o.rankTimeoutSeconds), session.rank(), session.size());
    return {failed, coordinator};
#else
    if (launchedProcessCount() > 1) {
        throw std::runtime_error("started by an MPI launcher with " + std::to_string(launchedProcessCount()) +
                                 " processes, but this trackbed was built without MPI: each process would run "
                                 "the whole sweep into the same folder. Rebuild with MPI (Debian: libopenmpi-dev; "
                                 "cmake reports \"MPI found\"), or run one process with --jobs N");
    }
    return alone();
#endif
}

void run(const RunOptions& o) {
    const SweepOutcome outcome = runSweepOnRanks(o);
    if (outcome.failed > 0) {
        throw std::runtime_error(std::to_string(outcome.failed) + " case(s) failed; see " + o.outDir +
                                 "/summary.json");
    }
    if (!o.quiet && outcome.summarised) std::fprintf(stderr, "results in %s\n", o.outDir.c_str());
}

} // namespace

void addRunCommand(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    CLI::App* cmd = app.add_subcommand("run", "Run a scenario: its cases, then its tables and plots");
    cmd->add_option("scenario", options->scenario, "Scenario name (see `trackbed list`)")->required();
    cmd->add_option("--set", options->sets,
                    "Set a scenario parameter: key=value (repeatable); the keys: `trackbed "
                    "describe scenario NAME`");
    cmd->add_option("--params", options->paramsFile, "TOML file of scenario parameters");
    cmd->add_option("--out", options->outDir, "Output folder (default trackbed-out)");
    cmd->add_option("--cache", options->cacheDir, "Reduced-model cache folder (default OUT/cache)");
    cmd->add_option("--jobs", options->jobs, "Cases run in parallel (default: all cores; under mpirun: per rank, default 1)")
        ->check(CLI::Range(0, 256));
    cmd->add_option("--rank-timeout", options->rankTimeoutSeconds,
                    "Under mpirun: seconds a rank running cases may stay silent before the job is "
                    "ended (default 120; docs/cluster.md)")
        ->check(CLI::Range(5, 86400));
    cmd->add_flag("--quiet", options->quiet, "No progress output");
    cmd->callback([options] { run(*options); });
}

} // namespace trackbed::cli
