// `trackbed describe scenario NAME [--json]`: what a scenario takes — every parameter with
// its type, default, unit, allowed range or choices and one line of meaning — so that a user
// learns the `--set` keys before a run, not from an error message.
#include "framework/cli/commands.h"

#include "framework/api/parameters.h"
#include "framework/api/scenario.h"
#include "framework/describe/scenario_facts.h"
#include "framework/plugin/plugin_host.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

namespace trackbed::cli {

namespace {

struct Options {
    std::string name;
    bool json = false;
};

// "[5, 100]", "[0, ∞)": the bounds ParameterSet checks, both inclusive.
std::string rangeText(const ParameterSpec& p) {
    auto bound = [](double v) {
        char b[32];
        std::snprintf(b, sizeof b, "%g", v);
        return std::string(b);
    };
    return (p.min > -1e308 ? "[" + bound(p.min) : std::string("(-inf")) + ", " +
           (p.max < 1e308 ? bound(p.max) + "]" : std::string("inf)"));
}

void printText(const std::string& name, const Scenario& s) {
    std::printf("%s: %s\n\nparameters (set with --set key=value, or in a --params TOML file):\n",
                name.c_str(), s.description().c_str());
    for (const ParameterSpec& p : s.parameters()) {
        std::string allowed;
        if (parameterHasRange(p)) allowed = rangeText(p);
        for (size_t i = 0; i < p.choices.size(); ++i) allowed += (i ? " | " : "") + p.choices[i];
        std::printf("  %-18s %-11s default %-14s%s%s%s\n      %s\n", p.name.c_str(), parameterTypeName(p.type),
                    p.defaultValue.empty() ? "(none)" : p.defaultValue.c_str(),
                    p.unit.empty() ? "" : (" unit " + p.unit).c_str(),
                    allowed.empty() ? "" : "  allowed ", allowed.c_str(), p.help.c_str());
    }
}

} // namespace

void addDescribeScenarioCommand(CLI::App& describe) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = describe.add_subcommand(
        "scenario", "The parameters a scenario takes: type, default, unit, range, meaning");
    cmd->add_option("name", o->name, "Scenario name (see `trackbed list`)")->required();
    cmd->add_flag("--json", o->json, "One JSON object instead of text");
    cmd->callback([o] {
        if (o->json) {
            std::printf("%s\n", scenarioFactsJson(o->name).dump(2).c_str());
            return;
        }
        PluginHost& host = PluginHost::instance();
        host.loadAll();
        printText(o->name, *host.registry().makeScenario(o->name));
    });
}

} // namespace trackbed::cli
