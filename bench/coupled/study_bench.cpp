// trackbed bench study: the whole heavy-haul-study (4 axle loads × 12 speeds by default) with
// --jobs 2 into a fresh folder. The reduced track model is built or loaded first and timed
// on its own; then the sweep is timed. Prints the wall time, every case's time and the peak
// memory of the process (the cases run as threads of it), then one JSON line.
#include "bench/coupled/bench_support.h"

#include "common/input_error.h"
#include "common/writable_folder.h"
#include "framework/api/track_coupling.h"
#include "framework/plugin/plugin_host.h"
#include "framework/run/sweep_runner.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>

namespace fs = std::filesystem;

namespace trackbed::bench {

namespace {

struct StudyOptions {
    int jobs = 2;
    std::string cache = "bench-cache";
    std::string out;
    std::vector<std::string> sets;
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void runStudy(const StudyOptions& o) {
    prepareWritableFolder("--cache", o.cache, FolderCreation::Later);
    const fs::path out = o.out.empty() ? fs::path(scratchFolder("trackbed-bench-study")) : fs::path(o.out);
    prepareWritableFolder("--out", out.string(), FolderCreation::Later);
    PluginHost& host = PluginHost::instance();
    host.loadAll();
    Registry& registry = host.registry();
    std::unique_ptr<Scenario> scenario = registry.makeScenario(kStudyScenario);
    ParameterSet params(scenario->parameters());
    for (const auto& kv : o.sets) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(InputLocation{"command line", 0, "--set"}, "\"" + kv + "\"", "key=value");
        params.set(kv.substr(0, eq), kv.substr(eq + 1), "command line --set");
    }
    const std::vector<CaseSpec> cases = scenario->cases(params);

    // 1. The reduced model(s), reported apart from the sweep.
    const auto t0 = std::chrono::steady_clock::now();
    std::set<std::string> prepared;
    for (const auto& c : cases) {
        std::string key = c.trackFile;
        for (const auto& p : c.probes) key += "|" + std::to_string(p.depth) + "," + std::to_string(p.lateral);
        if (!prepared.insert(key).second) continue;
        CouplingSetup setup;
        setup.trackFile = c.trackFile;
        setup.cacheDir = o.cache;
        setup.probes = c.probes;
        registry.makeTrackCoupling(c.coupling)->prepare(setup);
    }
    const double prepareSeconds = secondsSince(t0);

    // 2. The sweep, in a fresh folder.
    fs::remove_all(out);
    SweepOptions options;
    options.scenarioName = kStudyScenario;
    options.jobs = o.jobs;
    options.quiet = true;
    options.run.outDir = out.string();
    options.run.cacheDir = o.cache;
    const auto t1 = std::chrono::steady_clock::now();
    const int failed = runSweep(*scenario, params, options, registry);
    const double wall = secondsSince(t1);

    nlohmann::json perCase = nlohmann::json::object();
    std::vector<double> dynamicTimes;
    double caseSum = 0;
    std::printf("study: %zu cases, --jobs %d\n", cases.size(), o.jobs);
    for (const auto& c : cases) {
        std::ifstream in(out / c.id / "summary.json");
        if (!in) {
            std::printf("  %-24s failed\n", c.id.c_str());
            continue;
        }
        const auto s = nlohmann::json::parse(in);
        const double w = s["wall_time_s"].get<double>();
        const double sim = s["simulated_time_s"].get<double>();
        perCase[c.id] = w;
        caseSum += w;
        if (!c.quasiStatic) dynamicTimes.push_back(w);
        std::printf("  %-24s %7.1f s wall  %6.2f s simulated\n", c.id.c_str(), w, sim);
    }
    nlohmann::json j;
    j["benchmark"] = "study";
    j["cases"] = cases.size();
    j["failed"] = failed;
    j["jobs"] = o.jobs;
    j["wall_s"] = wall;
    j["sum_of_case_walls_s"] = caseSum;
    j["median_dynamic_case_s"] = median(dynamicTimes);
    j["model_prepare_s"] = prepareSeconds;
    j["peak_rss_GiB"] = peakRssGiB();
    j["per_case_s"] = perCase;
    std::printf("  model prepare (build or cache load) %.1f s; sweep wall %.1f s (%.1f min); "
                "sum of case walls %.1f s; peak RSS %.2f GiB\n",
                prepareSeconds, wall, wall / 60, caseSum, peakRssGiB());
    std::printf("%s\n", j.dump().c_str());
    if (failed > 0) throw std::runtime_error(std::to_string(failed) + " case(s) failed; see " + out.string());
}

} // namespace

void addStudyBench(CLI::App& bench) {
    auto o = std::make_shared<StudyOptions>();
    CLI::App* study = bench.add_subcommand(
        "study", "The whole heavy-haul-study with --jobs 2 (reduction reported separately)");
    study->add_option("--jobs", o->jobs, "cases in parallel")->check(CLI::Range(1, 256));
    study->add_option("--cache", o->cache, "reduced-model cache folder");
    study->add_option("--out", o->out, "output folder (default: a fresh temporary folder)");
    study->add_option("--set", o->sets, "scenario parameter key=value (repeatable), e.g. preset=quick");
    study->callback([o] { runStudy(*o); });
}

} // namespace trackbed::bench
