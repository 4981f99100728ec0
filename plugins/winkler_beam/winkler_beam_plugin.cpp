// Plugin `winkler_beam`: registers the TrackCoupling that runs a train on rails modelled as
// beams on a Winkler–Kelvin foundation fitted to the track description's static stiffness
// (see winkler_beam_coupling.h): a preview in seconds where track_subgrade takes minutes.
#include "framework/api/plugin_api.h"
#include "framework/api/registry.h"
#include "plugins/winkler_beam/winkler_beam_coupling.h"

namespace {

void registerWinklerBeam(trackbed::Registry& registry) {
    registry.addTrackCoupling(
        "winkler_beam",
        "Rails as beams on a Winkler-Kelvin foundation fitted to the track's static stiffness "
        "(preview; rail deflection only, no soil)",
        [] { return std::make_unique<trackbed::winkler_beam::WinklerBeamCoupling>(); });
}

} // namespace

TRACKBED_REGISTER_PLUGIN("winkler_beam", registerWinklerBeam)
