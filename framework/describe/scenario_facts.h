// What `trackbed describe scenario NAME --json` reports of a scenario: its description and
// every parameter with type, default, unit, allowed range or choices and meaning. One
// function for the command and for the Python module's describe_scenario().
#pragma once

#include "framework/api/parameters.h"
#include "framework/api/scenario.h"

#include <nlohmann/json.hpp>

#include <string>

namespace trackbed {

/// "number", "number list", "integer", "string", "boolean", "seed list".
const char* parameterTypeName(ParameterSpec::Type type);

/// Whether the parameter is numeric with a finite bound (ParameterSet checks both, inclusive).
bool parameterHasRange(const ParameterSpec& p);

/// {"scenario", "description", "parameters": [{"name", "type", "default", "unit", "help",
/// "min"/"max" (null: unbounded) when it has a range, "choices" when it has them}]}.
nlohmann::json scenarioFactsJson(const std::string& name, const Scenario& scenario);

/// The same for the scenario registered as `name` in the plugins found (PluginHost).
nlohmann::json scenarioFactsJson(const std::string& name);

} // namespace trackbed
