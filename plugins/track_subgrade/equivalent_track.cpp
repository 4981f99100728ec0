#include "plugins/track_subgrade/equivalent_track.h"
#include "plugins/track_subgrade/equivalent_track_cache.h"

#include "plugins/track_subgrade/nonnegative_least_squares.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace trackbed::track_subgrade {

namespace {

using Complex = std::complex<double>;

// One oscillator's receptance per unit compliance: 1 / (1 − r² + 2iζr), r = ω/ω_k.
Complex oscillatorShape(double omega, double naturalFrequency, double dampingRatio) {
    const double r = omega / naturalFrequency;
    return 1.0 / Complex(1.0 - r * r, 2.0 * dampingRatio * r);
}

std::vector<double> logGrid(double lowHz, double highHz, int perOctave) {
    std::vector<double> out;
    const int count = static_cast<int>(std::floor(perOctave * std::log2(highHz / lowHz) + 1e-9)) + 1;
    for (int i = 0; i < count; ++i) out.push_back(2.0 * M_PI * lowHz * std::exp2(double(i) / perOctave));
    return out;
}

} // namespace

double EquivalentTrack::staticCompliance() const {
    double c = quasiStaticCompliance;
    for (double a : compliance) c += a;
    return c;
}

Complex EquivalentTrack::receptance(double omega) const {
    Complex h = quasiStaticCompliance;
    for (int k = 0; k < size(); ++k)
        h += compliance[k] * oscillatorShape(omega, naturalFrequency[k], dampingRatio[k]);
    return h;
}

double EquivalentTrack::maxFrequency() const {
    double m = 0.0;
    for (double w : naturalFrequency) m = std::max(m, w);
    return m;
}

double EquivalentTrack::maxDampingRate() const {
    double m = 0.0;
    for (int k = 0; k < size(); ++k) m = std::max(m, 2.0 * dampingRatio[k] * naturalFrequency[k]);
    return m;
}

EquivalentTrackDynamics::EquivalentTrackDynamics(const EquivalentTrack& eq) {
    for (int k = 0; k < eq.size(); ++k) {
        const double w = eq.naturalFrequency[k];
        gain.push_back(w * w * eq.compliance[k]);
        stiffness.push_back(w * w);
        damping.push_back(2.0 * eq.dampingRatio[k] * w);
    }
}

std::vector<double> equivalentTrackSampleFrequencies(const EquivalentTrackFitSettings& s) {
    return logGrid(s.fitLowHz, s.fitHighHz, s.samplesPerOctave);
}

EquivalentTrack fitEquivalentTrack(const std::vector<double>& omega, const std::vector<Complex>& target,
                                   const EquivalentTrackFitSettings& s) {
    // Dictionary: every (frequency, damping ratio) within the limits, then the constant c₀.
    std::vector<double> colFrequency, colDamping;
    double topHz = s.fitHighHz;
    if (s.maxFrequency > 0.0) topHz = std::min(topHz, s.maxFrequency / (2.0 * M_PI));
    if (topHz >= s.dictionaryLowHz) {
        for (double w : logGrid(s.dictionaryLowHz, topHz, s.oscillatorsPerOctave))
            for (double z : s.dampingRatios) {
                if (s.maxDampingRate > 0.0 && 2.0 * z * w > s.maxDampingRate) continue;
                colFrequency.push_back(w);
                colDamping.push_back(z);
            }
    }
    const int oscillators = static_cast<int>(colFrequency.size());
    const int cols = oscillators + 1;
    const int m = static_cast<int>(omega.size());

    // Rows: real and imaginary parts of H_eq(ω_j)/H(ω_j) − 1, so the residual is the complex
    // relative error at each sample (it bounds both the magnitude and the phase error).
    // Columns scaled to unit norm: NNLS brings in the column of largest gradient, and without
    // the scaling the sharp lightly damped terms would always win and the fit would need many
    // more of them.
    Eigen::MatrixXd a(2 * m, cols);
    Eigen::VectorXd b(2 * m);
    for (int j = 0; j < m; ++j) {
        const Complex weight = 1.0 / target[j];
        for (int c = 0; c < cols; ++c) {
            const Complex t = (c < oscillators ? oscillatorShape(omega[j], colFrequency[c], colDamping[c])
                                               : Complex(1.0)) * weight;
            a(2 * j, c) = t.real();
            a(2 * j + 1, c) = t.imag();
        }
        b[2 * j] = 1.0;
        b[2 * j + 1] = 0.0;
    }
    const Eigen::VectorXd norms = a.colwise().norm().transpose();
    for (int c = 0; c < cols; ++c) a.col(c) /= norms[c];

    const double target2 = s.targetError * s.targetError;
    auto withinTarget = [&](const Eigen::VectorXd& x) {
        const Eigen::VectorXd r = a * x - b;
        for (int j = 0; j < m; ++j)
            if (r[2 * j] * r[2 * j] + r[2 * j + 1] * r[2 * j + 1] > target2) return false;
        return true;
    };
    const NonNegativeLeastSquaresResult fit = solveNonNegativeLeastSquares(a, b, withinTarget);

    EquivalentTrack eq;
    for (int c = 0; c < oscillators; ++c) {
        const double x = fit.x[c] / norms[c];
        if (x <= 0.0) continue;
        eq.naturalFrequency.push_back(colFrequency[c]);
        eq.dampingRatio.push_back(colDamping[c]);
        eq.compliance.push_back(x);
    }
    eq.quasiStaticCompliance = fit.x[oscillators] / norms[oscillators];
    eq.checkLowHz = s.checkLowHz;
    eq.checkHighHz = s.checkHighHz;
    for (int j = 0; j < m; ++j) {
        const double f = omega[j] / (2.0 * M_PI);
        if (f < s.checkLowHz * (1 - 1e-9) || f > s.checkHighHz * (1 + 1e-9)) continue;
        const Complex ratio = eq.receptance(omega[j]) / target[j];
        eq.maxMagnitudeError = std::max(eq.maxMagnitudeError, std::abs(std::abs(ratio) - 1.0));
        eq.maxPhaseError = std::max(eq.maxPhaseError, std::abs(std::arg(ratio)));
    }
    return eq;
}

