#include "plugins/winkler_beam/modal_winkler_beam.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace trackbed::winkler_beam {

ModalWinklerBeam::ModalWinklerBeam(const WinklerBeamProperties& p, double start, double length,
                                   double cutoffFrequency)
    : properties_(p), start_(start), length_(length) {
    if (!(length > 0) || !(p.bendingStiffness > 0) || !(p.massPerLength > 0) ||
        !(p.foundationStiffness > 0) || !(p.foundationDamping >= 0))
        throw std::invalid_argument("ModalWinklerBeam: length, EI, m and k must be positive, c not negative");
    modalMass_ = 0.5 * p.massPerLength * length;
    beta_ = p.beta();
    influenceScale_ = beta_ / (2.0 * p.foundationStiffness);
    endClearance_ = endClearance(p);
    // ω_n² = (EI κ_n⁴ + k)/m ≤ ω_c² for κ_n ≤ κ_c = ((m ω_c² − k)/EI)^{1/4}.
    const double excess = p.massPerLength * cutoffFrequency * cutoffFrequency - p.foundationStiffness;
    const double kappaCut = excess > 0 ? std::pow(excess / p.bendingStiffness, 0.25) : 0.0;
    const int n = static_cast<int>(std::floor(kappaCut * length / M_PI));
    omegaSquared_.resize(n);
    modalCompliance_.resize(n);
    for (int i = 0; i < n; ++i) {
        const double kappa = (i + 1) * M_PI / length;
        // Frýba (1972), simply supported beam on an elastic foundation: ω_n² = (EI κ_n⁴ + k)/m.
        const double w2 = (p.bendingStiffness * std::pow(kappa, 4) + p.foundationStiffness) / p.massPerLength;
        omegaSquared_[i] = w2;
        modalCompliance_[i] = 1.0 / (modalMass_ * w2);
    }
    const int points = 32 * std::max(n, 1);
    tableStep_ = M_PI / points;
    cosineSum_ = Eigen::VectorXd::Zero(points + 1);
    cosineSumSlope_ = Eigen::VectorXd::Zero(points + 1);
    for (int t = 0; t <= points; ++t) {
        const double theta = t * tableStep_;
        // cos(nθ) and sin(nθ) by the same three-term recurrence as the mode shapes.
        const double twoCos = 2.0 * std::cos(theta);
        double cPrev = 1.0, c = std::cos(theta), sPrev = 0.0, sn = std::sin(theta);
        double sum = 0.0, slope = 0.0;
        for (int i = 0; i < n; ++i) {
            sum += c * modalCompliance_[i];
            slope -= (i + 1) * sn * modalCompliance_[i];
            const double cNext = twoCos * c - cPrev, sNext = twoCos * sn - sPrev;
            cPrev = c;
            c = cNext;
            sPrev = sn;
            sn = sNext;
        }
        cosineSum_[t] = sum;
        cosineSumSlope_[t] = slope;
    }
}

double ModalWinklerBeam::cosineSum(double theta) const {
    // Even and 2π-periodic: fold θ into [0, π].
    theta = std::fmod(std::abs(theta), 2 * M_PI);
    if (theta > M_PI) theta = 2 * M_PI - theta;
    const int last = static_cast<int>(cosineSum_.size()) - 1;
    const int i = std::min(static_cast<int>(theta / tableStep_), last - 1);
    const double h = tableStep_, t = (theta - i * h) / h;
    // Cubic Hermite basis on [θ_i, θ_i+1].
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * cosineSum_[i] + (t3 - 2 * t2 + t) * h * cosineSumSlope_[i] +
           (-2 * t3 + 3 * t2) * cosineSum_[i + 1] + (t3 - t2) * h * cosineSumSlope_[i + 1];
}

double ModalWinklerBeam::modalStaticCompliance(double x1, double x2) const {
    if (modeCount() == 0) return 0.0;
    const double a = M_PI * (x1 - start_) / length_, b = M_PI * (x2 - start_) / length_;
    // sin(na) sin(nb) = ½ [cos(n(a − b)) − cos(n(a + b))].
    return 0.5 * (cosineSum(a - b) - cosineSum(a + b));
}

double ModalWinklerBeam::maxFrequency() const {
    return modeCount() > 0 ? std::sqrt(omegaSquared_[modeCount() - 1]) : 0.0;
}

double ModalWinklerBeam::endClearance(const WinklerBeamProperties& properties) {
    // e^{−2βd} = 1e-6.
    return std::log(1e6) / (2.0 * properties.beta());
}

bool ModalWinklerBeam::covers(double x) const {
    const double d = endClearance();
    return x >= start_ + d && x <= start_ + length_ - d;
}

void ModalWinklerBeam::modeShapes(double x, double* phi) const {
    const int n = modeCount();
    if (n == 0) return;
    const double theta = M_PI * (x - start_) / length_;
    // sin((n+1)θ) = 2 cos θ sin(nθ) − sin((n−1)θ): one sine and one cosine per point; the
    // recurrence's rounding grows about linearly with n (a few hundred modes: ~1e-13).
    const double twoCos = 2.0 * std::cos(theta);
    double previous = 0.0, current = std::sin(theta);
    for (int i = 0; i < n; ++i) {
        phi[i] = current;
        const double next = twoCos * current - previous;
        previous = current;
        current = next;
    }
}

double ModalWinklerBeam::modalStaticCompliance(const double* phi1, const double* phi2) const {
    double sum = 0.0;
    for (int i = 0; i < modeCount(); ++i) sum += phi1[i] * phi2[i] * modalCompliance_[i];
    return sum;
}

double ModalWinklerBeam::staticInfluence(double distance) const {
    const double u = beta_ * std::abs(distance);
    // Hetényi (1946), infinite beam under a concentrated force (winkler_foundation.cpp).
    return influenceScale_ * std::exp(-u) * (std::cos(u) + std::sin(u));
}

double ModalWinklerBeam::residualCompliance(double x1, const double* phi1, double x2,
                                            const double* phi2) const {
    return staticInfluence(x1 - x2) - modalStaticCompliance(phi1, phi2);
}

} // namespace trackbed::winkler_beam
