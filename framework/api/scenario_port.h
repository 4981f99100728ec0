// ScenarioPort: the Scenario interface as it crosses the plugin boundary — every method returns
// a BoundaryStatus (boundary_status.h) and hands its result back through an out-parameter.
//
// Plugin side: ScenarioAdapter wraps the plugin's Scenario; Registry::addScenario (registry.h)
// makes one in the plugin's own translation unit, so the adapter's methods, and the try/catch
// in them, are compiled in the plugin. Host side: a proxy (framework/plugin/scenario_proxy.h)
// implements Scenario on top of a port and throws the host's own exceptions, so the run loop
// uses a Scenario as before.
//
// Ownership: the host owns the port; deleting it deletes the adapter and the plugin's object
// (plugin code: the library is never unloaded).
#pragma once

#include "framework/api/boundary_status.h"
#include "framework/api/scenario.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace trackbed {

class ScenarioPort {
public:
    virtual ~ScenarioPort() = default;
    virtual BoundaryStatus description(std::string& out) const noexcept = 0;
    virtual BoundaryStatus parameters(std::vector<ParameterSpec>& out) const noexcept = 0;
    virtual BoundaryStatus cases(const ParameterSet& params,
                                 std::vector<CaseSpec>& out) const noexcept = 0;
    virtual BoundaryStatus report(const ParameterSet& params,
                                  const std::vector<CaseResult>& results,
                                  const std::string& outDir) const noexcept = 0;
};

/// The plugin side of a ScenarioPort: calls the plugin's Scenario, catches on the plugin side.
/// `final` and defined in this header: instantiated where a plugin registers.
class ScenarioAdapter final : public ScenarioPort {
public:
    explicit ScenarioAdapter(std::unique_ptr<Scenario> scenario) : scenario_(std::move(scenario)) {}

    BoundaryStatus description(std::string& out) const noexcept override {
        return callGuarded([&] { out = scenario_->description(); });
    }
    BoundaryStatus parameters(std::vector<ParameterSpec>& out) const noexcept override {
        return callGuarded([&] { out = scenario_->parameters(); });
    }
    BoundaryStatus cases(const ParameterSet& params,
                         std::vector<CaseSpec>& out) const noexcept override {
        return callGuarded([&] { out = scenario_->cases(params); });
    }
    BoundaryStatus report(const ParameterSet& params, const std::vector<CaseResult>& results,
                          const std::string& outDir) const noexcept override {
        return callGuarded([&] { scenario_->report(params, results, outDir); });
    }

private:
    std::unique_ptr<Scenario> scenario_;
};

} // namespace trackbed
