// Where trackbed looks for plugins, vehicle descriptions and track descriptions.
//
// Every search path is, in order:
//   1. the directories of an environment variable (colon-separated; empty entries skipped):
//      TRACKBED_PLUGIN_PATH, TRACKBED_VEHICLE_PATH, TRACKBED_TRACK_PATH;
//   2. when this trackbed_framework library is the one in the build tree: the build tree's
//      plugin directory, or the source tree's vehicles/ and tracks/;
//      otherwise (an installed trackbed): the install prefix's lib/trackbed/plugins and
//      share/trackbed/{vehicles,tracks}, found next to the installed library (so a moved or
//      staged prefix still works) and at the prefix it was configured for.
// Directories that do not exist are kept in the list (so `trackbed list` can say where it
// looked) but marked as missing.
#pragma once

#include <string>
#include <vector>

namespace trackbed {

struct SearchDir {
    std::string path;   ///< absolute or as given in the environment variable
    /// "TRACKBED_PLUGIN_PATH" (or the other variables), "build tree", "source tree",
    /// "install prefix" (next to the loaded library), "configured install prefix"
    std::string origin;
    bool exists = false;
};

/// A data file found on a search path.
struct FoundFile {
    std::string name;   ///< file name without directory or extension ("wagon-25t")
    std::string path;   ///< full path
    std::string origin; ///< the SearchDir's origin
    bool shadowed = false; ///< a file of the same name was found earlier on the path
};

/// True when the trackbed_framework library in this process lies in its build tree.
bool runningFromBuildTree();
/// The absolute path of the loaded trackbed_framework library.
std::string frameworkLibraryPath();

std::vector<SearchDir> pluginSearchPath();
std::vector<SearchDir> vehicleSearchPath();
std::vector<SearchDir> trackSearchPath();

/// Regular files in the existing directories of `path` whose names end in `suffix`,
/// sorted by name within each directory, in path order.
std::vector<FoundFile> findFiles(const std::vector<SearchDir>& path, const std::string& suffix,
                                 const std::string& prefix = "");

} // namespace trackbed
