#include "plugins/track_subgrade/irregularity_source.h"

#include "contact/faded_irregularity.h"

namespace trackbed::track_subgrade {

VerticalIrregularity makeVerticalIrregularity(const IrregularitySettings& s, double runStart,
                                              double runEnd, double rampStart, double rampEnd) {
    if (!s.enabled) return {};
    contact::IrregularitySpec spec;
    spec.fraClass = s.fraClass;
    spec.satoA = s.satoA;
    spec.lambdaMin = s.lambdaMin;
    spec.lambdaMax = s.lambdaMax;
    spec.lambdaSwitch = s.lambdaSwitch;
    spec.seed = s.seed;
    return contact::fadedVerticalIrregularity(spec, runStart, runEnd, rampStart, rampEnd);
}

} // namespace trackbed::track_subgrade
