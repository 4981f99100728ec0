// trackbed bench scaling: cost of the coupled run against train length (2, 4, 8 cars on the
// default track) and model length (0.5×, 1×, 2× the track's [model] length, 8 cars):
// heavy-haul-study's 30 t case at 100 km/h (its probes, irregularity and seed 1). Each
// variant is one whole case; the reduced models are built or loaded first and timed apart. A whole case's simulated time grows with
// the train and the model (the train must pass the section), so two figures are fitted:
// the exponent of the case's wall time and that of wall time per simulated second (the
// cost rate of the integration itself).
#include "bench/coupled/bench_support.h"

#include "common/input_error.h"
#include "common/writable_folder.h"
#include "framework/api/data_files.h"
#include "framework/api/track_coupling.h"
#include "framework/plugin/plugin_host.h"
#include "framework/run/case_runner.h"
#include "framework/run/case_summary_json.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace trackbed::bench {

namespace {

struct ScalingOptions {
    std::vector<int> cars{2, 4, 8};
    std::vector<double> lengthFactors{0.5, 1.0, 2.0};
    double speedKmh = 100, timeStep = 0;
    std::string track = "heavy-haul", cache = "bench-cache";
};

struct Variant {
    std::string label;
    int cars;
    std::string trackFile;
    double modelLength;
    double wall = 0, simulated = 0, prepare = 0;
    long dynamic = 0;
};

// A copy of the track description with [model] length set to about factor × its own, rounded
// to an odd number of sleeper spacings so that a sleeper stays at mid-length (as in the
// default track, docs/track.md); factor 1 keeps the length.
std::pair<std::string, double> scaledTrack(const std::string& file, double factor, const fs::path& dir) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    const std::regex lengthLine(R"((\[model\][^\[]*?\n)length\s*=\s*([0-9.eE+-]+))");
    const std::regex spacingLine(R"(\[fastener\][^\[]*?\nspacing\s*=\s*([0-9.eE+-]+))");
    std::smatch m, sp;
    if (!std::regex_search(s, m, lengthLine) || !std::regex_search(s, sp, spacingLine)) {
        throw InputError(InputLocation{file, 0, "model.length"}, "(not found)",
                         "a [model] length and a [fastener] spacing the scaling bench can scale");
    }
    const double length = std::stod(m[2].str()), spacing = std::stod(sp[1].str());
    long bays = std::lround(factor * length / spacing);
    if (bays % 2 == 0) bays += 1;
    const double scaled = factor == 1.0 ? length : bays * spacing; // 1x: the track as it is
    char value[32];
    std::snprintf(value, sizeof value, "%.6g", scaled);
    const std::string out = s.substr(0, m.position(0)) + m[1].str() + "length = " + value +
                            s.substr(m.position(0) + m.length(0));
    const fs::path path = dir / ("track-length-" + std::string(value) + ".toml");
    std::ofstream(path) << out;
    return {path.string(), scaled};
}

