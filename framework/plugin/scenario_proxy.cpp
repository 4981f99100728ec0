// ScenarioProxy: see scenario_proxy.h.
#include "framework/plugin/scenario_proxy.h"

#include "framework/plugin/boundary_error.h"

#include <cassert>
#include <utility>

namespace trackbed {

ScenarioProxy::ScenarioProxy(std::unique_ptr<ScenarioPort> port, std::string origin)
    : port_(std::move(port)), origin_(std::move(origin)) {
    assert(port_ != nullptr && "ScenarioProxy without a port");
}

void ScenarioProxy::expectOk(const BoundaryStatus& status, const char* method) const {
    if (!status.ok()) {
        throwIfFailed(status, origin_ + ", in " + method + "()");
    }
}

std::string ScenarioProxy::description() const {
    std::string out;
    expectOk(port_->description(out), "description");
    return out;
}

std::vector<ParameterSpec> ScenarioProxy::parameters() const {
    std::vector<ParameterSpec> out;
    expectOk(port_->parameters(out), "parameters");
    return out;
}

std::vector<CaseSpec> ScenarioProxy::cases(const ParameterSet& params) const {
    std::vector<CaseSpec> out;
    expectOk(port_->cases(params, out), "cases");
    return out;
}

void ScenarioProxy::report(const ParameterSet& params, const std::vector<CaseResult>& results,
                           const std::string& outDir) const {
    expectOk(port_->report(params, results, outDir), "report");
}

} // namespace trackbed
