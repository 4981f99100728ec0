// The Winkler–Kelvin rail of a track description (track/track_description.h):
//   - EI and m from the description's rail;
//   - the foundation stiffness k such that the rail's static point stiffness on the Winkler
//     foundation, 2k/β, equals the static point stiffness K of the description's full-order
//     FE model at the rail seat nearest mid-length, under equal loads on both rails there (one
//     wheelset). K comes from one full-order static solve (track/static_response.h), cached in
//     the host's ModelStore and on disk in the coupling's cache folder;
//   - the foundation damping c from the FE model's own damping reduced to the foundation at
//     low frequency (docs/winkler-beam.md, "Damping").
// Units: SI (N/m, N/m², N·s/m², m).
#pragma once

#include "framework/api/model_store.h"
#include "plugins/winkler_beam/winkler_foundation.h"
#include "track/track_description.h"

#include <string>

namespace trackbed::winkler_beam {

/// x (m) of the rail seat nearest the model's mid-length: the centre of sleeper i, at
/// (i + ½)·spacing (track/embankment_mesher.cpp).
double railSeatNearMidLength(const track::TrackDescription& track);

/// K (N/m): a static load on each rail at railSeatNearMidLength over the rail deflection under
/// it, from the full-order model of `track` (one CHOLMOD factorisation and solve).
double calcRailSeatStiffness(const track::TrackDescription& track);

struct RailSeatStiffness {
    double stiffness = 0.0; ///< K (N/m)
    double x = 0.0;         ///< where (m)
    std::string origin;     ///< "computed in … s", "cache file …", "already computed"
};

/// K from the store (shared by the cases of the process), else from the cache file in
/// `cacheDir` if it holds the same track definition, else computed and written there.
/// `store` may be null; `cacheDir` may be empty (no disk cache).
RailSeatStiffness loadOrCalcRailSeatStiffness(const track::TrackDescription& track,
                                              const std::string& cacheDir, ModelStore* store);

/// The cache file of `track` in `cacheDir`: its name is the FNV-1a hash of what defines K
/// (the model code's version, the full-order model's definition, the load case); its content
/// holds that text in full, and only an exact match is used.
std::string railSeatStiffnessCachePath(const track::TrackDescription& track, const std::string& cacheDir);

/// The smeared fastener (rail pad) per metre of rail: stiffness (N/m²) and damping (N·s/m²).
struct SmearedPad {
    double stiffness = 0.0, damping = 0.0;
};
SmearedPad smearedPad(const track::TrackDescription& track);

/// The Winkler–Kelvin rail of `track` with point stiffness K = `railSeatStiffness`. Throws
/// InputError (naming the description's fastener stiffness) if the fitted k is not below the
/// smeared pad's stiffness, for which the damping's series split does not exist.
WinklerBeamProperties fitWinklerRail(const track::TrackDescription& track, double railSeatStiffness);

} // namespace trackbed::winkler_beam
