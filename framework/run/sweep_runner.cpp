#include "framework/run/sweep_runner.h"
#include "framework/run/safety_standards.h"

#include "common/input_error.h"
#include "framework/api/track_coupling.h"
#include "framework/api/registry.h"
#include "framework/api/data_files.h"
#include "framework/api/field_output.h"
#include "framework/api/seed_parameters.h"
#include "framework/run/case_output.h"
#include "framework/run/case_summary_json.h"
#include "framework/run/process_model_store.h"
#include "framework/run/seed_statistics_json.h"
#include "framework/run/seed_sweep.h"
#include "vehicles/consist.h"
#include "vehicles/vehicle_description.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace trackbed {

namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

std::string changedInput(const std::string& summaryText, const std::string& inputsText) {
    const nlohmann::json now = nlohmann::json::parse(inputsText);
    const nlohmann::json summary = nlohmann::json::parse(summaryText, nullptr, false);
    if (summary.is_discarded() || !summary.is_object()) return "summary.json unreadable";
    if (!summary.contains("inputs")) return "no inputs recorded";
    const nlohmann::json& was = summary["inputs"];
    for (auto it = now.begin(); it != now.end(); ++it) {
        if (!was.contains(it.key())) return it.key() + " not recorded";
        if (was[it.key()] != it.value())
            return it.key() + " " + was[it.key()].dump() + " -> " + it.value().dump();
    }
    return "";
}

namespace {

std::string formatDuration(double seconds) {
    char buf[32];
    if (seconds < 90) std::snprintf(buf, sizeof buf, "%.0f s", seconds);
    else if (seconds < 5400) std::snprintf(buf, sizeof buf, "%.1f min", seconds / 60);
    else std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600);
    return buf;
}

} // namespace

