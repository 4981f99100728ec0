// Search paths: see search_paths.h.
#include "framework/plugin/search_paths.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <system_error>
#include <utility>

#ifndef TRACKBED_BUILD_PLUGIN_DIR
#error "TRACKBED_BUILD_PLUGIN_DIR must be defined by the build (framework/CMakeLists.txt)"
#endif
#ifndef TRACKBED_INSTALL_PLUGIN_DIR
#error "TRACKBED_INSTALL_PLUGIN_DIR must be defined by the build (framework/CMakeLists.txt)"
#endif
#ifndef TRACKBED_SOURCE_DIR
#error "TRACKBED_SOURCE_DIR must be defined by the build (framework/CMakeLists.txt)"
#endif

namespace fs = std::filesystem;

namespace trackbed {

namespace {

bool isDirectory(const fs::path& path) {
    std::error_code error;
    return fs::is_directory(path, error);
}

SearchDir makeDir(const fs::path& path, const std::string& origin) {
    return SearchDir{path.lexically_normal().string(), origin, isDirectory(path)};
}

void appendEnvironment(std::vector<SearchDir>& dirs, const char* variable) {
    const char* value = std::getenv(variable);
    if (value == nullptr) {
        return;
    }
    const std::string text = value;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find(':', start);
        if (end == std::string::npos) {
            end = text.size();
        }
        if (end > start) {
            dirs.push_back(makeDir(text.substr(start, end - start), variable));
        }
        start = end + 1;
    }
}

// The build tree is the parent of its plugin directory (CMAKE_BINARY_DIR/plugins).
fs::path buildTree() { return fs::path(TRACKBED_BUILD_PLUGIN_DIR).lexically_normal().parent_path(); }

// The installed libdir found next to the loaded library (so a moved or staged prefix works)
// and the one the build was configured for (TRACKBED_INSTALL_PLUGIN_DIR is
// <libdir>/trackbed/plugins), with their origins, without duplicates.
std::vector<std::pair<fs::path, std::string>> installedLibDirs() {
    std::vector<std::pair<fs::path, std::string>> dirs;
    const std::string library = frameworkLibraryPath();
    if (!library.empty()) {
        dirs.emplace_back(fs::path(library).parent_path(), "install prefix");
    }
    const fs::path configured =
        fs::path(TRACKBED_INSTALL_PLUGIN_DIR).lexically_normal().parent_path().parent_path();
    if (dirs.empty() || dirs.front().first != configured) {
        dirs.emplace_back(configured, "configured install prefix");
    }
    return dirs;
}

// share/trackbed/<what> relative to a libdir: <prefix>/lib or <prefix>/lib/<multiarch>.
std::vector<SearchDir> installedDataDirs(const std::string& what) {
    std::vector<SearchDir> dirs;
    const auto libDirs = installedLibDirs();
    for (const auto& [libDir, origin] : libDirs) {
        for (const fs::path& prefix : {libDir.parent_path(), libDir.parent_path().parent_path()}) {
            const fs::path candidate = prefix / "share" / "trackbed" / what;
            if (isDirectory(candidate)) {
                dirs.push_back(makeDir(candidate, origin));
                break;
            }
        }
    }
    if (dirs.empty() && !libDirs.empty()) {
        dirs.push_back(makeDir(libDirs.front().first.parent_path() / "share" / "trackbed" / what,
                               libDirs.front().second));
    }
    return dirs;
}

std::vector<SearchDir> withoutDuplicates(std::vector<SearchDir> dirs) {
    std::vector<SearchDir> unique;
    std::set<std::string> seen;
    for (SearchDir& dir : dirs) {
        if (seen.insert(dir.path).second) {
            unique.push_back(std::move(dir));
        }
    }
    return unique;
}

std::vector<SearchDir> dataPath(const char* variable, const std::string& folder) {
    std::vector<SearchDir> dirs;
    appendEnvironment(dirs, variable);
    if (runningFromBuildTree()) {
        dirs.push_back(makeDir(fs::path(TRACKBED_SOURCE_DIR) / folder, "source tree"));
    } else {
        for (SearchDir& dir : installedDataDirs(folder)) {
            dirs.push_back(std::move(dir));
        }
    }
    return withoutDuplicates(std::move(dirs));
}

} // namespace

std::string frameworkLibraryPath() {
    Dl_info info{};
    // Any function defined in this library identifies it.
    if (dladdr(reinterpret_cast<void*>(&frameworkLibraryPath), &info) == 0 ||
        info.dli_fname == nullptr) {
        return {};
    }
    std::error_code error;
    const fs::path path = fs::canonical(info.dli_fname, error);
    return error ? std::string(info.dli_fname) : path.string();
}

bool runningFromBuildTree() {
    const std::string library = frameworkLibraryPath();
    if (library.empty()) {
        return true;
    }
    // Exactly the directory the build writes the library to: an install prefix may itself lie
    // inside the build tree (the out-of-tree test installs there), so "somewhere below the
    // build tree" is not enough.
#ifdef TRACKBED_BUILD_FRAMEWORK_DIR
    const fs::path builtDir = TRACKBED_BUILD_FRAMEWORK_DIR;
#else
    // framework/CMakeLists.txt leaves the library's output directory at its default.
    const fs::path builtDir = buildTree() / "framework";
#endif
    std::error_code error;
    const fs::path expected = fs::weakly_canonical(builtDir, error);
    return fs::path(library).parent_path() == (error ? builtDir.lexically_normal() : expected);
}

std::vector<SearchDir> pluginSearchPath() {
    std::vector<SearchDir> dirs;
    appendEnvironment(dirs, "TRACKBED_PLUGIN_PATH");
    if (runningFromBuildTree()) {
        dirs.push_back(makeDir(TRACKBED_BUILD_PLUGIN_DIR, "build tree"));
    } else {
        for (const auto& [libDir, origin] : installedLibDirs()) {
            dirs.push_back(makeDir(libDir / "trackbed" / "plugins", origin));
        }
    }
    return withoutDuplicates(std::move(dirs));
}

std::vector<SearchDir> vehicleSearchPath() { return dataPath("TRACKBED_VEHICLE_PATH", "vehicles"); }

std::vector<SearchDir> trackSearchPath() { return dataPath("TRACKBED_TRACK_PATH", "tracks"); }

std::vector<FoundFile> findFiles(const std::vector<SearchDir>& path, const std::string& suffix,
                                 const std::string& prefix) {
    std::vector<FoundFile> found;
    std::set<std::string> seenNames;
    for (const SearchDir& dir : path) {
        if (!dir.exists) {
            continue;
        }
        std::vector<fs::path> files;
        std::error_code error;
        for (fs::directory_iterator it(dir.path, error), end; !error && it != end;
             it.increment(error)) {
            const std::string name = it->path().filename().string();
            std::error_code typeError;
            if (name.size() > suffix.size() + prefix.size() &&
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
                name.compare(0, prefix.size(), prefix) == 0 && it->is_regular_file(typeError)) {
                files.push_back(it->path());
            }
        }
        std::sort(files.begin(), files.end());
        for (const fs::path& file : files) {
            std::string stem = file.filename().string();
            stem = stem.substr(0, stem.size() - suffix.size());
            const bool shadowed = !seenNames.insert(stem).second;
            found.push_back(FoundFile{stem, file.string(), dir.origin, shadowed});
        }
    }
    return found;
}

} // namespace trackbed
