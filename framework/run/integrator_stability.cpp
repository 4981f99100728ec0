// Stability of the fixed-step integrators on the damped oscillator; see integrator_stability.h.
#include "framework/run/integrator_stability.h"

#include "common/input_error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

namespace trackbed {

namespace {

double rk3Radius(double h, double omega, double c) {
    // Eigenvalues of [[0, 1], [−ω², −c]]: λ = (−c ± √(c² − 4ω²)) / 2.
    const std::complex<double> disc = std::sqrt(std::complex<double>(c * c - 4 * omega * omega, 0.0));
    double worst = 0.0;
    for (const std::complex<double> lambda : {(-c + disc) / 2.0, (-c - disc) / 2.0}) {
        const std::complex<double> z = h * lambda;
        worst = std::max(worst, std::abs(1.0 + z + z * z / 2.0 + z * z * z / 6.0));
    }
    return worst;
}

double verletRadius(double h, double omega, double c) {
    // One step on (x, v, a), a = the last evaluation's acceleration (fixed_step_verlet.h):
    //   v½ = v + h/2 a;  x' = x + h v½;  ṽ = v½ + h/2 a;  a' = −ω² x' − c ṽ;  v' = v½ + h/2 a'.
    const double w2 = omega * omega;
    Eigen::Matrix3d m;
    // rows: x', v', a' as functions of (x, v, a)
    const Eigen::RowVector3d xNew(1.0, h, 0.5 * h * h);
    const Eigen::RowVector3d vTilde(0.0, 1.0, h);
    const Eigen::RowVector3d aNew = -w2 * xNew - c * vTilde;
    const Eigen::RowVector3d vHalf(0.0, 1.0, 0.5 * h);
    m.row(0) = xNew;
    m.row(1) = vHalf + 0.5 * h * aNew;
    m.row(2) = aNew;
    return m.eigenvalues().cwiseAbs().maxCoeff();
}

} // namespace

double amplification(StepMethod method, double h, double omega, double damping) {
    return method == StepMethod::Rk3 ? rk3Radius(h, omega, damping) : verletRadius(h, omega, damping);
}

bool stableOnBox(StepMethod method, double h, double omegaMax, double dampingMax) {
    // 33 × 33 points: the regions are bounded by smooth curves, and the corners (the largest
    // ω and c) are on the grid.
    const int n = 32;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
            if (amplification(method, h, omegaMax * i / n, dampingMax * j / n) > 1.0 + 1e-9)
                return false;
    return true;
}

double largestStableStep(StepMethod method, double omegaMax, double dampingMax) {
    // Bracket: double an upper end until unstable (a box of zeros is stable at any step).
    double lo = 0.0, hi = 1e-6;
    while (stableOnBox(method, hi, omegaMax, dampingMax)) {
        lo = hi;
        hi *= 2;
        if (hi > 1e6) return hi;
    }
    while (hi - lo > 1e-4 * hi) {
        const double mid = 0.5 * (lo + hi);
        (stableOnBox(method, mid, omegaMax, dampingMax) ? lo : hi) = mid;
    }
    return lo;
}

namespace {

// Three significant digits: these are limits for a person to read, not data.
std::string short3(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

std::string describe(const LinearBlockBounds& b) {
    return "highest track frequency " + short3(b.maxFrequency / (2 * M_PI)) +
           " Hz, largest damping rate " + short3(b.maxDampingRate) + " 1/s";
}

// The largest step accepted (the stable step over the margin), rounded down to 3 digits.
std::string limitText(StepMethod m, const LinearBlockBounds& b) {
    const double limit = largestStableStep(m, b.maxFrequency, b.maxDampingRate) / kStabilityMargin;
    const double scale = std::pow(10.0, std::floor(std::log10(limit)) - 2);
    return short3(std::floor(limit / scale) * scale) + " s";
}

} // namespace

StepMethod chooseStepMethod(const std::string& caseId, const std::string& requested, double h,
                            const LinearBlockBounds& b, std::string& note) {
    note.clear();
    const InputLocation where{"case " + caseId, 0, "integrator"};
    StepMethod method;
    if (requested == "verlet") {
        method = StepMethod::Verlet;
    } else if (requested == "rk3") {
        method = StepMethod::Rk3;
    } else if (requested == "auto") {
        method = StepMethod::Verlet;
    } else {
        throw InputError(where, requested, "verlet, rk3 or auto");
    }
    const bool known = b.maxFrequency > 0 || b.maxDampingRate > 0;
    auto stable = [&](StepMethod m) {
        return !known || stableOnBox(m, kStabilityMargin * h, b.maxFrequency, b.maxDampingRate);
    };
    if (stable(method)) return method;
    if (requested == "auto" && stable(StepMethod::Rk3)) {
        note = "velocity Verlet is not stable at this step for this track model (" + describe(b) +
               "; Verlet up to " + limitText(StepMethod::Verlet, b) + "), RK3 used";
        return StepMethod::Rk3;
    }
    if (requested == "auto") {
        throw InputError(InputLocation{"case " + caseId, 0, "time_step"},
                         formatValue(h) + " s (integrator auto)",
                         "a step at which an integrator is stable for this track model (" +
                             describe(b) + "): up to " + limitText(StepMethod::Verlet, b) +
                             " with verlet, " + limitText(StepMethod::Rk3, b) + " with rk3");
    }
    const StepMethod other = method == StepMethod::Verlet ? StepMethod::Rk3 : StepMethod::Verlet;
    throw InputError(where, requested + " (time_step " + formatValue(h) + " s)",
                     "a step up to " + limitText(method, b) + " for " + requested +
                         " on this track model (" + describe(b) + "), or integrator=" +
                         (other == StepMethod::Rk3 ? "rk3" : "verlet") + " (up to " +
                         limitText(other, b) + ")");
}

} // namespace trackbed
