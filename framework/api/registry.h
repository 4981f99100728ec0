// Registry: the named implementations that plugins provide — scenarios and track couplings —
// and the factories that make them. Plugins fill it from their entry point (plugin_api.h);
// the run loop asks it for objects by name: `host.registry().makeScenario("my-study")`.
//
// The boundary: addScenario / addTrackCoupling are templates, so they are compiled in the
// plugin that calls them. They wrap the plugin's factory, and every object it makes, in a port
// (scenario_port.h, track_coupling_port.h) whose methods catch every exception on the plugin's
// side and return a BoundaryStatus. make…() hands the caller a host-side proxy of the same
// interface that throws the host's own InputError, NumericalError or std::runtime_error, naming
// the plugin (framework/plugin/boundary_error.h). No exception crosses between plugin and host.
//
// Ownership and lifetime: the registry owns the factories; each make…() call returns a new
// object that the caller owns. Factory code lives in the plugin library, which the host never
// unloads, so factories and the objects they made stay valid for the whole process.
// Thread safety: filled by one thread while plugins load; after that, const use from any
// number of threads is safe (make…() only reads the registry).
#pragma once

#include "framework/api/boundary_status.h"
#include "framework/api/scenario_port.h"
#include "framework/api/track_coupling_port.h"

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace trackbed {

/// What a plugin may register: any callable that returns a new object (or nothing, an error).
using ScenarioFactory = std::function<std::unique_ptr<Scenario>()>;
using TrackCouplingFactory = std::function<std::unique_ptr<TrackCoupling>()>;

/// What the registry keeps: a factory compiled in the plugin that makes a port and reports how
/// that went in `status` (a factory that throws gives no port and a failed status).
using ScenarioPortFactory = std::function<std::unique_ptr<ScenarioPort>(BoundaryStatus& status)>;
using TrackCouplingPortFactory =
    std::function<std::unique_ptr<TrackCouplingPort>(BoundaryStatus& status)>;

namespace registry_detail {

template <class T> struct IsStdFunction : std::false_type {};
template <class Signature> struct IsStdFunction<std::function<Signature>> : std::true_type {};

/// Wraps `factory` (instantiated, like everything here, in the registering translation unit):
/// the object it makes goes into an Adapter, and whatever it throws into the status. An empty
/// std::function or null pointer gives an empty port factory, which the registry refuses.
template <class Adapter, class Port, class Interface, class Factory>
std::function<std::unique_ptr<Port>(BoundaryStatus&)> portFactory(Factory factory) {
    if constexpr (std::is_pointer_v<Factory> || IsStdFunction<Factory>::value) {
        if (!factory) {
            return {};
        }
    }
    return [factory = std::move(factory)](BoundaryStatus& status) noexcept {
        std::unique_ptr<Port> port;
        status = callGuarded([&] {
            std::unique_ptr<Interface> object = factory();
            if (object) {
                port = std::make_unique<Adapter>(std::move(object));
            }
        });
        return port;
    };
}

} // namespace registry_detail

enum class RegistryKind { Scenario, TrackCoupling };

/// "scenario" or "track-coupling".
const char* toString(RegistryKind kind);

/// One registered implementation, as `trackbed list` shows it.
struct RegistryEntry {
    std::string name;
    RegistryKind kind = RegistryKind::Scenario;
    std::string help;
    std::string pluginName; ///< the plugin's name ("built-in" when the host itself registered)
    std::string pluginFile; ///< absolute path of the plugin library ("" when built in)
};

class Registry {
public:
    Registry();
    ~Registry();
    Registry(const Registry&) = delete;
    Registry& operator=(const Registry&) = delete;

    // --- called by plugins (from their register function) ----------------------------------

    /// Registers a scenario made by `factory`, a callable returning std::unique_ptr<Scenario>
    /// (or of a class derived from it). `name`: lower-case letters, digits, '-' and '_', unique
    /// among scenarios. Throws std::invalid_argument for a bad or duplicate name (naming the
    /// plugin that registered it first) or an empty factory.
    template <class Factory>
    void addScenario(const std::string& name, const std::string& help, Factory factory) {
        addScenarioPort(name, help,
                        registry_detail::portFactory<ScenarioAdapter, ScenarioPort, Scenario>(
                            std::move(factory)));
    }
    /// Registers a scenario of class ScenarioType, made by its default constructor:
    /// `registry.addScenario<MyStudy>("my-study", "what it runs")`.
    template <class ScenarioType>
    void addScenario(const std::string& name, const std::string& help) {
        static_assert(std::is_base_of_v<Scenario, ScenarioType>, "not a trackbed::Scenario");
        addScenario(name, help, [] { return std::make_unique<ScenarioType>(); });
    }
    /// Registers a track coupling; same rules as addScenario, separate name space.
    template <class Factory>
    void addTrackCoupling(const std::string& name, const std::string& help, Factory factory) {
        addTrackCouplingPort(
            name, help,
            registry_detail::portFactory<TrackCouplingAdapter, TrackCouplingPort, TrackCoupling>(
                std::move(factory)));
    }
    template <class CouplingType>
    void addTrackCoupling(const std::string& name, const std::string& help) {
        static_assert(std::is_base_of_v<TrackCoupling, CouplingType>,
                      "not a trackbed::TrackCoupling");
        addTrackCoupling(name, help, [] { return std::make_unique<CouplingType>(); });
    }

    /// What the templates above call, with the factory already wrapped in the plugin.
    void addScenarioPort(const std::string& name, const std::string& help,
                         ScenarioPortFactory factory);
    void addTrackCouplingPort(const std::string& name, const std::string& help,
                              TrackCouplingPortFactory factory);

    // --- lookups -----------------------------------------------------------------------------

    bool hasScenario(const std::string& name) const;
    bool hasTrackCoupling(const std::string& name) const;
    /// A new scenario (a proxy whose errors name the plugin). Throws InputError (key
    /// "scenario") listing the known names when `name` is not registered; when its factory
    /// fails, the host's exception of the kind the factory threw, naming the plugin.
    std::unique_ptr<Scenario> makeScenario(const std::string& name) const;
    /// A new track coupling; errors as makeScenario (key "track coupling").
    std::unique_ptr<TrackCoupling> makeTrackCoupling(const std::string& name) const;

    /// Every registration, sorted by kind then name.
    std::vector<RegistryEntry> entries() const;
    std::vector<std::string> scenarioNames() const;
    std::vector<std::string> trackCouplingNames() const;

    // --- called by the host ------------------------------------------------------------------

    /// Registrations from now on are attributed to this plugin (until endPlugin()).
    void beginPlugin(const std::string& pluginName, const std::string& pluginFile);
    void endPlugin();
    /// Removes every registration made by the plugin at `pluginFile` (its register failed).
    void discardPlugin(const std::string& pluginFile);
    /// Remembers a plugin that could not be loaded, so a failed lookup can say so.
    void noteLoadFailure(const std::string& pluginFile, const std::string& message);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace trackbed
