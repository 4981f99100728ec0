// On-disk cache of the equivalent (off-section) track fitted to a reduced model's section
// (equivalent_track.h): the fit's frequency sweep of the section's receptance costs seconds per
// process, and a sweep, an MPI job or a benchmark would pay it in every process.
//
// File <cacheDir>/equivalent-<16 hex digits>.txt, text, one "name value…" per line:
//   line 1 "trackbed equivalent track 1"; line 2 "key <the full key text>"; then the fields
//   of EquivalentTrack at 17 significant digits.
// The key holds the reduced model's hash, the fit inputs and the version of the fit's code
// (a hash of its source files, generated at build time like the reduced model's), so a file
// is used only for exactly the fit it was written from. Written to a temporary name and
// renamed, so a reader never sees half a file; an unreadable or foreign file is a miss.
#pragma once

#include "plugins/track_subgrade/equivalent_track.h"

#include <optional>
#include <string>
#include <vector>

namespace trackbed::track_subgrade {

/// Version of the fit's code: 16 hex digits over the sources listed in
/// plugins/track_subgrade/CMakeLists.txt (generated).
const std::string& equivalentTrackCodeVersion();
const std::vector<std::string>& equivalentTrackCodeSources();

/// The path of the fit with `key` (a text) inside `cacheDir`.
std::string equivalentTrackCachePath(const std::string& cacheDir, const std::string& key);

/// The cached fit at `path` if it was written with exactly `key`.
std::optional<EquivalentTrack> loadEquivalentTrack(const std::string& path, const std::string& key);

/// Writes the fit (temporary file, then rename). Returns false, writing nothing, when the
/// folder is not writable: the cache is an optimisation, never a reason to stop a run.
bool saveEquivalentTrack(const std::string& path, const std::string& key, const EquivalentTrack& eq);

} // namespace trackbed::track_subgrade
