#include "plugins/track_subgrade/irregularity_source.h"

#include "contact/irregularity.h"

#include <algorithm>
#include <memory>

namespace trackbed::track_subgrade {

VerticalIrregularity makeVerticalIrregularity(const IrregularitySettings& s, double runStart,
                                              double runEnd) {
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
    return [sample, runStart](int rail, double x) { return sample->vertical(rail, x - runStart); };
}

} // namespace trackbed::track_subgrade
