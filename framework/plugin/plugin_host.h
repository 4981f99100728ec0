// PluginHost: finds, checks and loads trackbed plugins and owns the Registry they fill.
//
//   trackbed::PluginHost& host = trackbed::PluginHost::instance();
//   host.loadAll();                                   // every plugin on pluginSearchPath()
//   auto scenario = host.registry().makeScenario("my-study");
//
// Loading one file (load()):
//   dlopen(RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE) → dlsym("trackbed_plugin_entry") → call it →
//   check abi_generation, api_version, info_size, then build_tag → register_plugin(&registry, …).
// Every failure is a PluginError whose message names the file and what was wrong (with both
// values for a version or build-tag mismatch); nothing of a refused plugin is called after
// the failed check, and registrations of a plugin whose register failed are removed.
// Libraries are never unloaded (RTLD_NODELETE, no dlclose): objects and factories a plugin
// made stay valid until the process ends.
//
// Thread safety: load()/loadAll() lock the host; use the registry from several threads only
// after loading has finished.
#pragma once

#include "framework/api/registry.h"
#include "framework/plugin/search_paths.h"

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace trackbed {

/// A plugin that could not be loaded; what() names the file.
class PluginError : public std::runtime_error {
public:
    PluginError(const std::string& file, const std::string& problem);
    const std::string& file() const { return file_; }
    const std::string& problem() const { return problem_; }

private:
    std::string file_;
    std::string problem_;
};

struct LoadedPlugin {
    std::string name;     ///< as the plugin calls itself
    std::string file;     ///< absolute path
    std::string origin;   ///< the search directory's origin ("" when loaded by file)
    std::string apiVersion; ///< TRACKBED_PLUGIN_API_VERSION the plugin was built with
    std::string buildTag;
};

struct PluginFailure {
    std::string file;
    std::string origin;
    std::string message; ///< the PluginError's what()
};

/// A plugin file not loaded because one of the same file name was loaded earlier on the path.
struct ShadowedPlugin {
    std::string file;
    std::string origin;
    std::string loadedFile;
};

class PluginHost {
public:
    /// The process-wide host. Nothing is loaded until loadAll() or load().
    static PluginHost& instance();

    /// A host of its own (tests, tools), with an empty registry.
    PluginHost();
    /// Does not unload anything.
    ~PluginHost();
    PluginHost(const PluginHost&) = delete;
    PluginHost& operator=(const PluginHost&) = delete;

    /// The build tag this host accepts (see build_tag.h).
    static std::string hostBuildTag();
    /// The API version this host accepts ("<trackbed version>+<API header hash>").
    static std::string hostApiVersion();

    /// Loads every libtrackbed_*.so in pluginSearchPath(). A failing plugin does not stop the
    /// others: it is recorded in failures() (and in the registry, for lookup errors). Safe to
    /// call more than once: a file already loaded is not loaded again.
    void loadAll();
    /// As loadAll(), over the given directories.
    void loadAll(const std::vector<SearchDir>& path);
    /// Loads one plugin file. Throws PluginError naming the file on any problem.
    LoadedPlugin load(const std::string& file);

    Registry& registry() { return registry_; }
    const Registry& registry() const { return registry_; }
    const std::vector<LoadedPlugin>& plugins() const { return plugins_; }
    const std::vector<PluginFailure>& failures() const { return failures_; }
    const std::vector<ShadowedPlugin>& shadowed() const { return shadowed_; }
    /// The directories the last loadAll() searched.
    const std::vector<SearchDir>& searchedPath() const { return searchedPath_; }

private:
    LoadedPlugin loadLocked(const std::string& file, const std::string& origin);

    mutable std::mutex mutex_;
    Registry registry_;
    std::vector<LoadedPlugin> plugins_;
    std::vector<PluginFailure> failures_;
    std::vector<ShadowedPlugin> shadowed_;
    std::vector<SearchDir> searchedPath_;
};

} // namespace trackbed
