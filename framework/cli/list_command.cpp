// `trackbed list [--json]`: what this trackbed can run and where it found it — the plugins
// (and those it refused, with why), their scenarios and track couplings, the vehicle
// descriptions (*.urdf) and the track descriptions (*.toml) on their search paths.
#include "framework/cli/commands.h"

#include "framework/plugin/plugin_host.h"
#include "framework/plugin/search_paths.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace trackbed::cli {

namespace {

nlohmann::json toJson(const std::vector<SearchDir>& path) {
    nlohmann::json dirs = nlohmann::json::array();
    for (const SearchDir& dir : path) {
        dirs.push_back({{"path", dir.path}, {"origin", dir.origin}, {"exists", dir.exists}});
    }
    return dirs;
}

nlohmann::json toJson(const std::vector<FoundFile>& files) {
    nlohmann::json list = nlohmann::json::array();
    for (const FoundFile& file : files) {
        list.push_back({{"name", file.name},
                        {"path", file.path},
                        {"origin", file.origin},
                        {"shadowed", file.shadowed}});
    }
    return list;
}

nlohmann::json listingJson(const PluginHost& host, const std::vector<SearchDir>& vehiclePath,
                           const std::vector<FoundFile>& vehicles,
                           const std::vector<SearchDir>& trackPath,
                           const std::vector<FoundFile>& tracks) {
    nlohmann::json plugins = nlohmann::json::array();
    for (const LoadedPlugin& plugin : host.plugins()) {
        plugins.push_back({{"name", plugin.name},
                           {"file", plugin.file},
                           {"origin", plugin.origin},
                           {"api_version", plugin.apiVersion},
                           {"build_tag", plugin.buildTag}});
    }
    nlohmann::json refused = nlohmann::json::array();
    for (const PluginFailure& failure : host.failures()) {
        refused.push_back(
            {{"file", failure.file}, {"origin", failure.origin}, {"error", failure.message}});
    }
    nlohmann::json shadowed = nlohmann::json::array();
    for (const ShadowedPlugin& plugin : host.shadowed()) {
        shadowed.push_back({{"file", plugin.file},
                            {"origin", plugin.origin},
                            {"shadowed_by", plugin.loadedFile}});
    }
    nlohmann::json scenarios = nlohmann::json::array();
    nlohmann::json couplings = nlohmann::json::array();
    for (const RegistryEntry& entry : host.registry().entries()) {
        nlohmann::json item = {{"name", entry.name},
                               {"help", entry.help},
                               {"plugin", entry.pluginName},
                               {"file", entry.pluginFile}};
        (entry.kind == RegistryKind::Scenario ? scenarios : couplings).push_back(item);
    }
    return {{"api_version", PluginHost::hostApiVersion()},
            {"build_tag", PluginHost::hostBuildTag()},
            {"plugin_path", toJson(host.searchedPath())},
            {"plugins", plugins},
            {"refused_plugins", refused},
            {"shadowed_plugins", shadowed},
            {"scenarios", scenarios},
            {"track_couplings", couplings},
            {"vehicle_path", toJson(vehiclePath)},
            {"vehicles", toJson(vehicles)},
            {"track_path", toJson(trackPath)},
            {"tracks", toJson(tracks)}};
}

void printPath(const char* title, const std::vector<SearchDir>& path) {
    std::printf("%s search path:\n", title);
    if (path.empty()) {
        std::printf("  (empty)\n");
    }
    for (const SearchDir& dir : path) {
        std::printf("  %s  [%s]%s\n", dir.path.c_str(), dir.origin.c_str(),
                    dir.exists ? "" : "  (does not exist)");
    }
}

void printFiles(const char* title, const std::vector<FoundFile>& files) {
    std::printf("%s:\n", title);
    if (files.empty()) {
        std::printf("  (none found)\n");
    }
    for (const FoundFile& file : files) {
        std::printf("  %-28s %s  [%s]%s\n", file.name.c_str(), file.path.c_str(),
                    file.origin.c_str(), file.shadowed ? "  (shadowed by an earlier one)" : "");
    }
}

void printEntries(const char* title, const PluginHost& host, RegistryKind kind) {
    std::printf("%s:\n", title);
    bool any = false;
    for (const RegistryEntry& entry : host.registry().entries()) {
        if (entry.kind != kind) {
            continue;
        }
        any = true;
        std::printf("  %-28s %s  (plugin %s)\n", entry.name.c_str(), entry.help.c_str(),
                    entry.pluginName.c_str());
    }
    if (!any) {
        std::printf("  (none registered)\n");
    }
}

void printListing(const PluginHost& host, const std::vector<SearchDir>& vehiclePath,
                  const std::vector<FoundFile>& vehicles, const std::vector<SearchDir>& trackPath,
                  const std::vector<FoundFile>& tracks) {
    std::printf("trackbed %s, plugin API %s, build tag %s\n\n", TRACKBED_VERSION,
                PluginHost::hostApiVersion().c_str(), PluginHost::hostBuildTag().c_str());
    printPath("Plugin", host.searchedPath());
    std::printf("Plugins:\n");
    if (host.plugins().empty()) {
        std::printf("  (none loaded)\n");
    }
    for (const LoadedPlugin& plugin : host.plugins()) {
        std::printf("  %-28s %s  [%s]\n", plugin.name.c_str(), plugin.file.c_str(),
                    plugin.origin.c_str());
    }
    for (const ShadowedPlugin& plugin : host.shadowed()) {
        std::printf("  (not loaded: %s, shadowed by %s)\n", plugin.file.c_str(),
                    plugin.loadedFile.c_str());
    }
    if (!host.failures().empty()) {
        std::printf("Refused plugins:\n");
        for (const PluginFailure& failure : host.failures()) {
            std::printf("  %s\n", failure.message.c_str());
        }
    }
    std::printf("\n");
    printEntries("Scenarios", host, RegistryKind::Scenario);
    printEntries("Track couplings", host, RegistryKind::TrackCoupling);
    std::printf("\n");
    printPath("Vehicle", vehiclePath);
    printFiles("Vehicle descriptions", vehicles);
    std::printf("\n");
    printPath("Track", trackPath);
    printFiles("Track descriptions", tracks);
}

} // namespace

void addListCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand(
        "list", "List the plugins, scenarios, track couplings, vehicle and track descriptions "
                "found, and where (search paths: TRACKBED_PLUGIN_PATH, TRACKBED_VEHICLE_PATH, "
                "TRACKBED_TRACK_PATH, then the build tree or the install prefix)");
    auto json = std::make_shared<bool>(false);
    cmd->add_flag("--json", *json, "Print one JSON object instead of text");
    cmd->callback([json] {
        PluginHost& host = PluginHost::instance();
        host.loadAll();
        const std::vector<SearchDir> vehiclePath = vehicleSearchPath();
        const std::vector<FoundFile> vehicles = findFiles(vehiclePath, ".urdf");
        const std::vector<SearchDir> trackPath = trackSearchPath();
        const std::vector<FoundFile> tracks = findFiles(trackPath, ".toml");
        if (*json) {
            std::printf("%s\n",
                        listingJson(host, vehiclePath, vehicles, trackPath, tracks).dump(2).c_str());
        } else {
            printListing(host, vehiclePath, vehicles, trackPath, tracks);
        }
    });
}

} // namespace trackbed::cli
