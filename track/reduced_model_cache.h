// On-disk cache of a ReducedModel, keyed by ReducedModel::hash: the key of the model's
// definition (track/model_definition.h: model-code version, track description, probes,
// reduction settings).
//
// File layout (little-endian, as written by this machine):
//   header: magic "TBREDMDL", format version (u32), hash (16 ASCII hex digits),
//           payload size in bytes (u64), payload checksum (FNV-1a 64 of the payload);
//   payload: the ReducedModel's sizes, then its arrays as raw doubles.
// A file is used only if the magic, version, hash, size and checksum all match; anything
// else (missing, truncated, other version, other model, corrupted) is a miss and the caller
// rebuilds. Writing goes to a temporary name in the same folder, then rename(): a reader
// never sees half a file.
#pragma once

#include "track/reduced_model.h"

#include <optional>
#include <string>

namespace trackbed::track {

/// Why a cached file was not used (for messages and tests).
enum class CacheMiss { none, missing, unreadable, badMagic, otherVersion, otherHash, truncated,
                       badChecksum, malformed };
const char* describe(CacheMiss miss);

/// Writes `model` to `path` atomically. Throws std::runtime_error if it cannot be written.
void saveReducedModel(const ReducedModel& model, const std::string& path);

/// Loads the model at `path` if it is complete, of this format version and has hash
/// `expectedHash`; otherwise returns nullopt and, if `why` is given, the reason.
std::optional<ReducedModel> loadReducedModel(const std::string& path,
                                             const std::string& expectedHash,
                                             CacheMiss* why = nullptr);

/// The cache file name for a hash inside `directory`: <directory>/reduced-<hash>.bin.
std::string reducedModelCachePath(const std::string& directory, const std::string& hash);

} // namespace trackbed::track
