#include "plugins/track_subgrade/irregularity_source.h"

#include "contact/irregularity.h"

#include <algorithm>
#include <memory>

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
    spec.length = std::max(1.0, runEnd - runStart);
    // Eight points per shortest wavelength keeps the interpolated path smooth (irregularity.h).
    spec.dx = s.lambdaMin / 8.0;
    auto sample = std::make_shared<const contact::IrregularitySample>(spec);
    const double rampLength = std::max(1e-9, rampEnd - rampStart);
    return [sample, runStart, rampStart, rampLength](int rail, double x) {
        const double t = std::clamp((x - rampStart) / rampLength, 0.0, 1.0);
        return t * t * (3.0 - 2.0 * t) * sample->vertical(rail, x - runStart);
    };
}

} // namespace trackbed::track_subgrade
