#include "contact/hertz_ellipse.h"

#include "common/input_error.h"
#include "contact/elliptic_integrals.h"

#include <cassert>
#include <cmath>
#include <sstream>

namespace trackbed::contact {
namespace {

// B/A as a function of k' = b/a (Timoshenko & Goodier §140, with (a/b)² = 1/k'²).
double curvatureRatioOf(double kp) {
    const double e2 = (1.0 - kp) * (1.0 + kp);
    if (e2 < 1e-7) {
        // Series of the same expression for small e² (K, E to O(e⁴)): 1 + (3/4)e² + O(e⁴);
        // below 1e-7 the AGM difference K − E would lose more digits than this series drops.
        return 1.0 + 0.75 * e2;
    }
    const CompleteEllipticIntegrals ke = completeEllipticIntegrals(kp);
    return (ke.E / (kp * kp) - ke.K) / (ke.K - ke.E);
}

// Illinois regula falsi on f(t) = ln ratio(e^t) − ln target, f(0) = −ln target < 0.
template <class F> double solveBracketed(const F& f, double target, double ratio) {
    double hi = 0.0, fhi = -target;
    double lo = -(2.0 / 3.0) * target - 0.5;
    double flo = f(lo);
    while (flo <= 0.0) {
        hi = lo;
        fhi = flo;
        lo = 2.0 * lo - 1.0;
        flo = f(lo);
        if (lo < -700.0)
            throw NumericalError("Hertz ellipse: no eccentricity for B/A = " + formatValue(ratio));
    }
    int side = 0;
    double t = hi;
    for (int it = 0; it < 200; ++it) {
        t = (lo * fhi - hi * flo) / (fhi - flo);
        const double ft = f(t);
        if (ft == 0.0 || (hi - lo) < 1e-15 || std::fabs(ft) < 1e-15) break;
        if (ft > 0.0) {
            lo = t;
            flo = ft;
            if (side == -1) fhi *= 0.5;
            side = -1;
        } else {
            hi = t;
            fhi = ft;
            if (side == 1) flo *= 0.5;
            side = 1;
        }
    }
    return t;
}

} // namespace

double wheelRollingCurvature(double rollingRadius, double contactAngle) {
    assert(rollingRadius > 0.0);
    return std::cos(contactAngle) / rollingRadius;
}

HertzCoefficients hertzCoefficients(double ratio) {
    assert(ratio >= 1.0 && std::isfinite(ratio));
    double kp = 1.0;
    if (ratio - 1.0 < 7.5e-8) {
        kp = std::sqrt(1.0 - (ratio - 1.0) / 0.75); // inverse of the small-e² series
    } else {
        // Solve ln(ratio(k')) = ln(target) in t = ln k'. The function is smooth and nearly
        // linear in t (ratio ≈ k'^{-π/2}, Brewe & Hamrock 1977, ASME J. Lubr. Technol.
        // 99:485), so secant steps from that guess converge in ~4 evaluations; a bracketed
        // Illinois regula falsi takes over if they ever misbehave.
        const double target = std::log(ratio);
        auto f = [&](double t) { return std::log(curvatureRatioOf(std::exp(t))) - target; };
        double t = -(2.0 / M_PI) * target;
        bool converged = false;
        {
            double t0 = t, f0 = f(t0);
            double t1 = t0 * 0.98 - 1e-3, f1 = f(t1);
            for (int it = 0; it < 20 && t1 < 0.0; ++it) {
                if (f1 == f0) break;
                const double t2 = t1 - f1 * (t1 - t0) / (f1 - f0);
                t0 = t1;
                f0 = f1;
                t1 = t2;
                if (!(t1 < 0.0)) break;
                f1 = f(t1);
                // f is ln(ratio) − ln(target): |f| <= 4e-15 is the round-off floor of the
                // AGM evaluation, i.e. B/A reproduced to ~1e-14.
                if (std::fabs(f1) <= 4e-15 || std::fabs(t1 - t0) < 1e-15) {
                    converged = true;
                    break;
                }
            }
            t = t1;
        }
        if (!converged) t = solveBracketed(f, target, ratio);
        kp = std::exp(t);
    }
    HertzCoefficients c;
    const CompleteEllipticIntegrals ke = completeEllipticIntegrals(kp);
    const double e2 = (1.0 - kp) * (1.0 + kp);
    // Timoshenko & Goodier §140: m = [2E(e)/(π(1−e²))]^{1/3}, n = m√(1−e²).
    c.m = std::cbrt(2.0 * ke.E / (M_PI * kp * kp));
    c.n = c.m * kp;
    // approach δ = 3N(k₁+k₂)K/(2a) rewritten relative to the sphere: G₈ = 2K/(π m)
    c.approach = 2.0 * ke.K / (M_PI * c.m);
    c.eccentricity = std::sqrt(e2);
    return c;
}

HertzCoefficients hertzCoefficientsForAngle(double theta) {
    assert(theta > 0.0 && theta <= 0.5 * M_PI + 1e-15);
    // cos θ = (B − A)/(A + B)  ⇒  B/A = (1 + cos θ)/(1 − cos θ)
    const double c = std::max(0.0, std::cos(theta));
    return hertzCoefficients((1.0 + c) / (1.0 - c));
}

HertzEllipseShape calcHertzEllipseShape(const ContactCurvatures& k, const ElasticMaterial& wheel,
                                        const ElasticMaterial& rail) {
    HertzEllipse r;
    r.curvatureA = 0.5 * (k.wheelRolling + k.railRolling);
    r.curvatureB = 0.5 * (k.wheelLateral + k.railLateral);
    if (!(r.curvatureA > 0.0) || !(r.curvatureB > 0.0)) {
        std::ostringstream s;
        s << "Hertz ellipse: relative curvatures A = " << r.curvatureA << " 1/m, B = "
          << r.curvatureB << " 1/m; both must be > 0 for an elliptic contact";
        throw NumericalError(s.str());
    }
    const double sum = r.curvatureA + r.curvatureB;
    const double larger = std::max(r.curvatureA, r.curvatureB);
    const double smaller = std::min(r.curvatureA, r.curvatureB);
    r.theta = std::acos(std::min(1.0, (larger - smaller) / sum));
    const HertzCoefficients c = hertzCoefficients(larger / smaller);
    // k_i = (1 − ν_i²)/(π E_i)   (Timoshenko & Goodier §140)
    const double kSum = (1.0 - wheel.poissonRatio * wheel.poissonRatio) / (M_PI * wheel.youngModulus) +
                        (1.0 - rail.poissonRatio * rail.poissonRatio) / (M_PI * rail.youngModulus);
    // c0 per unit load: a = m [3πN(k₁+k₂)/(4(A+B))]^{1/3}
    const double c0Unit = std::cbrt(3.0 * M_PI * kSum / (4.0 * sum));
    // δ = 3N(k₁+k₂)K(e)/(2a) with K = G₈ π m / 2  ⇒  δ/N^{2/3} = 3 kSum G₈ π /(4 c0Unit)
    r.contactConstant = 3.0 * kSum * c.approach * M_PI / (4.0 * c0Unit);
    // the long axis lies along the smaller relative curvature
    const double longAxis = c.m * c0Unit, shortAxis = c.n * c0Unit;
    r.a = r.curvatureA <= r.curvatureB ? longAxis : shortAxis;
    r.b = r.curvatureA <= r.curvatureB ? shortAxis : longAxis;
    r.approach = r.contactConstant;
    return {r};
}

HertzEllipse HertzEllipseShape::atLoad(double load) const {
    HertzEllipse r = unit;
    const double s = load > 0.0 ? std::cbrt(load) : 0.0;
    r.a *= s;
    r.b *= s;
    r.approach *= s * s;
    return r;
}

HertzEllipse calcHertzEllipse(const ContactCurvatures& k, double load,
                              const ElasticMaterial& wheel, const ElasticMaterial& rail) {
    return calcHertzEllipseShape(k, wheel, rail).atLoad(load);
}

} // namespace trackbed::contact
