#include "common/writable_folder.h"

#include "common/input_error.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace trackbed {

namespace {

[[noreturn]] void refuse(const std::string& option, const std::string& path, const std::string& problem,
                         const std::string& expected = "a folder that can be written",
                         const std::string& origin = "command line") {
    throw InputError(InputLocation{origin, 0, option}, "\"" + path + "\" (" + problem + ")", expected);
}

std::string systemReason(int error) { return std::error_code(error, std::generic_category()).message(); }

// The path's successive prefixes, as written ("a/b/c" → "a", "a/b", "a/b/c"; "/x" → "/", "/x").
std::vector<std::string> prefixesOf(const std::string& path) {
    std::vector<std::string> prefixes;
    fs::path prefix;
    for (const fs::path& part : fs::path(path)) {
        if (part.empty()) continue; // a trailing '/'
        prefix /= part;
        prefixes.push_back(prefix.string());
    }
    return prefixes;
}

// Removes, deepest first, the folders this check created; folders that are no longer empty
// (someone else wrote into them meanwhile) stay.
void removeCreated(const std::vector<std::string>& created) {
    for (auto it = created.rbegin(); it != created.rend(); ++it) ::rmdir(it->c_str());
}

// What is wrong with `path` as a folder to write ("" if nothing): every existing prefix must
// be a directory, missing ones are created (and, with FolderCreation::Later, removed again).
std::string folderProblem(const std::string& path, FolderCreation when) {
    if (path.empty()) return "an empty path";
    std::vector<std::string> created;
    const auto fail = [&created](const std::string& problem) {
        removeCreated(created);
        return problem;
    };
    const std::vector<std::string> prefixes = prefixesOf(path);
    for (size_t i = 0; i < prefixes.size(); ++i) {
        const std::string& prefix = prefixes[i];
        struct stat info {};
        if (::stat(prefix.c_str(), &info) == 0) {
            if (S_ISDIR(info.st_mode)) continue;
            if (i + 1 == prefixes.size()) return fail("not a directory");
            return fail("cannot be created: " + prefix + " is a file, not a directory");
        }
        const int statError = errno;
        if (statError != ENOENT) return fail("cannot be created: " + prefix + ": " + systemReason(statError));
        if (::mkdir(prefix.c_str(), 0777) != 0) {
            const int mkdirError = errno;
            return fail("cannot be created: " + prefix + ": " + systemReason(mkdirError));
        }
        created.push_back(prefix);
    }
    // Permission bits do not stop root, and a read-only mount shows in no bits at all: only
    // creating a file tells whether the folder can be written.
    std::string probe = (fs::path(path) / ".trackbed-write-check-XXXXXX").string();
    const int fd = ::mkstemp(probe.data());
    if (fd < 0) {
        const int probeError = errno;
        return fail("not writable: " + systemReason(probeError));
    }
    ::close(fd);
    ::unlink(probe.c_str());
    if (when == FolderCreation::Later) removeCreated(created);
    return "";
}

} // namespace

void prepareWritableFolder(const std::string& option, const std::string& path, FolderCreation when,
                           const std::string& origin) {
    const std::string problem = folderProblem(path, when);
    if (!problem.empty()) refuse(option, path, problem, "a folder that can be written", origin);
}

void prepareFolderForFile(const std::string& option, const std::string& filePath, FolderCreation when) {
    if (filePath.empty()) refuse(option, filePath, "an empty path", "a file name");
    struct stat info {};
    if (::stat(filePath.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) refuse(option, filePath, "a directory", "a file name");
    const fs::path parent = fs::path(filePath).parent_path();
    const std::string folder = parent.empty() ? std::string(".") : parent.string();
    const std::string problem = folderProblem(folder, when);
    if (!problem.empty()) refuse(option, filePath, "its folder " + folder + ": " + problem,
                                   "a file in a folder that can be written");
}

} // namespace trackbed
