#include "contact/hertz_contact.h"

#include "common/input_error.h"

#include <cassert>
#include <cmath>

namespace trackbed::contact {

double zhaiContactConstant(double wheelRadius, TreadType tread) {
    if (!(wheelRadius > 0.0) || !std::isfinite(wheelRadius))
        throw InputError({"contact", 0, "wheel radius"}, formatValue(wheelRadius),
                         "a positive radius in metres");
    switch (tread) {
    case TreadType::Conical:
        // Zhai, Vehicle–Track Coupled Dynamics (2020), wheel–rail normal force: conical tread.
        return 4.57e-8 * std::pow(wheelRadius, -0.149);
    case TreadType::Worn:
        // Zhai (2020), same section: worn-profile tread.
        return 3.86e-8 * std::pow(wheelRadius, -0.115);
    }
    assert(false && "unknown TreadType");
    return 0.0;
}

double HertzContact::force(double compression) const {
    assert(contactConstant > 0.0);
    if (compression <= 0.0) return 0.0; // loss of contact: no tension in a Hertz contact
    const double r = compression / contactConstant;
    // Hertz law P = (δ/G)^{3/2}; r·sqrt(r) avoids pow() in the per-step path.
    return r * std::sqrt(r);
}

double HertzContact::stiffness(double compression) const {
    assert(contactConstant > 0.0);
    if (compression <= 0.0) return 0.0;
    // d/dδ (δ/G)^{3/2} = (3/2) δ^{1/2} / G^{3/2}
    return 1.5 * std::sqrt(compression / contactConstant) / contactConstant;
}

double HertzContact::compressionForLoad(double load) const {
    assert(contactConstant > 0.0);
    if (load <= 0.0) return 0.0;
    // inverse of the Hertz law: δ = G P^{2/3}
    return contactConstant * std::cbrt(load * load);
}

double HertzContact::stiffnessAtLoad(double load) const {
    if (load <= 0.0) return 0.0;
    // k_H = (3/2) P0^{1/3} / G (docs/reference/contact-tables.md §1.1)
    return 1.5 * std::cbrt(load) / contactConstant;
}

} // namespace trackbed::contact
