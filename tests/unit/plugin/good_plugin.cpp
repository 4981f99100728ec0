// Test plugin: registers one trivial scenario and one trivial track coupling, as a real
// plugin would (one registration function, TRACKBED_REGISTER_PLUGIN at the foot).
#include "framework/api/scenario.h"
#include "framework/api/track_coupling.h"
#include "framework/plugin/plugin_api.h"

#include <memory>

namespace {

class TrivialScenario final : public trackbed::Scenario {
public:
    std::string description() const override { return "one case of nothing"; }
    std::vector<trackbed::ParameterSpec> parameters() const override { return {}; }
    std::vector<trackbed::CaseSpec> cases(const trackbed::ParameterSet&) const override {
        trackbed::CaseSpec only;
        only.id = "trivial-case";
        return {only};
    }
    void report(const trackbed::ParameterSet&, const std::vector<trackbed::CaseResult>&,
                const std::string&) const override {}
};

class TrivialCoupling final : public trackbed::TrackCoupling {
public:
    void build(SimTK::MultibodySystem&, SimTK::GeneralForceSubsystem&,
               const trackbed::vehicles::TrainModel&, const trackbed::CouplingSetup&) override {}
    void initialize(SimTK::State&) const override {}
    void sample(const SimTK::State&, trackbed::CouplingSample&) const override {}
    void check(const SimTK::State&) const override {}
    std::vector<trackbed::ProbeSpec> probes() const override { return {}; }
    std::string trackModelHash() const override { return "none"; }
    double trackStart() const override { return 0.0; }
    double trackEnd() const override { return 1.0; }
};

void registerGoodPlugin(trackbed::Registry& registry) {
    registry.addScenario("test-trivial", "a scenario with one empty case",
                         [] { return std::make_unique<TrivialScenario>(); });
    registry.addTrackCoupling("test-rigid", "a coupling that adds nothing",
                              [] { return std::make_unique<TrivialCoupling>(); });
}

} // namespace

TRACKBED_REGISTER_PLUGIN("test-good", registerGoodPlugin)
