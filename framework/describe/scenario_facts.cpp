#include "framework/describe/scenario_facts.h"

#include "framework/plugin/plugin_host.h"

#include <memory>

namespace trackbed {

const char* parameterTypeName(ParameterSpec::Type t) {
    switch (t) {
    case ParameterSpec::Type::Number: return "number";
    case ParameterSpec::Type::NumberList: return "number list";
    case ParameterSpec::Type::Integer: return "integer";
    case ParameterSpec::Type::String: return "string";
    case ParameterSpec::Type::Boolean: return "boolean";
    case ParameterSpec::Type::SeedList: return "seed list";
    }
    return "?";
}

bool parameterHasRange(const ParameterSpec& p) {
    const bool numeric = p.type == ParameterSpec::Type::Number ||
                         p.type == ParameterSpec::Type::NumberList ||
                         p.type == ParameterSpec::Type::Integer || p.type == ParameterSpec::Type::SeedList;
    return numeric && (p.min > -1e308 || p.max < 1e308);
}

nlohmann::json scenarioFactsJson(const std::string& name, const Scenario& s) {
    nlohmann::json params = nlohmann::json::array();
    for (const ParameterSpec& p : s.parameters()) {
        nlohmann::json j{{"name", p.name}, {"type", parameterTypeName(p.type)}, {"default", p.defaultValue},
                         {"unit", p.unit}, {"help", p.help}};
        if (parameterHasRange(p)) {
            j["min"] = p.min > -1e308 ? nlohmann::json(p.min) : nlohmann::json(nullptr);
            j["max"] = p.max < 1e308 ? nlohmann::json(p.max) : nlohmann::json(nullptr);
        }
        if (!p.choices.empty()) j["choices"] = p.choices;
        params.push_back(j);
    }
    return {{"scenario", name}, {"description", s.description()}, {"parameters", params}};
}

nlohmann::json scenarioFactsJson(const std::string& name) {
    PluginHost& host = PluginHost::instance();
    host.loadAll();
    const std::unique_ptr<Scenario> s = host.registry().makeScenario(name);
    return scenarioFactsJson(name, *s);
}

} // namespace trackbed
