// The folders a program writes (output, cache), checked when it starts, before any expensive
// work: a run that would build a track model for minutes and then fail to save it is
// refused in milliseconds instead. A refusal is one InputError (exit 2) naming the option,
// the path and what is wrong: not a directory, not writable, or cannot be created (with the
// operating system's reason).
#pragma once

#include <string>

namespace trackbed {

enum class FolderCreation {
    Now,   ///< the folder is created (with its missing parents) and kept
    Later, ///< checked only: folders created for the check are removed again, so a run that
           ///< is refused later for other bad input leaves nothing behind; the writer
           ///< creates the folder when it writes
};

/// Makes sure that `path` is, or can be made, a folder in which files can be created: every
/// existing part of it must be a directory, missing parts must be creatable, and a file must
/// be creatable (and is removed again) in the folder itself. `option` names where the path
/// came from ("--out", "--cache", …; `origin` says what holds it). Throws InputError otherwise:
///   command line: --cache = "PATH" (WHAT IS WRONG): expected a folder that can be written
void prepareWritableFolder(const std::string& option, const std::string& path,
                           FolderCreation when = FolderCreation::Now,
                           const std::string& origin = "command line");

/// The same check for the folder that will hold the file `filePath` ("." for a bare file
/// name); also refuses a `filePath` that is an existing directory.
void prepareFolderForFile(const std::string& option, const std::string& filePath,
                          FolderCreation when = FolderCreation::Now);

} // namespace trackbed
