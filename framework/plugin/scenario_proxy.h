// ScenarioProxy: the host's Scenario for a scenario that a plugin registered. Each method calls
// the plugin's ScenarioPort (framework/api/scenario_port.h) and turns a failed status into the
// host's own exception naming the plugin (boundary_error.h), so callers use it as any Scenario.
// Made by Registry::makeScenario; owns the port (and through it the plugin's object).
#pragma once

#include "framework/api/scenario.h"
#include "framework/api/scenario_port.h"

#include <memory>
#include <string>
#include <vector>

namespace trackbed {

class ScenarioProxy final : public Scenario {
public:
    /// `origin`: "scenario 'NAME' of plugin 'PLUGIN' (FILE)", the start of every error message.
    ScenarioProxy(std::unique_ptr<ScenarioPort> port, std::string origin);

    std::string description() const override;
    std::vector<ParameterSpec> parameters() const override;
    std::vector<CaseSpec> cases(const ParameterSet& params) const override;
    void report(const ParameterSet& params, const std::vector<CaseResult>& results,
                const std::string& outDir) const override;

private:
    void expectOk(const BoundaryStatus& status, const char* method) const;

    std::unique_ptr<ScenarioPort> port_;
    std::string origin_;
};

} // namespace trackbed
