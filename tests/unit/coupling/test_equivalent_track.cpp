// The off-section track (plugins/track_subgrade/equivalent_track.h) on the small test track
// (tests/data/small-track.toml): the section's point receptance (section_receptance.h) against
// a dense complex solve and the exact statics, and the fitted equivalent track against the
// section's receptance (within 10 % in magnitude over 0.5–300 Hz, between the fit samples
// too), inside the section's stability bounds, with equations that reproduce its receptance.
#include "plugins/track_subgrade/coupled_track.h"
#include "plugins/track_subgrade/equivalent_track.h"
#include "plugins/track_subgrade/reduced_model_source.h"
#include "plugins/track_subgrade/section_receptance.h"

#include "contact/hertz_contact.h"

#include "framework/run/process_model_store.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using namespace trackbed;
using namespace trackbed::track_subgrade;
using Complex = std::complex<double>;

namespace {

constexpr double kSpacing = 0.6; // tests/data/small-track.toml, [fastener] spacing

// One store for the file, as the host keeps one per process: each fit is made once.
ModelStore* store() {
    static ProcessModelStore models;
    return &models;
}

std::shared_ptr<const track::ReducedModel> smallTrack() {
    static const auto model = loadOrBuildReducedModel(std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml",
                                                      {}, std::string(TRACKBED_BINARY_DIR) + "/tests/unit/coupling/cache",
                                                      nullptr);
    return model;
}

// H(ω) by a dense complex LU of Λ − ω² I + iω D (the definition, section_receptance.h).
Complex directReceptance(const track::ReducedModel& rm, const RailPoint& p, double w) {
    const int nd = rm.dynamicCount;
    Eigen::VectorXd row(rm.size());
    rm.railVerticalRow(p.rail, p.x, row.data());
    Eigen::MatrixXcd a = Complex(0.0, w) * rm.damping.topLeftCorner(nd, nd).cast<Complex>();
    a.diagonal() += (rm.omegaSquared.head(nd).array() - w * w).matrix().cast<Complex>();
    const Eigen::VectorXcd h = row.head(nd).cast<Complex>();
    Complex out = h.transpose() * a.partialPivLu().solve(h);
    double weights[4];
    const int node = rm.railHermite(p.rail, p.x, weights);
    const int first = rm.railDofIndex(p.rail, node, 0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            out += weights[i] * weights[j] * rm.quasiStaticRailFlexibility(first + i, first + j);
    return out;
}

std::vector<double> hz(std::initializer_list<double> f) {
    std::vector<double> w;
    for (double v : f) w.push_back(2.0 * M_PI * v);
    return w;
}

} // namespace

TEST(SectionReceptance, HessenbergPathEqualsADenseSolve) {
    const auto rm = smallTrack();
    ASSERT_FALSE(rm->dampingIsDiagonal);
    const auto points = equivalentTrackMatchPoints(*rm, kSpacing);
    const std::vector<double> w = hz({0.5, 4.8, 20.0, 47.0, 150.0, 300.0, 600.0});
    const Eigen::MatrixXcd h = calcPointReceptance(*rm, points, w, false);
    for (size_t p = 0; p < points.size(); ++p)
        for (size_t f = 0; f < w.size(); ++f) {
            const Complex ref = directReceptance(*rm, points[p], w[f]);
            // Both backward stable; the problem's condition (lightly damped modes near ω) costs
            // a few digits of the 16: 1e-9 relative is a wide margin over round-off.
            EXPECT_LE(std::abs(h(p, f) / ref - 1.0), 1e-9) << "point " << p << ", " << w[f] / (2 * M_PI) << " Hz";
        }
}

TEST(SectionReceptance, StaticLimitIsTheModelsExactCompliance) {
    const auto rm = smallTrack();
    const auto points = equivalentTrackMatchPoints(*rm, kSpacing);
    const Eigen::MatrixXcd h = calcPointReceptance(*rm, points, {0.0}, false);
    for (size_t p = 0; p < points.size(); ++p) {
        Eigen::VectorXd row(rm->size());
        rm->railVerticalRow(points[p].rail, points[p].x, row.data());
        // Every coordinate statically: q = g/ω² (track/reduced_model.h), w = Σ row² / ω². The
        // receptance takes the quasi-static part from the full-order flexibility minus the
        // dynamic share, which equals this sum to the reduction's static exactness (1e-9
        // relative, docs/reduction.md); 1e-8 leaves room for that.
        const double exact = row.cwiseAbs2().cwiseQuotient(rm->omegaSquared).sum();
        EXPECT_NEAR(h(p, 0).real() / exact, 1.0, 1e-8);
        EXPECT_NEAR(h(p, 0).imag(), 0.0, 1e-12 * exact);
    }
}

TEST(SectionReceptance, DiagonalDampingPathEqualsTheHessenbergPath) {
    // The same model with its damping block replaced by its diagonal, through both paths.
    track::ReducedModel diagonal = *smallTrack();
    const Eigen::VectorXd d = diagonal.damping.diagonal();
    diagonal.damping = d.asDiagonal();
    const auto points = equivalentTrackMatchPoints(diagonal, kSpacing);
    const std::vector<double> w = hz({1.0, 10.0, 100.0, 280.0});
    const Eigen::MatrixXcd hessenberg = calcPointReceptance(diagonal, points, w, false);
    const Eigen::MatrixXcd modal = calcPointReceptance(diagonal, points, w, true);
    for (Eigen::Index i = 0; i < hessenberg.size(); ++i)
        EXPECT_LE(std::abs(hessenberg(i) / modal(i) - 1.0), 1e-9);
}

TEST(EquivalentTrack, MatchesTheSectionWithinTenPercentFromHalfToThreeHundredHertz) {
    const auto rm = smallTrack();
    const CoupledTrack ct = prepareCoupledTrack(rm, kSpacing, false, store());
    const EquivalentTrack& eq = ct.equivalent;
    ASSERT_GT(eq.size(), 0);
    // 96 per octave: four times the fit's samples, so three in four lie between them.
    EquivalentTrackFitSettings dense;
    dense.fitLowHz = 0.5;
    dense.fitHighHz = 300.0;
    dense.samplesPerOctave = 96;
    const std::vector<double> w = equivalentTrackSampleFrequencies(dense);
    const Eigen::MatrixXcd h = calcPointReceptance(*rm, equivalentTrackMatchPoints(*rm, kSpacing), w, false);
    double worstMagnitude = 0.0, worstPhase = 0.0;
    for (size_t f = 0; f < w.size(); ++f) {
        const Complex section = 0.5 * (h(0, f) + h(1, f));
        const Complex ratio = eq.receptance(w[f]) / section;
        worstMagnitude = std::max(worstMagnitude, std::abs(std::abs(ratio) - 1.0));
        worstPhase = std::max(worstPhase, std::abs(std::arg(ratio)));
    }
    std::printf("%d oscillators; worst over 0.5-300 Hz: magnitude %.2f %%, phase %.2f deg (fit samples: %.2f %%, %.2f deg)\n",
                eq.size(), 100 * worstMagnitude, worstPhase * 180 / M_PI, 100 * eq.maxMagnitudeError,
                eq.maxPhaseError * 180 / M_PI);
    EXPECT_LE(worstMagnitude, 0.10);
    // A complex relative error of 10 % bounds the phase error by asin(0.1) = 5.7°.
    EXPECT_LE(worstPhase, std::asin(0.10));
    EXPECT_LE(eq.maxMagnitudeError, 0.10);
    // Statics: the fit starts at 0.25 Hz, where the section is within 0.1 % of static.
    EXPECT_NEAR(eq.staticCompliance() / eq.sectionStaticCompliance, 1.0, 0.02);
}

TEST(EquivalentTrack, IsPassiveAndInsideTheSectionsStabilityBounds) {
    const auto rm = smallTrack();
    const CoupledTrack ct = prepareCoupledTrack(rm, kSpacing, false, store());
    const EquivalentTrack& eq = ct.equivalent;
    for (int k = 0; k < eq.size(); ++k) {
        EXPECT_GT(eq.compliance[k], 0.0);
        EXPECT_GT(eq.dampingRatio[k], 0.0);
    }
    EXPECT_GE(eq.quasiStaticCompliance, 0.0);
    // The section's own bounds (highest dynamic frequency, largest damping eigenvalue) are the
    // bounds of everything integrated: the integrators' limits do not move.
    const double sectionFrequency = std::sqrt(rm->omegaSquared[rm->dynamicCount - 1]);
    EXPECT_LE(eq.maxFrequency(), sectionFrequency);
    EXPECT_DOUBLE_EQ(ct.maxFrequency, sectionFrequency);
    EXPECT_LE(eq.maxDampingRate(), ct.maxDampingRate);
}

TEST(EquivalentTrack, ItsEquationsHaveItsReceptance) {
    // Integrate one wheel's oscillators (the force element's equations) under F = cos ωt to a
    // steady state; the rail deflection Σ q + c₀F must be Re(H_eq(ω) e^{iωt}).
    const CoupledTrack ct = prepareCoupledTrack(smallTrack(), kSpacing, false, store());
    const EquivalentTrack& eq = ct.equivalent;
    const EquivalentTrackDynamics dyn(eq);
    const int n = dyn.size();
    for (double f : {2.0, 40.0, 200.0}) {
        const double w = 2 * M_PI * f;
        // Classical RK4 at 1/400 of the fastest period (error per period ~(2π/400)⁴); run for
        // 12 amplitude time constants 2/(2ζω) of the slowest-decaying oscillator, so the start
        // transient has fallen to e⁻¹² = 6e-6 of its size.
        const double dt = 2 * M_PI / std::max(w, eq.maxFrequency()) / 400;
        double slowest = 1e300;
        for (int k = 0; k < n; ++k) slowest = std::min(slowest, dyn.damping[k]);
        const double tEnd = std::ceil(24.0 / slowest * f) / f; // whole periods of the force
        std::vector<double> q(n, 0.0), v(n, 0.0), a(n), k1q(n), k1v(n), k2q(n), k2v(n), k3q(n), k3v(n),
            k4q(n), k4v(n), tq(n), tv(n);
        auto deriv = [&](double t, const std::vector<double>& qq, const std::vector<double>& vv,
                         std::vector<double>& dq, std::vector<double>& dv) {
            dyn.accelerations(std::cos(w * t), qq.data(), vv.data(), dv.data());
            dq = vv;
        };
        const long steps = static_cast<long>(std::ceil(tEnd / dt));
        const double h = tEnd / steps;
        double t = 0.0;
        for (long s = 0; s < steps; ++s) {
            deriv(t, q, v, k1q, k1v);
            for (int i = 0; i < n; ++i) tq[i] = q[i] + 0.5 * h * k1q[i], tv[i] = v[i] + 0.5 * h * k1v[i];
            deriv(t + 0.5 * h, tq, tv, k2q, k2v);
            for (int i = 0; i < n; ++i) tq[i] = q[i] + 0.5 * h * k2q[i], tv[i] = v[i] + 0.5 * h * k2v[i];
            deriv(t + 0.5 * h, tq, tv, k3q, k3v);
            for (int i = 0; i < n; ++i) tq[i] = q[i] + h * k3q[i], tv[i] = v[i] + h * k3v[i];
            deriv(t + h, tq, tv, k4q, k4v);
            for (int i = 0; i < n; ++i) {
                q[i] += h / 6 * (k1q[i] + 2 * k2q[i] + 2 * k3q[i] + k4q[i]);
                v[i] += h / 6 * (k1v[i] + 2 * k2v[i] + 2 * k3v[i] + k4v[i]);
            }
            t += h;
        }
        double deflection = eq.quasiStaticCompliance * std::cos(w * t);
        for (double x : q) deflection += x;
        const double expected = (eq.receptance(w) * std::exp(Complex(0.0, w * t))).real();
        EXPECT_NEAR(deflection, expected, 1e-4 * std::abs(eq.receptance(w))) << f << " Hz";
    }
}

TEST(EquivalentTrack, HandOverLengthIsFiveFastenerBaysByDefault) {
    EXPECT_DOUBLE_EQ(prepareCoupledTrack(smallTrack(), 0.6, false, store()).blendLength, 3.0);
    EXPECT_DOUBLE_EQ(prepareCoupledTrack(smallTrack(), 0.55, false, store()).blendLength, 2.75);
    // [fe_section] handover_bays: 8 bays of 0.6 m; the weight reaches 1 only past 4.8 m.
    const CoupledTrack eight = prepareCoupledTrack(smallTrack(), 0.6, false, store(), 8);
    EXPECT_DOUBLE_EQ(eight.blendLength, 4.8);
    EXPECT_LT(eight.blendWeight(eight.sectionStart + 4.0), 1.0);
    EXPECT_EQ(eight.blendWeight(eight.sectionStart + 4.9), 1.0);
    CoupledTrack unloaded = prepareCoupledTrack(smallTrack(), 0.6, false, store());
    unloaded.sectionLoaded = false;
    EXPECT_EQ(unloaded.blendWeight(0.5 * (unloaded.sectionStart + unloaded.sectionEnd)), 0.0);
}

TEST(EquivalentTrack, HertzOnACompliance) {
    const double g = contact::zhaiContactConstant(0.42, contact::TreadType::Worn);
    const contact::HertzContact hertz{g};
    // Without compliance it is Hertz of the compression; lifted off it carries nothing.
    EXPECT_DOUBLE_EQ(solveHertzOnCompliance(1e-4, 0.0, g, 0.0), hertz.force(1e-4));
    EXPECT_EQ(solveHertzOnCompliance(-1e-5, 1e-9, g, 1e5), 0.0);
    for (double c : {1e-10, 1.2e-9, 1e-8})
        for (double guess : {0.0, 1.5e5, 1e7}) {
            const double a = 1.5e-4 + 1.5e5 * c; // ~150 kN
            const double p = solveHertzOnCompliance(a, c, g, guess);
            // P = h(a − c P) to the iteration's tolerance (1e-9 of the load).
            EXPECT_NEAR(p, hertz.force(a - c * p), 1e-8 * p) << c << " " << guess;
        }
}
