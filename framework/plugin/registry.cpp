// Registry: see registry.h.
#include "framework/api/registry.h"

#include "common/input_error.h"
#include "framework/plugin/boundary_error.h"
#include "framework/plugin/scenario_proxy.h"
#include "framework/plugin/track_coupling_proxy.h"

#include <algorithm>
#include <cassert>
#include <map>
#include <stdexcept>

namespace trackbed {

const char* toString(RegistryKind kind) {
    switch (kind) {
    case RegistryKind::Scenario:
        return "scenario";
    case RegistryKind::TrackCoupling:
        return "track-coupling";
    }
    return "unknown";
}

namespace {

constexpr const char* kBuiltIn = "built-in";

// Names appear on the command line and in folder names, so keep them to a safe alphabet.
bool isValidName(const std::string& name) {
    if (name.empty()) {
        return false;
    }
    return std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    });
}

std::string origin(const RegistryEntry& entry) {
    if (entry.pluginFile.empty()) {
        return entry.pluginName;
    }
    return "plugin '" + entry.pluginName + "' (" + entry.pluginFile + ")";
}

template <class Factory> struct Registered {
    RegistryEntry entry;
    Factory factory;
};

template <class Factory>
void add(std::map<std::string, Registered<Factory>>& table, RegistryKind kind,
         const std::string& name, const std::string& help, Factory factory,
         const std::string& pluginName, const std::string& pluginFile) {
    const std::string what = toString(kind);
    if (!isValidName(name)) {
        throw std::invalid_argument(what + " name '" + name +
                                    "' is not valid: expected lower-case letters, digits, "
                                    "'-' and '_'");
    }
    if (!factory) {
        throw std::invalid_argument(what + " '" + name + "' was registered without a factory");
    }
    auto found = table.find(name);
    if (found != table.end()) {
        throw std::invalid_argument(what + " '" + name + "' is registered twice: first by " +
                                    origin(found->second.entry));
    }
    Registered<Factory> registered;
    registered.entry = RegistryEntry{name, kind, help, pluginName, pluginFile};
    registered.factory = std::move(factory);
    table.emplace(name, std::move(registered));
}

template <class Factory>
std::vector<std::string> namesOf(const std::map<std::string, Registered<Factory>>& table) {
    std::vector<std::string> names;
    for (const auto& [name, registered] : table) {
        names.push_back(name);
    }
    return names;
}

std::string joined(const std::vector<std::string>& names) {
    if (names.empty()) {
        return "(none registered)";
    }
    std::string text;
    for (const std::string& name : names) {
        text += (text.empty() ? "" : ", ") + name;
    }
    return text;
}

} // namespace

struct Registry::Impl {
    std::map<std::string, Registered<ScenarioPortFactory>> scenarios;
    std::map<std::string, Registered<TrackCouplingPortFactory>> couplings;
    std::string currentPluginName = kBuiltIn;
    std::string currentPluginFile;
    std::vector<std::pair<std::string, std::string>> loadFailures; // file, message

    // The plugin's factory makes a port (catching on its side); the caller gets a Proxy of the
    // port, whose errors start with what it is and where it came from.
    template <class Proxy, class Factory>
    std::unique_ptr<Proxy> make(const std::map<std::string, Registered<Factory>>& table,
                                RegistryKind kind, const std::string& key,
                                const std::string& name) const {
        auto found = table.find(name);
        if (found == table.end()) {
            std::string expected = "one of the registered names: " + joined(namesOf(table));
            if (!loadFailures.empty()) {
                expected += " (" + std::to_string(loadFailures.size()) +
                            " plugin(s) failed to load; first: " + loadFailures.front().first +
                            ": " + loadFailures.front().second + ")";
            }
            throw InputError(InputLocation{"command line", 0, key}, name, expected);
        }
        const Registered<Factory>& registered = found->second;
        const std::string described =
            std::string(toString(kind)) + " '" + name + "' of " + origin(registered.entry);
        BoundaryStatus status;
        auto port = registered.factory(status);
        throwIfFailed(status, described + " could not be made");
        if (!port) {
            throw std::runtime_error(described + ": its factory returned nothing");
        }
        return std::make_unique<Proxy>(std::move(port), described);
    }
};

Registry::Registry() : impl_(std::make_unique<Impl>()) {}
Registry::~Registry() = default;

void Registry::addScenarioPort(const std::string& name, const std::string& help,
                               ScenarioPortFactory factory) {
    add(impl_->scenarios, RegistryKind::Scenario, name, help, std::move(factory),
        impl_->currentPluginName, impl_->currentPluginFile);
}

void Registry::addTrackCouplingPort(const std::string& name, const std::string& help,
                                    TrackCouplingPortFactory factory) {
    add(impl_->couplings, RegistryKind::TrackCoupling, name, help, std::move(factory),
        impl_->currentPluginName, impl_->currentPluginFile);
}

bool Registry::hasScenario(const std::string& name) const {
    return impl_->scenarios.count(name) != 0;
}

bool Registry::hasTrackCoupling(const std::string& name) const {
    return impl_->couplings.count(name) != 0;
}

std::unique_ptr<Scenario> Registry::makeScenario(const std::string& name) const {
    return impl_->make<ScenarioProxy>(impl_->scenarios, RegistryKind::Scenario, "scenario", name);
}

std::unique_ptr<TrackCoupling> Registry::makeTrackCoupling(const std::string& name) const {
    return impl_->make<TrackCouplingProxy>(impl_->couplings, RegistryKind::TrackCoupling,
                                           "track coupling", name);
}

std::vector<RegistryEntry> Registry::entries() const {
    std::vector<RegistryEntry> all;
    for (const auto& [name, registered] : impl_->scenarios) {
        all.push_back(registered.entry);
    }
    for (const auto& [name, registered] : impl_->couplings) {
        all.push_back(registered.entry);
    }
    return all;
}

std::vector<std::string> Registry::scenarioNames() const { return namesOf(impl_->scenarios); }

std::vector<std::string> Registry::trackCouplingNames() const {
    return namesOf(impl_->couplings);
}

void Registry::beginPlugin(const std::string& pluginName, const std::string& pluginFile) {
    assert(impl_->currentPluginFile.empty() && "beginPlugin() without endPlugin()");
    impl_->currentPluginName = pluginName;
    impl_->currentPluginFile = pluginFile;
}

void Registry::endPlugin() {
    impl_->currentPluginName = kBuiltIn;
    impl_->currentPluginFile.clear();
}

void Registry::discardPlugin(const std::string& pluginFile) {
    auto erase = [&pluginFile](auto& table) {
        for (auto it = table.begin(); it != table.end();) {
            it = it->second.entry.pluginFile == pluginFile ? table.erase(it) : std::next(it);
        }
    };
    erase(impl_->scenarios);
    erase(impl_->couplings);
}

void Registry::noteLoadFailure(const std::string& pluginFile, const std::string& message) {
    impl_->loadFailures.emplace_back(pluginFile, message);
}

} // namespace trackbed
