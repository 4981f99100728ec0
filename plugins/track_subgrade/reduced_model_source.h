// Where the coupled run gets its reduced track model: the on-disk cache when the track
// description, the mesh settings, the probes and the reduction settings are unchanged,
// otherwise a new build (mesh, assembly, reduction) that is then cached.
#pragma once

#include "framework/api/case_spec.h"
#include "track/reduced_model.h"

#include <memory>
#include <string>
#include <vector>

namespace trackbed::track_subgrade {

std::shared_ptr<const track::ReducedModel> loadOrBuildReducedModel(
    const std::string& trackFile, const std::vector<ProbeSpec>& probes, const std::string& cacheDir);

} // namespace trackbed::track_subgrade
