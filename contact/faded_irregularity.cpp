#include "contact/faded_irregularity.h"

#include <algorithm>
#include <memory>

namespace trackbed::contact {

VerticalIrregularity fadedVerticalIrregularity(IrregularitySpec spec, double runStart,
                                               double runEnd, double rampStart, double rampEnd) {
    spec.length = std::max(1.0, runEnd - runStart);
    // Eight points per shortest wavelength keeps the interpolated path smooth (irregularity.h).
    spec.dx = spec.lambdaMin / 8.0;
    auto sample = std::make_shared<const IrregularitySample>(spec);
    const double rampLength = std::max(1e-9, rampEnd - rampStart);
    return [sample, runStart, rampStart, rampLength](int rail, double x) {
        const double t = std::clamp((x - rampStart) / rampLength, 0.0, 1.0);
        return t * t * (3.0 - 2.0 * t) * sample->vertical(rail, x - runStart);
    };
}

} // namespace trackbed::contact
