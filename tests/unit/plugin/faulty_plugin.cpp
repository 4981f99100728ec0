// Test plugin whose scenario and track coupling throw, when asked to, each kind of exception a
// plugin may throw: InputError (from its parts, or from a complete message), NumericalError, a
// std::exception of another type, and an exception that is not a std::exception. The host must
// report each with the right kind and message, naming the plugin (test_plugin_boundary.cpp).
//   scenario "test-faulty":       cases() throws the parameter `fault` (none, input, …)
//   coupling "test-faulty":       prepare() throws when CouplingSetup::trackFile is
//                                 "prepare:<fault>"; check() when it was "check:<fault>", its
//                                 quasi-static capability when it was "static:<fault>"
//   coupling "test-faulty-input": its factory throws an InputError
#include "framework/api/plugin_api.h"

#include "common/input_error.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct NotAStdException {
    int code = 42;
};

// Throws the fault named `fault`; does nothing for "none".
void throwFault(const std::string& fault) {
    if (fault == "input") {
        throw trackbed::InputError(trackbed::InputLocation{"faults.toml", 12, "fault"},
                                   "\"input\"", "a fault the test asks for");
    }
    if (fault == "input-message") {
        throw trackbed::InputError("faults.toml: a complete input message from the plugin");
    }
    if (fault == "numerical") {
        throw trackbed::NumericalError("deliberate numerical fault at t = 0.5 s, x = 3 m");
    }
    if (fault == "std") {
        throw std::out_of_range("deliberate std::out_of_range from the plugin");
    }
    if (fault == "other") {
        throw NotAStdException{};
    }
}

class FaultyScenario final : public trackbed::Scenario {
public:
    std::string description() const override { return "throws what it is asked to"; }
    std::vector<trackbed::ParameterSpec> parameters() const override {
        trackbed::ParameterSpec fault;
        fault.name = "fault";
        fault.type = trackbed::ParameterSpec::Type::String;
        fault.defaultValue = "none";
        fault.choices = {"none", "input", "input-message", "numerical", "std", "other"};
        fault.help = "what cases() throws";
        return {fault};
    }
    std::vector<trackbed::CaseSpec> cases(const trackbed::ParameterSet& params) const override {
        throwFault(params.string("fault"));
        trackbed::CaseSpec only;
        only.id = "faultless";
        return {only};
    }
    void report(const trackbed::ParameterSet&, const std::vector<trackbed::CaseResult>&,
                const std::string&) const override {}
};

class FaultyCoupling final : public trackbed::TrackCoupling,
                             public trackbed::QuasiStaticResponse {
public:
    trackbed::PreparedTrack prepare(const trackbed::CouplingSetup& setup) override {
        const std::string& request = setup.trackFile;
        const std::size_t colon = request.find(':');
        const std::string method = request.substr(0, colon);
        const std::string fault = colon == std::string::npos ? "none" : request.substr(colon + 1);
        if (method == "prepare") {
            throwFault(fault);
        }
        checkFault_ = method == "check" ? fault : "none";
        staticFault_ = method == "static" ? fault : "none";
        trackbed::PreparedTrack prepared;
        prepared.modelStart = -12.5;
        prepared.modelEnd = 12.5;
        prepared.probes = setup.probes;
        prepared.modelHash = "faulty-model";
        return prepared;
    }
    void build(SimTK::MultibodySystem&, SimTK::GeneralForceSubsystem&,
               const trackbed::CoupledTrain&, double, double) override {}
    double initialize(SimTK::State&) const override { return 2.5e-3; }
    void check(const SimTK::State&) const override { throwFault(checkFault_); }
    void sample(const SimTK::State&, trackbed::CouplingSample& out) const override {
        out.time = 0.25;
    }
    trackbed::CouplingSummary summary() const override {
        trackbed::CouplingSummary facts;
        facts.method = "faults on request";
        facts.numbers = {{"faults_n", 5.0}};
        return facts;
    }
    const trackbed::QuasiStaticResponse* quasiStatic() const override { return this; }

    void staticProbeResponse(const std::vector<int>&, const std::vector<double>&,
                             const std::vector<double>& load, std::vector<double>& sigmaZZ,
                             std::vector<double>& uz) const override {
        throwFault(staticFault_);
        sigmaZZ = load;
        uz.assign(load.size(), -1e-3);
    }

private:
    std::string checkFault_ = "none";
    std::string staticFault_ = "none";
};

void registerFaultyPlugin(trackbed::Registry& registry) {
    registry.addScenario<FaultyScenario>("test-faulty", "throws what it is asked to");
    registry.addTrackCoupling<FaultyCoupling>("test-faulty", "throws what it is asked to");
    registry.addTrackCoupling("test-faulty-input", "a coupling whose factory refuses its input",
                              []() -> std::unique_ptr<trackbed::TrackCoupling> {
                                  throw trackbed::InputError(
                                      trackbed::InputLocation{"coupling.toml", 3, "stiffness"},
                                      "-1", "a positive number (N/m)");
                              });
}

} // namespace

TRACKBED_REGISTER_PLUGIN("test-faulty", registerFaultyPlugin)