std::vector<RailPoint> equivalentTrackMatchPoints(const track::ReducedModel& rm, double fastenerSpacing) {
    const double start = std::max(rm.railStart(0), rm.railStart(1));
    const double end = std::min(rm.railEnd(0), rm.railEnd(1));
    const double mid = 0.5 * (start + end);
    return {{0, mid}, {0, std::min(end, mid + 0.5 * fastenerSpacing)}};
}

namespace {

EquivalentTrack fitEquivalentTrackOfSection(const track::ReducedModel& rm, double fastenerSpacing,
                                            bool diagonalDamping, double maxFrequency,
                                            double maxDampingRate) {
    EquivalentTrackFitSettings settings;
    settings.maxFrequency = maxFrequency;
    settings.maxDampingRate = maxDampingRate;
    const std::vector<double> omega = equivalentTrackSampleFrequencies(settings);
    std::vector<double> withStatic = omega;
    withStatic.insert(withStatic.begin(), 0.0);
    const Eigen::MatrixXcd h =
        calcPointReceptance(rm, equivalentTrackMatchPoints(rm, fastenerSpacing), withStatic, diagonalDamping);
    std::vector<Complex> target(omega.size());
    for (size_t j = 0; j < omega.size(); ++j) {
        const Eigen::Index c = static_cast<Eigen::Index>(j + 1);
        target[j] = 0.5 * (h(0, c) + h(1, c));
    }
    EquivalentTrack eq = fitEquivalentTrack(omega, target, settings);
    eq.sectionStaticCompliance = 0.5 * (h(0, 0) + h(1, 0)).real();
    return eq;
}

} // namespace

EquivalentTrack equivalentTrackOfSection(const track::ReducedModel& rm, double fastenerSpacing,
                                         bool diagonalDamping, double maxFrequency,
                                         double maxDampingRate, ModelStore* store,
                                         const std::string& cacheDir) {
    // The fit is a function of these inputs and of its code only: parallel cases on one track
    // share one, later processes load it.
    std::ostringstream key;
    key.precision(17);
    key << "track_subgrade/equivalent/" << rm.hash << ' ' << equivalentTrackCodeVersion() << ' '
        << diagonalDamping << ' ' << fastenerSpacing << ' ' << maxFrequency << ' ' << maxDampingRate;
    auto fit = [&] {
        const std::string path = cacheDir.empty() ? "" : equivalentTrackCachePath(cacheDir, key.str());
        if (!path.empty())
            if (auto cached = loadEquivalentTrack(path, key.str())) return *cached;
        EquivalentTrack eq =
            fitEquivalentTrackOfSection(rm, fastenerSpacing, diagonalDamping, maxFrequency, maxDampingRate);
        if (!path.empty()) (void)saveEquivalentTrack(path, key.str(), eq);
        return eq;
    };
    if (store == nullptr) return fit();
    return *std::static_pointer_cast<const EquivalentTrack>(store->getOrMake(
        key.str(), [&]() -> std::shared_ptr<const void> { return std::make_shared<const EquivalentTrack>(fit()); }));
}

double solveHertzOnCompliance(double compression, double compliance, double contactConstant, double guess) {
    if (compression <= 0.0) return 0.0;
    const double g15 = std::pow(contactConstant, 1.5);
    auto hertz = [&](double d) { return d > 0.0 ? std::pow(d / contactConstant, 1.5) : 0.0; };
    if (compliance <= 0.0) return hertz(compression);
    double p = std::max(0.0, guess);
    for (int it = 0; it < 100; ++it) {
        const double d = compression - compliance * p;
        const double f = p - hertz(d);
        // The joint solver's tolerance scale (1e-6 N per newton of load) made finer: the
        // iteration is scalar and converges quadratically.
        if (std::abs(f) <= 1e-9 * (1.0 + p)) return p;
        const double slope = 1.0 + (d > 0.0 ? compliance * 1.5 * std::sqrt(d) / g15 : 0.0);
        p = std::max(0.0, p - f / slope);
    }
    return p;
}

std::string equivalentTrackSummaryJson(const EquivalentTrack& eq) {
    std::ostringstream j;
    j.precision(10);
    j << "{\"oscillators\": " << eq.size() << ", \"quasi_static_compliance_m_N\": " << eq.quasiStaticCompliance
      << ", \"static_stiffness_N_m\": " << 1.0 / eq.staticCompliance()
      << ", \"section_static_stiffness_N_m\": " << 1.0 / eq.sectionStaticCompliance
      << ", \"max_frequency_Hz\": " << eq.maxFrequency() / (2 * M_PI)
      << ", \"max_damping_rate_per_s\": " << eq.maxDampingRate() << ", \"check_band_Hz\": [" << eq.checkLowHz
      << ", " << eq.checkHighHz << "], \"max_magnitude_error\": " << eq.maxMagnitudeError
      << ", \"max_phase_error_deg\": " << eq.maxPhaseError * 180.0 / M_PI << "}";
    return j.str();
}

} // namespace trackbed::track_subgrade
