// The heavy-haul study's 30 t, 100 km/h, 8-car case on the default track
// (tracks/heavy-haul.toml), as the scenario makes it, for validation tests that run it
// in-process: FRA class 6 + Sato with A by PSD continuity at the switch, seed 1, the study's
// probes, velocity Verlet's step and output rate.
#pragma once

#include "framework/api/case_spec.h"

#include <vector>

namespace trackbed::testing {

/// heavy-haul-study's 36 probes: 18 depths (m below the bedding surface) on the centreline
/// and under the left rail (y = 0.75 m). They are part of the reduced model's cache key.
std::vector<ProbeSpec> heavyHaulStudyProbes();

/// The case `30t_100kmh_seed1` on the default track with the coupling `track_subgrade`.
CaseSpec defaultTrackCase30t100();

} // namespace trackbed::testing
