#include "plugins/winkler_beam/winkler_foundation.h"

#include <cmath>

namespace trackbed::winkler_beam {

double WinklerBeamProperties::beta() const {
    // Hetényi, Beams on Elastic Foundation (1946), the characteristic of the beam: β⁴ = k/(4EI).
    return std::pow(foundationStiffness / (4.0 * bendingStiffness), 0.25);
}

double WinklerBeamProperties::pointStiffness() const {
    // Hetényi (1946), infinite beam under a concentrated force: w(0) = Pβ/(2k).
    return 2.0 * foundationStiffness / beta();
}

double WinklerBeamProperties::naturalFrequency() const {
    return std::sqrt(foundationStiffness / massPerLength);
}

double WinklerBeamProperties::dampingRatio() const {
    return foundationDamping / (2.0 * std::sqrt(foundationStiffness * massPerLength));
}

double WinklerBeamProperties::criticalSpeed() const {
    // Frýba, Vibration of Solids and Structures under Moving Loads (1972), infinite beam on an
    // elastic foundation under a moving force: v_cr = (4 k EI / m²)^{1/4}.
    return std::pow(4.0 * foundationStiffness * bendingStiffness /
                        (massPerLength * massPerLength),
                    0.25);
}

double foundationStiffnessFor(double pointStiffness, double bendingStiffness) {
    // K = 2k/β with β = (k/4EI)^{1/4} gives K⁴ = 64 EI k³.
    return std::cbrt(std::pow(pointStiffness, 4) / (64.0 * bendingStiffness));
}

double staticInfluence(const WinklerBeamProperties& beam, double distance) {
    const double b = beam.beta();
    const double u = b * std::abs(distance);
    // Hetényi (1946), infinite beam under a concentrated force:
    // w(x) = P β/(2k) e^{−β|x|} (cos β|x| + sin β|x|).
    return b / (2.0 * beam.foundationStiffness) * std::exp(-u) * (std::cos(u) + std::sin(u));
}

} // namespace trackbed::winkler_beam
