// The plugin boundary's error rule: an exception thrown in plugin code is caught on the plugin's
// side and crosses as a code and plain strings (framework/api/boundary_status.h); the host
// throws its own InputError, NumericalError or std::runtime_error with the plugin's message,
// naming the plugin and the call. Against the real test plugin test_faulty
// (faulty_plugin.cpp), for a scenario method, coupling methods, a capability and a factory;
// and the two halves (callGuarded, throwIfFailed) on their own.
#include "common/input_error.h"
#include "framework/api/boundary_status.h"
#include "framework/api/scenario.h"
#include "framework/api/scenario_port.h"
#include "framework/api/track_coupling.h"
#include "framework/plugin/boundary_error.h"
#include "framework/plugin/plugin_host.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

using namespace trackbed;

namespace {

// Which host exception a call ended with, and its message.
struct Outcome {
    std::string kind; // "none", "input", "numerical", "runtime", "other"
    std::string message;
};

Outcome outcomeOf(const std::function<void()>& call) {
    try {
        call();
    } catch (const InputError& error) {
        return {"input", error.what()};
    } catch (const NumericalError& error) {
        return {"numerical", error.what()};
    } catch (const std::runtime_error& error) {
        return {"runtime", error.what()};
    } catch (...) {
        return {"other", ""};
    }
    return {"none", ""};
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// One host with the faulty plugin loaded, for every test here.
PluginHost& faultyHost() {
    static PluginHost host;
    static const LoadedPlugin plugin =
        host.load(std::string(BOUNDARY_PLUGIN_DIR) + "/libtrackbed_test_faulty.so");
    (void)plugin;
    return host;
}

std::string faultyFile() { return faultyHost().plugins().front().file; }

// The faults and what the host must make of each: kind and the plugin's own words.
struct Fault {
    const char* name;
    const char* kind;
    const char* words;
};
const Fault kFaults[] = {
    {"input", "input", "faults.toml:12: fault = \"input\": expected a fault the test asks for"},
    {"input-message", "input", "faults.toml: a complete input message from the plugin"},
    {"numerical", "numerical", "deliberate numerical fault at t = 0.5 s, x = 3 m"},
    {"std", "runtime", "deliberate std::out_of_range from the plugin"},
    {"other", "runtime", "an exception that is not a std::exception"},
};

void expectReported(const Outcome& outcome, const Fault& fault, const std::string& implementation,
                    const std::string& call) {
    EXPECT_EQ(outcome.kind, fault.kind) << fault.name << ": " << outcome.message;
    EXPECT_TRUE(contains(outcome.message, fault.words)) << fault.name << ": " << outcome.message;
    EXPECT_TRUE(contains(outcome.message, implementation)) << outcome.message;
    EXPECT_TRUE(contains(outcome.message, "plugin 'test-faulty'")) << outcome.message;
    EXPECT_TRUE(contains(outcome.message, faultyFile())) << outcome.message;
    EXPECT_TRUE(contains(outcome.message, "in " + call + "()")) << outcome.message;
}

} // namespace

TEST(PluginBoundary, AScenarioMethodsFaultsReachTheHostWithTheirKindNamingThePlugin) {
    std::unique_ptr<Scenario> scenario = faultyHost().registry().makeScenario("test-faulty");
    EXPECT_EQ(scenario->description(), "throws what it is asked to");
    for (const Fault& fault : kFaults) {
        ParameterSet params(scenario->parameters());
        params.set("fault", fault.name, "test");
        expectReported(outcomeOf([&] { scenario->cases(params); }), fault,
                       "scenario 'test-faulty'", "cases");
    }
    // Without a fault the call returns the plugin's result.
    ParameterSet params(scenario->parameters());
    const auto cases = scenario->cases(params);
    ASSERT_EQ(cases.size(), 1u);
    EXPECT_EQ(cases.front().id, "faultless");
}

TEST(PluginBoundary, ACouplingMethodsFaultsReachTheHostWithTheirKindNamingThePlugin) {
    for (const Fault& fault : kFaults) {
        std::unique_ptr<TrackCoupling> coupling =
            faultyHost().registry().makeTrackCoupling("test-faulty");
        CouplingSetup setup;
        setup.trackFile = std::string("prepare:") + fault.name;
        expectReported(outcomeOf([&] { coupling->prepare(setup); }), fault,
                       "track-coupling 'test-faulty'", "prepare");
    }
    // check() is where a run's numerical trouble is reported.
    for (const Fault& fault : kFaults) {
        std::unique_ptr<TrackCoupling> coupling =
            faultyHost().registry().makeTrackCoupling("test-faulty");
        CouplingSetup setup;
        setup.trackFile = std::string("check:") + fault.name;
        ASSERT_EQ(outcomeOf([&] { coupling->prepare(setup); }).kind, "none");
        const SimTK::State state;
        expectReported(outcomeOf([&] { coupling->check(state); }), fault,
                       "track-coupling 'test-faulty'", "check");
    }
}

TEST(PluginBoundary, ACapabilitysFaultsReachTheHostWithTheirKindNamingThePlugin) {
    for (const Fault& fault : kFaults) {
        std::unique_ptr<TrackCoupling> coupling =
            faultyHost().registry().makeTrackCoupling("test-faulty");
        CouplingSetup setup;
        setup.trackFile = std::string("static:") + fault.name;
        coupling->prepare(setup);
        const QuasiStaticResponse* quasiStatic = coupling->quasiStatic();
        ASSERT_NE(quasiStatic, nullptr);
        std::vector<double> sigma;
        std::vector<double> uz;
        expectReported(outcomeOf([&] {
                           quasiStatic->staticProbeResponse({0}, {0.0}, {1e5}, sigma, uz);
                       }),
                       fault, "track-coupling 'test-faulty'",
                       "quasiStatic()->staticProbeResponse");
    }
}

TEST(PluginBoundary, ACouplingsResultsCrossUnchanged) {
    std::unique_ptr<TrackCoupling> coupling =
        faultyHost().registry().makeTrackCoupling("test-faulty");
    CouplingSetup setup;
    setup.probes = {ProbeSpec{0.7, 0.75, 2.0, "rail seat"}};
    const PreparedTrack prepared = coupling->prepare(setup);
    ASSERT_EQ(prepared.probes.size(), 1u);
    EXPECT_EQ(prepared.probes.front().label, "rail seat");
    EXPECT_EQ(prepared.modelStart, -12.5);
    EXPECT_EQ(prepared.modelEnd, 12.5);
    EXPECT_EQ(prepared.modelHash, "faulty-model");
    SimTK::State state;
    EXPECT_EQ(coupling->initialize(state), 2.5e-3);
    CouplingSample sample;
    coupling->sample(state, sample);
    EXPECT_EQ(sample.time, 0.25);
    const CouplingSummary facts = coupling->summary();
    EXPECT_EQ(facts.method, "faults on request");
    ASSERT_EQ(facts.numbers.size(), 1u);
    EXPECT_EQ(facts.numbers.front().second, 5.0);
    // The capability the plugin has is offered (by the proxy), the one it lacks is not.
    ASSERT_NE(coupling->quasiStatic(), nullptr);
    std::vector<double> sigma;
    std::vector<double> uz;
    coupling->quasiStatic()->staticProbeResponse({0, 1}, {0.0, 0.6}, {1e5, 2e5}, sigma, uz);
    EXPECT_EQ(sigma, (std::vector<double>{1e5, 2e5}));
    EXPECT_EQ(uz.size(), 2u);
    EXPECT_EQ(coupling->secondOrderStates(), nullptr);
    EXPECT_EQ(coupling->linearBlockBounds().maxFrequency, 0.0); // TrackCoupling's default
}

TEST(PluginBoundary, AFactorysInputErrorStaysAnInputErrorNamingThePlugin) {
    const Outcome outcome =
        outcomeOf([] { faultyHost().registry().makeTrackCoupling("test-faulty-input"); });
    EXPECT_EQ(outcome.kind, "input") << outcome.message;
    EXPECT_TRUE(contains(outcome.message,
                         "coupling.toml:3: stiffness = -1: expected a positive number (N/m)"))
        << outcome.message;
    EXPECT_TRUE(contains(outcome.message, "track-coupling 'test-faulty-input'")) << outcome.message;
    EXPECT_TRUE(contains(outcome.message, "could not be made")) << outcome.message;
    EXPECT_TRUE(contains(outcome.message, faultyFile())) << outcome.message;
}

// The plugin half on its own: every kind becomes a code, an input error keeps its parts.
TEST(PluginBoundary, CallGuardedTurnsEachKindIntoACode) {
    const BoundaryStatus ok = callGuarded([] {});
    EXPECT_TRUE(ok.ok());
    EXPECT_TRUE(ok.message.empty());

    const BoundaryStatus input = callGuarded([] {
        throw InputError(InputLocation{"track.toml", 7, "ballast.thickness"}, "-0.3",
                         "a thickness > 0 (m)");
    });
    EXPECT_EQ(input.code, BoundaryCode::InputError);
    EXPECT_EQ(input.message, "track.toml:7: ballast.thickness = -0.3: expected a thickness > 0 (m)");
    EXPECT_TRUE(input.inputParts);
    EXPECT_EQ(input.file, "track.toml");
    EXPECT_EQ(input.line, "7");
    EXPECT_EQ(input.key, "ballast.thickness");
    EXPECT_EQ(input.value, "-0.3");
    EXPECT_EQ(input.expected, "a thickness > 0 (m)");

    const BoundaryStatus whole = callGuarded([] { throw InputError("a whole message"); });
    EXPECT_EQ(whole.code, BoundaryCode::InputError);
    EXPECT_FALSE(whole.inputParts);
    EXPECT_EQ(whole.message, "a whole message");

    EXPECT_EQ(callGuarded([] { throw NumericalError("nan"); }).code, BoundaryCode::NumericalError);
    EXPECT_EQ(callGuarded([] { throw std::logic_error("bug"); }).code, BoundaryCode::Failure);
    const BoundaryStatus other = callGuarded([] { throw 3.5; });
    EXPECT_EQ(other.code, BoundaryCode::Failure);
    EXPECT_EQ(other.message, "an exception that is not a std::exception");
}

// The host half on its own: the code chooses the exception; the message is context first.
TEST(PluginBoundary, ThrowIfFailedThrowsTheHostsOwnKind) {
    EXPECT_NO_THROW(throwIfFailed(BoundaryStatus{}, "anything"));

    BoundaryStatus input;
    input.code = BoundaryCode::InputError;
    input.message = "text the host does not use when the parts are there";
    input.inputParts = true;
    input.file = "p.toml";
    input.line = "4";
    input.key = "speeds";
    input.value = "3";
    input.expected = "speeds of at least 5 km/h";
    const Outcome fromParts = outcomeOf([&] { throwIfFailed(input, "scenario 's', in cases()"); });
    EXPECT_EQ(fromParts.kind, "input");
    EXPECT_EQ(fromParts.message,
              "scenario 's', in cases(): p.toml:4: speeds = 3: expected speeds of at least 5 km/h");

    BoundaryStatus numerical;
    numerical.code = BoundaryCode::NumericalError;
    numerical.message = "NaN";
    const Outcome n = outcomeOf([&] { throwIfFailed(numerical, "c"); });
    EXPECT_EQ(n.kind, "numerical");
    EXPECT_EQ(n.message, "c: NaN");

    BoundaryStatus unknown;
    unknown.code = static_cast<BoundaryCode>(17); // not a code this host knows: a failure
    unknown.message = "?";
    EXPECT_EQ(outcomeOf([&] { throwIfFailed(unknown, "c"); }).kind, "runtime");
}
