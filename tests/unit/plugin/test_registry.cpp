// Registry: names, duplicates, lookups and their error messages, without any plugin.
#include "framework/api/registry.h"

#include "common/input_error.h"
#include "framework/api/scenario.h"
#include "framework/api/track_coupling.h"

#include <gtest/gtest.h>

#include <stdexcept>

using trackbed::Registry;

namespace {

class EmptyScenario final : public trackbed::Scenario {
public:
    std::string description() const override { return "empty"; }
    std::vector<trackbed::ParameterSpec> parameters() const override { return {}; }
    std::vector<trackbed::CaseSpec> cases(const trackbed::ParameterSet&) const override {
        return {};
    }
    void report(const trackbed::ParameterSet&, const std::vector<trackbed::CaseResult>&,
                const std::string&) const override {}
};

trackbed::ScenarioFactory emptyFactory() {
    return [] { return std::make_unique<EmptyScenario>(); };
}

} // namespace

TEST(Registry, MakesWhatWasRegistered) {
    Registry registry;
    registry.addScenario("alpha", "first", emptyFactory());
    registry.addScenario("beta-2_x", "second", emptyFactory());
    EXPECT_EQ(registry.makeScenario("alpha")->description(), "empty");
    EXPECT_EQ(registry.scenarioNames(), (std::vector<std::string>{"alpha", "beta-2_x"}));
    EXPECT_TRUE(registry.trackCouplingNames().empty());
    EXPECT_EQ(registry.entries().front().pluginName, "built-in");
}

TEST(Registry, AnUnknownNameIsAnInputErrorListingTheKnownOnes) {
    Registry registry;
    registry.addScenario("alpha", "", emptyFactory());
    registry.addScenario("beta", "", emptyFactory());
    try {
        registry.makeScenario("gamma");
        FAIL() << "an unknown scenario was made";
    } catch (const trackbed::InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("gamma"), std::string::npos) << message;
        EXPECT_NE(message.find("alpha, beta"), std::string::npos) << message;
    }
    EXPECT_THROW(registry.makeTrackCoupling("alpha"), trackbed::InputError);
}

TEST(Registry, RefusesBadAndDuplicateNamesAndEmptyFactories) {
    Registry registry;
    EXPECT_THROW(registry.addScenario("", "", emptyFactory()), std::invalid_argument);
    EXPECT_THROW(registry.addScenario("Has Space", "", emptyFactory()), std::invalid_argument);
    EXPECT_THROW(registry.addScenario("ok", "", trackbed::ScenarioFactory{}),
                 std::invalid_argument);
    registry.beginPlugin("first-plugin", "/plugins/libtrackbed_first.so");
    registry.addScenario("taken", "", emptyFactory());
    registry.endPlugin();
    try {
        registry.addScenario("taken", "", emptyFactory());
        FAIL() << "a duplicate name was accepted";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("/plugins/libtrackbed_first.so"),
                  std::string::npos)
            << error.what();
    }
    // Scenarios and track couplings are separate name spaces.
    EXPECT_NO_THROW(registry.addTrackCoupling("taken", "", [] {
        return std::unique_ptr<trackbed::TrackCoupling>();
    }));
}

TEST(Registry, AFactoryReturningNothingIsAnErrorNamingThePlugin) {
    Registry registry;
    registry.beginPlugin("lazy", "/plugins/libtrackbed_lazy.so");
    registry.addScenario("nothing", "", [] { return std::unique_ptr<trackbed::Scenario>(); });
    registry.endPlugin();
    try {
        registry.makeScenario("nothing");
        FAIL() << "a null scenario was returned";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find("libtrackbed_lazy.so"), std::string::npos)
            << error.what();
    }
}

TEST(Registry, DiscardPluginRemovesOnlyThatPluginsEntries) {
    Registry registry;
    registry.addScenario("kept", "", emptyFactory());
    registry.beginPlugin("gone", "/plugins/libtrackbed_gone.so");
    registry.addScenario("dropped", "", emptyFactory());
    registry.endPlugin();
    registry.discardPlugin("/plugins/libtrackbed_gone.so");
    EXPECT_EQ(registry.scenarioNames(), std::vector<std::string>{"kept"});
}
