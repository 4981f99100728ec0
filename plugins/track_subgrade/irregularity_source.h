// The vertical irregularity the wheels see, built from a case's IrregularitySettings with the
// contact library's generator (FRA class + Sato, one-sided PSD; docs/contact.md).
#pragma once

#include "framework/api/case_spec.h"
#include "plugins/track_subgrade/coupled_track.h"

namespace trackbed::track_subgrade {

/// An empty function when the irregularity is disabled (smooth track). The irregularity
/// fades in over [rampStart, rampEnd] (smoothstep; 0 before): the train starts in static
/// equilibrium on a smooth rail and meets the full irregularity before the FE section.
VerticalIrregularity makeVerticalIrregularity(const IrregularitySettings& settings, double runStart,
                                              double runEnd, double rampStart, double rampEnd);

} // namespace trackbed::track_subgrade
