// The friction-wedge force law; see friction_wedge.h.
#include "vehicles/friction_wedge.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace trackbed::vehicles {

WedgeProblem checkFrictionWedge(const FrictionWedgeParameters& p) {
    if (!(p.count >= 1 && p.count <= 8)) return {"count", "an integer from 1 to 8 (the wedges at one bogie side)"};
    if (!(p.wedgeAngle > 0 && p.wedgeAngle < M_PI / 2))
        return {"wedge_angle_deg", "an angle between the inclined face and the column face in (0, 90) degrees"};
    if (!(p.columnFriction > 0 && p.columnFriction <= 1))
        return {"mu_column", "a friction coefficient in (0, 1] (a wedge without column friction damps nothing)"};
    if (!(p.slopeFriction >= 0 && p.slopeFriction <= 1)) return {"mu_slope", "a friction coefficient in [0, 1]"};
    if (!(p.springStiffness > 0)) return {"spring_k", "a positive spring stiffness per wedge (N/m)"};
    if (p.damping == WedgeDamping::Constant && !(p.springDeflection > 0))
        return {"preload_deflection", "a positive preload deflection of the control springs (m)"};
    if (!(p.springDeflection >= 0 && std::isfinite(p.springDeflection)))
        return {"preload_deflection", "a spring deflection >= 0 (m)"};
    if (!(p.slipVelocity > 0 && std::isfinite(p.slipVelocity))) return {"slip_velocity", "a positive velocity (m/s)"};
    // The factors' denominators (friction_wedge.h) must be positive, or the wedge locks: the
    // inclined face cannot push it down the column (compression) or let it rise (extension).
    const double theta = p.wedgeAngle, phi = std::atan(p.slopeFriction);
    if (!(theta + phi < M_PI / 2 && std::tan(theta + phi) > p.columnFriction))
        return {"wedge_angle_deg",
                "a wedge that slides when the bolster moves down: tan(wedge angle + atan(mu_slope)) > mu_column "
                "with wedge angle + atan(mu_slope) < 90 degrees (otherwise the wedge locks)"};
    if (!(std::tan(theta - phi) + p.columnFriction > 0))
        return {"wedge_angle_deg",
                "a wedge that slides when the bolster rises: tan(wedge angle - atan(mu_slope)) > -mu_column "
                "(otherwise the wedge locks)"};
    return {};
}

FrictionWedge::FrictionWedge(const FrictionWedgeParameters& parameters) : p_(parameters) {
    assert(checkFrictionWedge(p_).empty());
    const double phi = std::atan(p_.slopeFriction);
    // Statics of the massless wedge with both faces at limiting friction,
    // docs/reference/vehicle-parameters.md §5.1, eq. (5.3) and (5.4).
    compressionFactor_ = 1.0 / (std::tan(p_.wedgeAngle + phi) - p_.columnFriction);
    extensionFactor_ = 1.0 / (std::tan(p_.wedgeAngle - phi) + p_.columnFriction);
}

double FrictionWedge::calcSpringForce(double compression) const {
    const double k = p_.count * p_.springStiffness;
    // P = n k δ_c (constant) or n k (δ0 + d_z) (variable): vehicle-parameters.md §5.1.
    if (p_.damping == WedgeDamping::Constant) return k * p_.springDeflection;
    // A wedge spring cannot pull: beyond its free length the wedge is unloaded.
    return k * std::max(0.0, p_.springDeflection + compression);
}

double FrictionWedge::calcNormalForce(double compression, double compressionRate) const {
    const double mean = 0.5 * (compressionFactor_ + extensionFactor_);
    const double half = 0.5 * (compressionFactor_ - extensionFactor_);
    // The direction factor switches with the sign of the vertical sliding over the same
    // velocity scale as the friction itself (docs/reference/vehicle-parameters.md §5.2).
    return calcSpringForce(compression) * (mean + half * std::tanh(compressionRate / p_.slipVelocity));
}