namespace {

/// A case may name its files by name ("wagon-25t") or path (framework/api/data_files.h):
/// from here on each is a path.
void resolveDataFiles(std::vector<CaseSpec>& cases) {
    for (auto& c : cases) {
        if (c.consistFile.empty())
            c.vehicleFile = requireDataFile(DataKind::Vehicle, c.vehicleFile, "case " + c.id, "vehicle");
        else
            c.consistFile = requireDataFile(DataKind::Consist, c.consistFile, "case " + c.id, "consist");
        c.trackFile = requireDataFile(DataKind::Track, c.trackFile, "case " + c.id, "track");
    }
}

/// Every case needs its own folder: two cases with one id would write into one.
void requireDistinctIds(const std::vector<CaseSpec>& cases, const std::string& scenarioName) {
    std::set<std::string> ids;
    for (const auto& c : cases) {
        if (!ids.insert(c.id).second) {
            throw InputError(InputLocation{"scenario " + scenarioName, 0, "case id"},
                             "\"" + c.id + "\" (twice)",
                             "distinct cases (is a sweep value repeated?)");
        }
    }
}

/// Bad input stops the sweep before anything is written: every coupling named and every
/// distinct vehicle description is checked now (the track files are read when their models
/// are prepared, prepareTrackModels).
void checkCouplingsAndVehicles(const std::vector<CaseSpec>& cases, Registry& registry) {
    std::set<std::string> vehicles;
    for (const auto& c : cases) {
        checkSafetyRideSettings(c.safetyRide, c.id);
        checkFieldOutput(c.fieldOutputHz, c.outputRateHz, c.id);
        if (c.coupling.empty() || !registry.hasTrackCoupling(c.coupling))
            registry.makeTrackCoupling(c.coupling); // throws InputError listing the known names
        if (!c.consistFile.empty()) {
            if (vehicles.insert(c.consistFile).second) vehicles::loadConsist(c.consistFile);
        } else if (vehicles.insert(c.vehicleFile).second) {
            vehicles::loadVehicle(c.vehicleFile);
        }
    }
}

/// Cases with one key share one track model.
std::string modelKey(const CaseSpec& c) {
    std::ostringstream key;
    key << c.coupling << '|' << c.trackFile;
    for (const auto& p : c.probes) key << '|' << p.depth << ',' << p.lateral << ',' << p.x;
    if (c.fieldOutputHz > 0) key << "|fields"; // a model with field rows is another model
    return key.str();
}

/// modelKey → the model's hash ("" if it could not be prepared).
using ModelHashes = std::map<std::string, std::string>;

/// Prints a model build's stages as they start, and its fraction and ETA at most every 10 s
/// (the ETA extrapolates the time so far by the coupling's estimated fraction).
std::function<void(const std::string&, double)> buildProgressPrinter() {
    struct State {
        std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(), last;
        std::string stage;
    };
    auto st = std::make_shared<State>();
    return [st](const std::string& stage, double fraction) {
        const auto now = std::chrono::steady_clock::now();
        const double elapsed = std::chrono::duration<double>(now - st->start).count();
        if (stage == st->stage && std::chrono::duration<double>(now - st->last).count() < 10.0) return;
        st->stage = stage;
        st->last = now;
        if (fraction > 0.02 && fraction < 1.0)
            std::fprintf(stderr, "track model: %s, %.0f %% (%.0f s, ETA %.0f s)\n", stage.c_str(),
                         100.0 * fraction, elapsed, elapsed * (1.0 - fraction) / fraction);
        else
            std::fprintf(stderr, "track model: %s, %.0f %% (%.0f s)\n", stage.c_str(), 100.0 * fraction,
                         elapsed);
    };
}

/// Builds (or loads) each distinct track model once, serially, so parallel cases only read
/// the cache. Every case's model is prepared, finished or not: its hash is one of the inputs
/// that tell whether a finished case can be reused.
ModelHashes prepareTrackModels(const std::vector<CaseSpec>& cases, const RunSettings& run,
                               Registry& registry, bool quiet) {
    ModelHashes modelHash;
    for (const auto& c : cases) {
        const std::string key = modelKey(c);
        if (modelHash.count(key)) continue;
        modelHash[key] = "";
        try {
            CouplingSetup setup;
            setup.trackFile = c.trackFile;
            setup.cacheDir = run.cacheDir;
            setup.models = run.models;
            setup.probes = c.probes;
            setup.fields = c.fieldOutputHz > 0;
            if (!quiet) {
                std::fprintf(stderr, "preparing track model for %s (%s)\n", c.trackFile.c_str(),
                             c.coupling.c_str());
                setup.progress = buildProgressPrinter();
            }
            auto coupling = registry.makeTrackCoupling(c.coupling);
            modelHash[key] = coupling->prepare(setup).modelHash;
            if (setup.fields && coupling->fieldSnapshots() == nullptr)
                throw InputError(InputLocation{"case " + c.id, 0, kFieldOutputKey}, formatValue(c.fieldOutputHz),
                                 "0 (none): coupling " + c.coupling + " reconstructs no fields");
            const std::string origin = coupling->summary().origin;
            if (!quiet && !origin.empty()) std::fprintf(stderr, "track model: %s\n", origin.c_str());
        } catch (const InputError&) {
            throw; // bad input stops the sweep before any case runs (exit 2)
        } catch (const std::exception&) {
            // A numerical fault: each case reports it with its own context.
        }
    }
    return modelHash;
}

/// Fills `results` with the cases that finished earlier with the same inputs and returns the
/// indices of the others, the cases to run.
std::vector<size_t> reuseFinishedCases(const std::vector<CaseSpec>& cases, ModelHashes& modelHash,
                                       const SweepOptions& options, std::vector<CaseResult>& results) {
    std::vector<size_t> todo;
    for (size_t i = 0; i < cases.size(); ++i) {
        std::string changed;
        if (CaseOutput::isFinished(options.run.outDir, cases[i].id)) {
            const std::string folder = (fs::path(options.run.outDir) / cases[i].id).string();
            const std::string text = readFile(folder + "/summary.json");
            changed = changedInput(text, caseInputsJson(cases[i], modelHash[modelKey(cases[i])]));
            if (changed.empty()) {
                try {
                    results[i] = finishedCaseResult(cases[i], options.run.outDir);
                    continue;
                } catch (const std::exception& e) {
                    changed = e.what(); // a summary of an older format: run the case again
                }
            }
            // A finished case run with other inputs is not reused: it is run again.
            if (!options.quiet) {
                std::fprintf(stderr, "%s: finished earlier with other inputs (%s); running it again\n",
                             cases[i].id.c_str(), changed.c_str());
            }
        }
        todo.push_back(i);
    }
    return todo;
}

/// Only once every input is read does the output folder appear; stale partial case folders
/// of an interrupted run are removed.
void prepareOutputFolder(const std::string& outDir) {
    fs::create_directories(outDir);
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(outDir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.size() > 8 && name.substr(name.size() - 8) == ".partial") fs::remove_all(entry.path(), ec);
    }
}