void runScaling(const ScalingOptions& o) {
    prepareWritableFolder("--cache", o.cache, FolderCreation::Later);
    const fs::path dir = scratchFolder("trackbed-bench-scaling");
    PluginHost& host = PluginHost::instance();
    host.loadAll();
    Registry& registry = host.registry();
    const std::string baseTrack = requireDataFile(DataKind::Track, o.track, "command line", "--track");
    fs::remove_all(dir);
    fs::create_directories(dir);

    std::vector<Variant> variants;
    const auto base = scaledTrack(baseTrack, 1.0, dir);
    for (int n : o.cars) variants.push_back({"cars=" + std::to_string(n), n, base.first, base.second});
    for (double f : o.lengthFactors) {
        if (f == 1.0) continue; // the 8-car run on the default length is shared with the car series
        const auto t = scaledTrack(baseTrack, f, dir);
        variants.push_back({"length x" + std::to_string(f).substr(0, 4), 8, t.first, t.second});
    }

    // Each variant is heavy-haul-study's own 30 t case at the speed (its 36 probes,
    // irregularity, output rate and step), so the 1x model is the study's cached one.
    auto caseFor = [&](int cars, const std::string& trackFile) {
        std::vector<std::pair<std::string, std::string>> overrides{{"cars", std::to_string(cars)},
                                                                   {"track", trackFile}};
        if (o.timeStep > 0) overrides.push_back({"time_step", formatValue(o.timeStep)});
        return studyCase(registry, 30, o.speedKmh, overrides, "trackbed bench scaling");
    };
    std::printf("scaling: heavy-haul-study's 30 t case at %.0f km/h\n", o.speedKmh);
    for (auto& v : variants) {
        CaseSpec spec = caseFor(v.cars, v.trackFile);
        spec.id = "scaling";
        const auto t0 = std::chrono::steady_clock::now();
        CouplingSetup setup;
        setup.trackFile = v.trackFile;
        setup.cacheDir = o.cache;
        setup.probes = spec.probes;
        registry.makeTrackCoupling(spec.coupling)->prepare(setup);
        v.prepare = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

        RunSettings settings;
        settings.outDir = (dir / "runs").string();
        settings.cacheDir = o.cache;
        fs::remove_all(settings.outDir);
        const CaseResult r = runCase(spec, settings, registry, {});
        if (!r.ok) throw std::runtime_error("scaling variant " + v.label + " failed: " + r.error);
        const auto s = caseSummaryToJson(r.summary);
        v.wall = s["wall_time_s"].get<double>();
        v.simulated = s["simulated_time_s"].get<double>();
        v.dynamic = s["track_model"]["dynamic_coordinates"].get<long>();
        std::printf("  %-12s cars %d, model %.1f m (%ld dynamic coordinates): wall %.1f s for %.2f s "
                    "simulated (%.2f wall/simulated); model prepare %.1f s\n",
                    v.label.c_str(), v.cars, v.modelLength, v.dynamic, v.wall, v.simulated,
                    v.wall / v.simulated, v.prepare);
        std::fflush(stdout);
    }

    auto fit = [&](bool byCars, bool perSimulated) {
        std::vector<double> x, y;
        for (const auto& v : variants) {
            const bool inSeries = byCars ? v.modelLength == base.second
                                         : v.cars == 8;
            if (!inSeries) continue;
            x.push_back(byCars ? v.cars : v.modelLength);
            y.push_back(perSimulated ? v.wall / v.simulated : v.wall);
        }
        return x.size() >= 2 ? fittedExponent(x, y) : std::nan("");
    };
    nlohmann::json j;
    j["benchmark"] = "scaling";
    j["speed_kmh"] = o.speedKmh;
    for (const auto& v : variants) {
        j["variants"].push_back({{"label", v.label}, {"cars", v.cars}, {"model_length_m", v.modelLength},
                                 {"dynamic_coordinates", v.dynamic}, {"wall_s", v.wall},
                                 {"simulated_s", v.simulated}, {"model_prepare_s", v.prepare}});
    }
    j["exponent_cars_wall"] = fit(true, false);
    j["exponent_cars_wall_per_simulated"] = fit(true, true);
    j["exponent_length_wall"] = fit(false, false);
    j["exponent_length_wall_per_simulated"] = fit(false, true);
    j["peak_rss_GiB"] = peakRssGiB();
    std::printf("  exponents: cars %.2f (wall), %.2f (wall per simulated s); model length %.2f (wall), "
                "%.2f (wall per simulated s); peak RSS %.2f GiB\n",
                j["exponent_cars_wall"].get<double>(), j["exponent_cars_wall_per_simulated"].get<double>(),
                j["exponent_length_wall"].get<double>(),
                j["exponent_length_wall_per_simulated"].get<double>(), peakRssGiB());
    std::printf("%s\n", j.dump().c_str());
}

} // namespace

void addScalingBench(CLI::App& bench) {
    auto o = std::make_shared<ScalingOptions>();
    CLI::App* scaling = bench.add_subcommand(
        "scaling", "Wall time against cars (2, 4, 8) and model length (0.5x, 1x, 2x)");
    scaling->add_option("--cars", o->cars, "car counts")->delimiter(',')->check(CLI::Range(1, 20));
    scaling->add_option("--length-factors", o->lengthFactors, "model length factors")
        ->delimiter(',')
        ->check(CLI::Range(0.2, 4.0));
    scaling->add_option("--speed", o->speedKmh, "km/h")->check(CLI::Range(1.0, 120.0));
    scaling->add_option("--time-step", o->timeStep, "s (0: the run loop's default)")->check(CLI::Range(0.0, 1e-2));
    scaling->add_option("--track", o->track, "track description");
    scaling->add_option("--cache", o->cache, "reduced-model cache folder");
    scaling->callback([o] { runScaling(*o); });
}

} // namespace trackbed::bench