std::array<double, 2> FrictionWedge::calcForceOnSideFrame(double compression, double lateralRate,
                                                          double compressionRate) const {
    const double n = calcNormalForce(compression, compressionRate);
    const double speed = std::hypot(lateralRate, compressionRate);
    const double u = speed / p_.slipVelocity;
    // tanh(u)/|ḋ|, continuous at rest: tanh u = u − u³/3 + O(u⁵), so below u = 1e-4 the
    // series is exact to 1e-16 relative.
    const double perSpeed = u < 1e-4 ? (1.0 - u * u / 3.0) / p_.slipVelocity : std::tanh(u) / speed;
    // Coulomb friction regularised by tanh, the form of the dynamic-friction term of Brown &
    // McPhee (2016) (docs/reference/vehicle-parameters.md §5.2), opposing the sliding of the
    // side frame relative to the bolster.
    const double f = -p_.columnFriction * n * perSpeed;
    return {f * lateralRate, f * compressionRate};
}

double FrictionWedge::calcCoulombFriction(double compression, bool compressing) const {
    return p_.columnFriction * calcSpringForce(compression) * (compressing ? compressionFactor_ : extensionFactor_);
}

double FrictionWedge::calcCoulombLateralFriction(double compression) const {
    return p_.columnFriction * calcSpringForce(compression) * 0.5 * (compressionFactor_ + extensionFactor_);
}

double FrictionWedge::calcCoulombEquivalentDamping(WedgeSliding direction, double x, double omega) const {
    assert(x > 0 && omega > 0);
    double energy = 0.0; // dissipated per cycle (J)
    if (direction == WedgeSliding::Lateral) {
        // Four strokes of length X against the mean friction (d_z stays 0): E = 4 F̄ X,
        // closed-forms.md §6.2.
        energy = 4.0 * x * calcCoulombLateralFriction(0.0);
    } else {
        // Each half cycle sweeps d_z over [−X, X] once, compressing then extending:
        // E = μ_c (g_c + g_e) ∫ P(d) dd, docs/reference/closed-forms.md §6.2.
        double integralOfP = 2.0 * x * calcSpringForce(0.0);
        if (p_.damping == WedgeDamping::Variable && x > p_.springDeflection)
            integralOfP = p_.count * p_.springStiffness * 0.5 * (x + p_.springDeflection) * (x + p_.springDeflection);
        energy = p_.columnFriction * (compressionFactor_ + extensionFactor_) * integralOfP;
    }
    // Equal energy per cycle: c_eq π ω X² = E (closed-forms.md §6.2).
    return energy / (M_PI * omega * x * x);
}

double FrictionWedge::calcEquivalentDamping(WedgeSliding direction, double x, double omega) const {
    assert(x > 0 && omega > 0);
    // The trapezoidal rule converges geometrically for a smooth periodic integrand, at a rate
    // set by the width of its transitions, about v_s / (ω X) in phase (Trefethen & Weideman
    // 2014, SIAM Review 56(3)): 20 points per transition width and at least 4096.
    const double ratio = omega * x / p_.slipVelocity;
    const long points = std::clamp(static_cast<long>(std::ceil(40.0 * M_PI * ratio)), 4096L, 1L << 22);
    double sum = 0.0;
    for (long i = 0; i < points; ++i) {
        const double phase = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(points);
        const double position = x * std::sin(phase), rate = x * omega * std::cos(phase);
        if (direction == WedgeSliding::Lateral) {
            sum -= calcForceOnSideFrame(0.0, rate, 0.0)[0] * rate;
        } else {
            sum -= calcForceOnSideFrame(position, 0.0, rate)[1] * rate;
        }
    }
    // E = ∫ (−F·ḋ) dt over one period 2π/ω.
    const double energy = sum * (2.0 * M_PI / omega) / static_cast<double>(points);
    return energy / (M_PI * omega * x * x);
}

double FrictionWedge::calcLargestSlipDamping(double compression) const {
    // ∂F/∂v = (μ_c P / v_s) sech²u (ḡ + Δg tanh u) ≤ μ_c P max(g_c, g_e) / v_s along the
    // vertical, and μ_c N tanh(u)/|ḋ| ≤ μ_c N / v_s across it
    // (docs/reference/vehicle-parameters.md §5.2).
    const double p = std::max(calcSpringForce(compression), calcSpringForce(0.0));
    return p_.columnFriction * p * std::max(compressionFactor_, extensionFactor_) / p_.slipVelocity;
}

} // namespace trackbed::vehicles
