// What `trackbed describe track` reports of a track description: its layers, the size and
// quality of its mesh and, on request, the size of its reduced model (loaded from the cache
// or built through the track coupling plugin, as a run would). Computed once for the
// command's text and JSON and for the Python module's describe_track().
#pragma once

#include "track/assembly.h"
#include "track/embankment_mesher.h"
#include "track/track_description.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace trackbed {

struct TrackDescribeRequest {
    std::string file;
    bool reduce = false;           ///< load or build the reduced model (minutes when not cached)
    std::string coupling;          ///< the coupling that reduces it; required with reduce
    std::string cache = "trackbed-out/cache";
    std::vector<double> probeDepths; ///< m, under the centreline and the left rail, as a run's probes
};

struct TrackFacts {
    track::TrackDescription track;
    track::TrackMesh mesh;
    track::DofMap dofs;
    nlohmann::json json; ///< the object `trackbed describe track --json` prints
};

/// Throws InputError for a bad description, or (key --coupling) reduce without a coupling.
TrackFacts calcTrackFacts(const TrackDescribeRequest& request);

/// Two rails, one beam between consecutive rail nodes.
size_t railBeamCount(const track::TrackMesh& mesh);

} // namespace trackbed
