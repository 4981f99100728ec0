// Where the coupled run gets its reduced track model: the on-disk cache when the track
// description, the probes, the reduction settings and the model code are unchanged (same key,
// track/model_definition.h), otherwise a new build (mesh, assembly, reduction) that is then
// cached. A cache file that is missing, truncated, of another format version or for other
// inputs is rebuilt, never used (track/reduced_model_cache.h).
#pragma once

#include "framework/api/case_spec.h"
#include "framework/api/model_store.h"
#include "track/full_model.h"
#include "track/model_reduction.h"
#include "track/reduced_model.h"
#include "track/track_description.h"

#include <memory>
#include <string>
#include <vector>

namespace trackbed::track_subgrade {

/// Probes placed on the model: x < 0 means mid-length.
std::vector<track::ProbePoint> placeProbes(const track::TrackDescription& desc,
                                           const std::vector<ProbeSpec>& probes);

/// The reduction settings of coupled runs (the reduction's defaults), with the field rows
/// (track/field_set.h) when `fields`.
track::ReductionSettings couplingReductionSettings(bool fields = false);

/// What happened: "cache hit", or the reason of the miss and the build time.
struct ReducedModelOrigin {
    std::string cacheFile;
    std::string how;
};

/// `store` (host-owned, may be null) shares the model between the cases of the process.
/// `fields`: the model with field rows (another model, another cache file).
std::shared_ptr<const track::ReducedModel> loadOrBuildReducedModel(
    const std::string& trackFile, const std::vector<ProbeSpec>& probes, const std::string& cacheDir,
    ModelStore* store, ReducedModelOrigin* origin = nullptr,
    const track::ReductionProgress& progress = {}, bool fields = false);

} // namespace trackbed::track_subgrade