/// What the workers share to print progress: how many cases are done, since when, one
/// printer at a time.
struct SweepProgress {
    size_t toRun = 0;
    bool quiet = false;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::atomic<int> done{0};
    std::mutex printMutex;
};

/// The progress of the k-th case to run: a line at most every 5 s and at the end, with the
/// ETA of the case and of the sweep.
struct CaseProgress {
    SweepProgress& sweep;
    size_t k;
    const std::string& id;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point lastPrint = start;

    void report(double fraction, double simTime) {
        if (sweep.quiet) return;
        const auto now = std::chrono::steady_clock::now();
        if (fraction < 1.0 && now - lastPrint < std::chrono::seconds(5)) return;
        lastPrint = now;
        const double elapsed = std::chrono::duration<double>(now - start).count();
        const double caseEta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
        const double sweepElapsed = std::chrono::duration<double>(now - sweep.start).count();
        const double finished = sweep.done.load() + fraction;
        const double sweepEta =
            finished > 0 ? sweepElapsed * (sweep.toRun - finished) / finished / 1.0 : 0;
        std::lock_guard<std::mutex> lock(sweep.printMutex);
        std::fprintf(stderr, "[%zu/%zu] %s: %3.0f%%  t = %.2f s  ETA case %s, sweep %s\n", k + 1,
                     sweep.toRun, id.c_str(), 100 * fraction, simTime,
                     formatDuration(caseEta).c_str(), formatDuration(sweepEta).c_str());
    }
};

/// Runs the cases `todo` lists, `jobs` at a time (0: all cores), into `results`.
void runCasesInParallel(const std::vector<CaseSpec>& cases, const std::vector<size_t>& todo,
                        const RunSettings& run, Registry& registry, const SweepOptions& options,
                        std::vector<CaseResult>& results) {
    int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
    jobs = std::max(1, std::min<int>(jobs, static_cast<int>(std::max<size_t>(1, todo.size()))));
    std::atomic<size_t> next{0};
    SweepProgress sweep;
    sweep.toRun = todo.size();
    sweep.quiet = options.quiet;
    auto worker = [&] {
        for (;;) {
            const size_t k = next.fetch_add(1);
            if (k >= todo.size()) return;
            const size_t i = todo[k];
            CaseProgress progress{sweep, k, cases[i].id};
            results[i] = runCase(cases[i], run, registry,
                                 [&progress](double fraction, double simTime) {
                                     progress.report(fraction, simTime);
                                 });
            sweep.done.fetch_add(1);
            std::lock_guard<std::mutex> lock(sweep.printMutex);
            if (!results[i].ok) {
                std::fprintf(stderr, "[%zu/%zu] %s FAILED: %s\n", k + 1, todo.size(),
                             cases[i].id.c_str(), results[i].error.c_str());
            } else if (!options.quiet) {
                const double wall =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - progress.start).count();
                std::fprintf(stderr, "[%zu/%zu] %s done in %s\n", k + 1, todo.size(),
                             cases[i].id.c_str(), formatDuration(wall).c_str());
            }
        }
    };
    std::vector<std::thread> threads;
    for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
}

