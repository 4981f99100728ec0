#include "contact/elliptic_integrals.h"

#include <cassert>
#include <cmath>

namespace trackbed::contact {

CompleteEllipticIntegrals completeEllipticIntegrals(double kp) {
    assert(kp > 0.0 && kp <= 1.0);
    // Abramowitz & Stegun 17.6: AGM a_{n+1} = (a_n+b_n)/2, b_{n+1} = √(a_n b_n),
    // c_{n+1} = (a_n−b_n)/2; K = π/(2 a_N), E = K (1 − Σ_{n>=0} 2^{n−1} c_n²), c_0² = e².
    double a = 1.0, b = kp;
    double c2 = (1.0 - kp) * (1.0 + kp); // e², written so it is exact for k' near 1
    double sum = 0.5 * c2;
    double weight = 0.5;
    for (int i = 0; i < 40; ++i) {
        const double an = 0.5 * (a + b);
        const double cn = 0.5 * (a - b);
        b = std::sqrt(a * b);
        a = an;
        weight *= 2.0;
        sum += weight * cn * cn;
        if (std::fabs(cn) <= 1e-17 * a) break; // converges quadratically: ~5 passes
    }
    CompleteEllipticIntegrals r;
    r.K = M_PI / (2.0 * a);
    r.E = r.K * (1.0 - sum);
    return r;
}

} // namespace trackbed::contact
