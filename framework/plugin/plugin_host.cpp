// PluginHost: see plugin_host.h.
#include "framework/plugin/plugin_host.h"

#include "framework/api/plugin_api.h"

#include <simbody/internal/common.h>

#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <system_error>

namespace fs = std::filesystem;

namespace trackbed {

namespace {

constexpr const char* kPluginPrefix = "libtrackbed_";
constexpr const char* kPluginSuffix = ".so";

std::string absolute(const std::string& file) {
    std::error_code error;
    fs::path path = fs::weakly_canonical(fs::absolute(file, error), error);
    return error ? file : path.string();
}

std::string dlerrorText() {
    const char* text = dlerror();
    return text != nullptr ? text : "unknown dynamic loader error";
}

void requirePluginFile(const std::string& file) {
    std::error_code error;
    if (!fs::exists(file, error)) {
        throw PluginError(file, "no such file");
    }
    if (!fs::is_regular_file(file, error)) {
        throw PluginError(file, "not a regular file");
    }
}

/// Maps the library and asks its entry point for the plugin information.
const trackbed_plugin_info* openPluginInfo(const std::string& file) {
    // RTLD_LOCAL: a plugin's symbols do not resolve other plugins' references.
    // RTLD_NODELETE: the library stays mapped even if someone calls dlclose on it, so code of
    // objects it made (vtables, factories) is never pulled from under them.
    dlerror();
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (handle == nullptr) {
        throw PluginError(file, "cannot be loaded as a shared library: " + dlerrorText());
    }
    dlerror();
    void* symbol = dlsym(handle, TRACKBED_PLUGIN_ENTRY_SYMBOL);
    if (symbol == nullptr) {
        throw PluginError(file, std::string("has no entry point '") +
                                    TRACKBED_PLUGIN_ENTRY_SYMBOL +
                                    "' (is it a trackbed plugin? use TRACKBED_REGISTER_PLUGIN)");
    }
    // POSIX guarantees a data pointer from dlsym converts to a function pointer.
    auto entry = reinterpret_cast<trackbed_plugin_entry_function>(symbol);
    const trackbed_plugin_info* info = entry();
    if (info == nullptr) {
        throw PluginError(file, "its entry point returned no plugin information");
    }
    return info;
}

/// Refuses a plugin built against another trackbed: entry-point generation, API version, size
/// of the plugin information and build tag must all be this host's.
void requireCompatiblePlugin(const std::string& file, const trackbed_plugin_info& info,
                             const std::string& hostTag) {
    // abi_generation is the first member in every generation: read it before anything else,
    // and read nothing else of another generation (its members may lie elsewhere).
    const std::string rebuild = "; rebuild the plugin against this trackbed (find_package(trackbed) "
                                "from this trackbed's install prefix, or in its source tree)";
    if (info.abi_generation != TRACKBED_PLUGIN_ABI_GENERATION) {
        throw PluginError(file, "plugin entry point of generation " +
                                    std::to_string(info.abi_generation) +
                                    " (built against another trackbed), but this trackbed (API "
                                    "version " TRACKBED_PLUGIN_API_VERSION ") reads generation " +
                                    std::to_string(TRACKBED_PLUGIN_ABI_GENERATION) + rebuild);
    }
    const std::string pluginApi = info.api_version != nullptr ? info.api_version : "(none)";
    if (pluginApi != TRACKBED_PLUGIN_API_VERSION) {
        throw PluginError(file, "plugin API version " + pluginApi +
                                    ", but this trackbed's API version is " +
                                    TRACKBED_PLUGIN_API_VERSION +
                                    " (the trackbed version or its framework/api headers "
                                    "differ from those the plugin was built with)" +
                                    rebuild);
    }
    if (info.info_size != sizeof(trackbed_plugin_info)) {
        throw PluginError(file, "plugin information of " + std::to_string(info.info_size) +
                                    " bytes, but this trackbed expects " +
                                    std::to_string(sizeof(trackbed_plugin_info)) + rebuild);
    }
    const std::string pluginTag = info.build_tag != nullptr ? info.build_tag : "(none)";
    if (pluginTag != hostTag) {
        throw PluginError(file, "build tag '" + pluginTag + "' differs from this trackbed's '" +
                                    hostTag +
                                    "'; rebuild the plugin against this trackbed with the same "
                                    "compiler, C++ library settings, Simbody and Eigen");
    }
}

} // namespace

PluginError::PluginError(const std::string& file, const std::string& problem)
    : std::runtime_error("plugin " + file + ": " + problem), file_(file), problem_(problem) {}

PluginHost& PluginHost::instance() {
    static PluginHost host;
    return host;
}

PluginHost::PluginHost() = default;
PluginHost::~PluginHost() = default;

std::string PluginHost::hostApiVersion() { return TRACKBED_PLUGIN_API_VERSION; }

std::string PluginHost::hostBuildTag() {
    // Simbody's version is asked of the library this process runs with; the plugin's comes from
    // the Simbody its build found (TRACKBED_SIMBODY_VERSION). Major.minor is Simbody's SONAME.
    int major = 0;
    int minor = 0;
    int build = 0;
    SimTK_version_simbody(&major, &minor, &build);
    const std::string simbody =
        "simbody-" + std::to_string(major) + "." + std::to_string(minor);
    return std::string(TRACKBED_TAG_TRACKBED) + ";" + TRACKBED_TAG_COMPILER + ";" +
           TRACKBED_TAG_STDLIB + ";" + simbody + ";" + TRACKBED_TAG_EIGEN;
}

void PluginHost::loadAll() { loadAll(pluginSearchPath()); }

void PluginHost::loadAll(const std::vector<SearchDir>& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    searchedPath_ = path;
    // First file of a given name on the path wins, as for PATH: a user's directory overrides.
    std::map<std::string, std::string> loadedByName;
    for (const LoadedPlugin& plugin : plugins_) {
        loadedByName.emplace(fs::path(plugin.file).filename().string(), plugin.file);
    }
    for (const PluginFailure& failure : failures_) {
        loadedByName.emplace(fs::path(failure.file).filename().string(), failure.file);
    }
    for (const FoundFile& found : findFiles(path, kPluginSuffix, kPluginPrefix)) {
        const std::string file = absolute(found.path);
        const std::string fileName = fs::path(file).filename().string();
        auto earlier = loadedByName.find(fileName);
        if (earlier != loadedByName.end()) {
            if (earlier->second != file) {
                shadowed_.push_back(ShadowedPlugin{file, found.origin, earlier->second});
            }
            continue;
        }
        loadedByName.emplace(fileName, file);
        try {
            loadLocked(file, found.origin);
        } catch (const PluginError& error) {
            failures_.push_back(PluginFailure{file, found.origin, error.what()});
            registry_.noteLoadFailure(file, error.problem());
        }
    }
}

LoadedPlugin PluginHost::load(const std::string& file) {
    std::lock_guard<std::mutex> lock(mutex_);
    return loadLocked(absolute(file), "");
}

LoadedPlugin PluginHost::loadLocked(const std::string& file, const std::string& origin) {
    for (const LoadedPlugin& plugin : plugins_) {
        if (plugin.file == file) {
            return plugin;
        }
    }
    requirePluginFile(file);
    const trackbed_plugin_info* info = openPluginInfo(file);
    requireCompatiblePlugin(file, *info, hostBuildTag());
    const std::string name =
        info->name != nullptr && info->name[0] != '\0' ? info->name : fs::path(file).stem().string();
    if (info->register_plugin == nullptr) {
        throw PluginError(file, "plugin '" + name + "' has no register function");
    }

    std::array<char, 2048> message{};
    registry_.beginPlugin(name, file);
    const int status = info->register_plugin(&registry_, message.data(), message.size());
    registry_.endPlugin();
    if (status != 0) {
        registry_.discardPlugin(file);
        message.back() = '\0'; // whatever the plugin wrote, read no further than the buffer
        throw PluginError(file, "plugin '" + name + "' failed to register: " +
                                    (message[0] != '\0' ? message.data() : "no reason given"));
    }

    // Both texts are non-null here: requireCompatiblePlugin found them equal to the host's.
    plugins_.push_back(LoadedPlugin{name, file, origin, info->api_version, info->build_tag});
    return plugins_.back();
}

} // namespace trackbed