/// The sweep summary: one entry per case, failed ones with their message, the statistics of
/// every seed group and, with the stopping rule, what it decided. Returns the number of
/// failed cases.
int writeSweepSummary(const ParameterSet& params, const std::vector<CaseResult>& results,
                      const SweepOptions& options, const std::optional<SeedStoppingSettings>& stopping,
                      const SeedStoppingOutcome& outcome) {
    nlohmann::json summary;
    summary["scenario"] = options.scenarioName;
    summary["version"] = TRACKBED_VERSION;
    summary["parameters"] = nlohmann::json::object(); // present, empty, for a scenario without any
    for (const auto& kv : params.values()) summary["parameters"][kv.first] = kv.second;
    nlohmann::json list = nlohmann::json::array();
    int failed = 0;
    for (const auto& r : results) {
        nlohmann::json e;
        if (r.ok) {
            e = caseSummaryToJson(r.summary);
            e["status"] = "ok";
        } else {
            ++failed;
            e["id"] = r.spec.id;
            e["axle_load_t"] = r.spec.axleLoadT;
            e["speed_kmh"] = r.spec.speedKmh;
            e["status"] = "failed";
            e["error"] = r.error;
        }
        e.erase("wall_time_s"); // keeps the sweep summary identical between reruns
        e.erase("timing");
        list.push_back(e);
    }
    summary["cases"] = list;
    summary["seed_groups"] = seedGroupsJson(stopping ? outcome.groups : seedGroups(results));
    if (stopping) summary["seed_stopping"] = seedStoppingJson(*stopping, outcome);
    writeFileAtomically((fs::path(options.run.outDir) / "summary.json").string(), summary.dump(2) + "\n");
    return failed;
}

} // namespace

namespace {

/// The cases `params` make, run into the output folder: finished ones with the same inputs
/// reused, the others run `jobs` at a time.
std::vector<CaseResult> runScenarioCases(const Scenario& scenario, const ParameterSet& params,
                                         const SweepOptions& options, const RunSettings& run, Registry& registry) {
    const std::vector<CaseSpec> cases = sweepCases(scenario, params, options.scenarioName);
    checkCouplingsAndVehicles(cases, registry);
    ModelHashes modelHash = prepareTrackModels(cases, run, registry, options.quiet);

    std::vector<CaseResult> results(cases.size());
    const std::vector<size_t> todo = reuseFinishedCases(cases, modelHash, options, results);
    if (!options.quiet) {
        std::fprintf(stderr, "%zu cases, %zu finished earlier, %zu to run\n", cases.size(),
                     cases.size() - todo.size(), todo.size());
    }
    prepareOutputFolder(options.run.outDir);
    if (options.scheduler) options.scheduler(CaseBatch{params, cases, todo, results}, run, registry);
    else runCasesInParallel(cases, todo, run, registry, options, results);
    return results;
}

} // namespace

std::vector<CaseSpec> sweepCases(const Scenario& scenario, const ParameterSet& params,
                                 const std::string& scenarioName) {
    std::vector<CaseSpec> cases = scenario.cases(params);
    resolveDataFiles(cases);
    requireDistinctIds(cases, scenarioName);
    return cases;
}

CaseResult finishedCaseResult(const CaseSpec& spec, const std::string& outDir) {
    const std::string folder = (fs::path(outDir) / spec.id).string();
    CaseResult result;
    result.summary = caseSummaryFromJson(readFile(folder + "/summary.json"), folder + "/summary.json");
    result.spec = spec;
    result.ok = true;
    result.folder = folder;
    return result;
}

int runSweep(const Scenario& scenario, const ParameterSet& params, const SweepOptions& options,
             Registry& registry) {
    // The host owns the models the cases share (framework/api/model_store.h).
    ProcessModelStore ownStore;
    RunSettings run = options.run;
    if (run.models == nullptr) run.models = &ownStore;

    const std::optional<SeedStoppingSettings> stopping = seedStoppingSettings(params);
    SeedStoppingOutcome outcome;
    ParameterSet ran = params;
    if (stopping) {
        // Each batch is the sweep with a longer seed list; the cases of the seeds before are
        // finished in the output folder and reused.
        outcome = runSeedsUntilNarrow(
            *stopping, params.seeds(kSeedsKey),
            [&](const std::vector<std::uint64_t>& seeds) {
                return runScenarioCases(scenario, withSeeds(params, seeds), options, run, registry);
            },
            [&](const SeedStoppingOutcome& soFar, std::size_t adding) {
                if (!options.quiet)
                    std::fprintf(stderr, "%s\n", seedBatchLine(soFar, adding, stopping->ciFraction).c_str());
            });
        ran = withSeeds(params, outcome.seeds);
    } else {
        outcome.results = runScenarioCases(scenario, params, options, run, registry);
    }

    const int failed = writeSweepSummary(params, outcome.results, options, stopping, outcome);
    // The report gets the parameters its cases were made from: with the stopping rule, the
    // seeds that ran.
    scenario.report(ran, outcome.results, options.run.outDir);
    return failed;
}

} // namespace trackbed
