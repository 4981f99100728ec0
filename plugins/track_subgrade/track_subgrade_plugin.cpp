// Plugin `track_subgrade`: registers the TrackCoupling that couples a train to the reduced
// 3D track–subgrade model through Hertz wheel–rail contact (see track_subgrade_coupling.h).
#include "framework/api/plugin_api.h"
#include "framework/api/registry.h"
#include "plugins/track_subgrade/track_subgrade_coupling.h"

namespace {

void registerTrackSubgrade(trackbed::Registry& registry) {
    registry.addTrackCoupling<trackbed::track_subgrade::TrackSubgradeCoupling>(
        "track_subgrade",
        "Reduced 3D FE track–subgrade model coupled through Hertz contact with irregularity");
}

} // namespace

TRACKBED_REGISTER_PLUGIN("track_subgrade", registerTrackSubgrade)
