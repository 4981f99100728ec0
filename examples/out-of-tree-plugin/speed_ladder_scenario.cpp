// speed-ladder: an example scenario built outside the trackbed source tree.
//
// Run:   TRACKBED_PLUGIN_PATH=<build>/plugins trackbed list        (shows it)
//        TRACKBED_PLUGIN_PATH=<build>/plugins trackbed run speed-ladder --set speeds_kmh=60,80
// Shows: the smallest useful scenario — one parameter, one case per speed, a report that
//        writes one Markdown table — and the one registration line at the foot of the file.
//        Errors are thrown as anywhere in trackbed (InputError for bad input); they reach
//        trackbed as a code and a message naming this plugin (docs/plugins.md, "Errors").
#include "framework/api/plugin_api.h"
#include "framework/api/scenario.h"

#include "common/input_error.h"

#include <cmath>
#include <fstream>
#include <set>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

class SpeedLadder final : public trackbed::Scenario {
public:
    std::string description() const override {
        return "one 25 t wagon train on the heavy-haul track at a ladder of speeds";
    }

    // 1. What the user may set: the speeds (km/h, as the study reports them).
    std::vector<trackbed::ParameterSpec> parameters() const override {
        trackbed::ParameterSpec speeds;
        speeds.name = "speeds_kmh";
        speeds.type = trackbed::ParameterSpec::Type::NumberList;
        speeds.defaultValue = "60,80,100";
        speeds.min = 5.0;
        speeds.max = 200.0;
        speeds.help = "train speeds to run";
        speeds.unit = "km/h";
        return {speeds};
    }

    // 2. One case per speed; everything else fixed. A case folder is named after its speed,
    //    so speeds must be whole and distinct: anything else is bad input (exit code 2).
    std::vector<trackbed::CaseSpec> cases(const trackbed::ParameterSet& params) const override {
        std::vector<trackbed::CaseSpec> all;
        std::set<double> seen;
        for (double speed : params.numbers("speeds_kmh")) {
            if (speed != std::floor(speed) || !seen.insert(speed).second) {
                throw trackbed::InputError(
                    trackbed::InputLocation{"scenario parameters", 0, "speeds_kmh"},
                    trackbed::formatValue(speed), "whole speeds in km/h, each once");
            }
            trackbed::CaseSpec one;
            one.id = "v" + std::to_string(static_cast<int>(speed)) + "kmh";
            one.coupling = "track_subgrade"; // the force plugin the case runs on (trackbed list)
            one.vehicleFile = "wagon-25t.urdf";
            one.trackFile = "heavy-haul.toml";
            one.speedKmh = speed;
            one.axleLoadT = 25.0;
            one.probes.push_back(trackbed::ProbeSpec{0.0, 0.75, -1.0, "bedding surface"});
            one.tags.emplace_back("speed_kmh", std::to_string(speed));
            all.push_back(one);
        }
        return all;
    }

    // 3. The report: which cases ran, as a Markdown table.
    void report(const trackbed::ParameterSet&, const std::vector<trackbed::CaseResult>& results,
                const std::string& outDir) const override {
        std::ofstream table(outDir + "/speed_ladder.md");
        if (!table) {
            throw std::runtime_error("cannot write " + outDir + "/speed_ladder.md");
        }
        table << "| case | speed (km/h) | finished |\n|---|---|---|\n";
        for (const trackbed::CaseResult& result : results) {
            table << "| " << result.spec.id << " | " << result.spec.speedKmh << " | "
                  << (result.ok ? "yes" : "no: " + result.error) << " |\n";
        }
    }
};

// 4. Registration: one function, named in the macro at the foot of the file. addScenario<>
//    wraps the scenario so that what it throws is caught here, in the plugin.
void registerSpeedLadder(trackbed::Registry& registry) {
    registry.addScenario<SpeedLadder>("speed-ladder", "example: one train at a ladder of speeds");
}

} // namespace

TRACKBED_REGISTER_PLUGIN("speed-ladder-example", registerSpeedLadder)
