// The one entry point of a trackbed plugin.
//
// A plugin is a shared library (built with trackbed_add_plugin(), see docs/plugins.md) that
// exports exactly one symbol, `trackbed_plugin_entry`, with C linkage. The host calls it and
// reads, in this order:
//   1. api_version  — must equal the host's TRACKBED_PLUGIN_API_VERSION; it is the first member
//                      in every API version, so the host can read it before trusting the rest;
//   2. info_size    — sizeof(trackbed_plugin_info) as the plugin saw it;
//   3. build_tag    — must equal the host's build tag (see build_tag.h);
// and only then calls register_plugin, which adds the plugin's implementations to the Registry
// by name. Exceptions never leave register_plugin: TRACKBED_REGISTER_PLUGIN catches every one
// inside the plugin and returns its message through error_buffer.
//
// Use, at the foot of the plugin's one source file that registers:
//
//     void registerMyPlugin(trackbed::Registry& registry) {
//         registry.addScenario("my-study", "what it runs",
//                              [] { return std::make_unique<MyStudy>(); });
//     }
//     TRACKBED_REGISTER_PLUGIN("my-plugin", registerMyPlugin)
//
// A plugin keeps no mutable global state and registers nothing from static constructors.
#pragma once

// The interfaces a plugin implements, so that one include is enough for a plugin source.
#include "framework/api/scenario.h"
#include "framework/api/track_coupling.h"
#include "framework/plugin/build_tag.h"
#include "framework/plugin/registry.h"

#include <cstddef>
#include <cstdio>
#include <exception>

/// Bumped whenever the entry point, the Registry or an interface in framework/api/ changes in
/// a way that an already-built plugin would not survive.
#define TRACKBED_PLUGIN_API_VERSION 1

/// The name of the entry point symbol, for dlsym.
#define TRACKBED_PLUGIN_ENTRY_SYMBOL "trackbed_plugin_entry"

#if defined(_WIN32)
#define TRACKBED_PLUGIN_EXPORT __declspec(dllexport)
#else
#define TRACKBED_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

extern "C" {

/// Registers the plugin's implementations. Returns 0 on success; otherwise non-zero with a
/// NUL-terminated message in error_buffer (at most size bytes, including the NUL).
typedef int (*trackbed_register_function)(trackbed::Registry* registry, char* error_buffer,
                                          size_t size);

/// What a plugin tells the host about itself. Static storage in the plugin; never freed.
struct trackbed_plugin_info {
    int api_version;          ///< TRACKBED_PLUGIN_API_VERSION of the plugin's build; stays first
    size_t info_size;         ///< sizeof(trackbed_plugin_info) in the plugin's build
    const char* build_tag;    ///< TRACKBED_PLUGIN_BUILD_TAG of the plugin's build
    const char* name;         ///< the plugin's name (for messages and `trackbed list`)
    trackbed_register_function register_plugin;
};

/// The entry point's type, for the host's dlsym.
typedef const trackbed_plugin_info* (*trackbed_plugin_entry_function)(void);

} // extern "C"

namespace trackbed::plugin_detail {

/// Copies `message` into the host's buffer, truncated and always NUL-terminated.
inline void copyMessage(const char* message, char* buffer, size_t size) noexcept {
    if (buffer == nullptr || size == 0) {
        return;
    }
    std::snprintf(buffer, size, "%s", message != nullptr ? message : "");
}

/// Runs a plugin's register function with every exception caught on the plugin's side.
template <void (*Function)(trackbed::Registry&)>
int callRegister(trackbed::Registry* registry, char* buffer, size_t size) noexcept {
    try {
        if (registry == nullptr) {
            copyMessage("the host passed no registry", buffer, size);
            return 1;
        }
        Function(*registry);
        return 0;
    } catch (const std::exception& error) {
        copyMessage(error.what(), buffer, size);
    } catch (...) {
        copyMessage("an exception that is not a std::exception", buffer, size);
    }
    return 1;
}

} // namespace trackbed::plugin_detail

/// Defines the plugin's entry point. NAME: a string literal; FUNCTION: a function
/// `void FUNCTION(trackbed::Registry&)` that calls registry.add…() for each implementation.
/// Place it once per plugin, at the foot of the source file that defines FUNCTION.
#define TRACKBED_REGISTER_PLUGIN(NAME, FUNCTION)                                               \
    static_assert(TRACKBED_TAG_HAVE_SIMBODY_VERSION,                                           \
                  "TRACKBED_SIMBODY_VERSION is not defined: build plugins with "               \
                  "trackbed_add_plugin() (cmake/TrackbedPlugin.cmake)");                       \
    extern "C" TRACKBED_PLUGIN_EXPORT const trackbed_plugin_info* trackbed_plugin_entry(void) { \
        static const trackbed_plugin_info info = {                                             \
            TRACKBED_PLUGIN_API_VERSION, sizeof(trackbed_plugin_info),                         \
            TRACKBED_PLUGIN_BUILD_TAG, NAME,                                                   \
            &::trackbed::plugin_detail::callRegister<&FUNCTION>};                              \
        return &info;                                                                          \
    }
