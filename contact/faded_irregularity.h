// The vertical irregularity the wheels of one run see: an IrregularitySample over the run's
// stretch of track, faded in so that a train can start in static equilibrium on a smooth rail.
//
// Frame: track frame, x along the track (m); rail 0 = left (+y), rail 1 = right. Values: m,
// positive = rail top higher than nominal (irregularity.h).
#pragma once

#include "contact/irregularity.h"

#include <functional>

namespace trackbed::contact {

/// Rail-top height error (m) of rail 0 or 1 at track x (m).
using VerticalIrregularity = std::function<double(int rail, double x)>;

/// The sample of `spec` (its length and grid set here: the run [runStart, runEnd] and
/// λmin/8) with sample x = 0 at track x = runStart, multiplied by a smoothstep that rises
/// from 0 at rampStart to 1 at rampEnd (0 before, 1 after).
VerticalIrregularity fadedVerticalIrregularity(IrregularitySpec spec, double runStart,
                                               double runEnd, double rampStart, double rampEnd);

} // namespace trackbed::contact
