// EquivalentTrack: the track under a wheel outside the FE section, built so that its vertical
// point receptance matches the section's.
//
// Model: the rail deflection under the wheel (up positive) is
//     w = Σ_k q_k + c₀ F,      q̈_k + 2 ζ_k ω_k q̇_k + ω_k² q_k = ω_k² a_k F,
// F the vertical force on the rail (up positive; a wheel load P gives F = −P). Receptance
//     H_eq(ω) = c₀ + Σ_k a_k / (1 − (ω/ω_k)² + 2i ζ_k ω/ω_k).
// Every term is passive for a_k ≥ 0, c₀ ≥ 0 (a mass 1/(a_k ω_k²) on a spring 1/a_k and a dashpot
// 2ζ_k/(a_k ω_k), the springs in series), so the equivalent track cannot create energy.
// The split mirrors the reduced FE section (track/reduced_model.h): oscillators up to the
// section's highest dynamic frequency and damping rate, so the integrators' stability bounds are
// the section's, and a quasi-static compliance c₀ for what lies above, as the section's
// quasi-static coordinates.
//
// Fit (fitEquivalentTrack): a_k ≥ 0 and c₀ ≥ 0 by non-negative least squares on the complex
// receptance relative to the target, over a dictionary of oscillators at fixed frequencies (a
// logarithmic grid) and damping ratios; NNLS brings terms in one at a time and stops when every
// sample is within `targetError` (complex relative error), which keeps the model small.
//
// Frame: vertical, z up; SI units, ω in rad/s.
#pragma once

#include "framework/api/model_store.h"

#include "plugins/track_subgrade/section_receptance.h"
#include "track/reduced_model.h"

#include <complex>
#include <string>
#include <vector>

namespace trackbed::track_subgrade {

struct EquivalentTrack {
    std::vector<double> naturalFrequency; ///< ω_k (rad/s)
    std::vector<double> dampingRatio;     ///< ζ_k
    std::vector<double> compliance;       ///< a_k (m/N), > 0
    double quasiStaticCompliance = 0.0;   ///< c₀ (m/N), ≥ 0

    /// How well it matches the section (set by the fit): the largest relative magnitude error
    /// |H_eq|/|H| − 1 and phase error (rad) over [checkLowHz, checkHighHz], at the fit samples.
    double checkLowHz = 0.0, checkHighHz = 0.0;
    double maxMagnitudeError = 0.0, maxPhaseError = 0.0;
    /// The section's static compliance (m/N) the fit started from.
    double sectionStaticCompliance = 0.0;

    int size() const { return static_cast<int>(compliance.size()); }
    /// w/F at ω = 0 (m/N): c₀ + Σ a_k.
    double staticCompliance() const;
    /// H_eq(ω), m/N.
    std::complex<double> receptance(double omega) const;
    /// Largest ω_k (rad/s) and 2 ζ_k ω_k (1/s); 0 when there are no oscillators.
    double maxFrequency() const;
    double maxDampingRate() const;
};

/// The oscillators' equations in the form the force element integrates, per wheel:
///     q̈_k = gain_k F − stiffness_k q_k − damping_k q̇_k,
/// gain_k = ω_k² a_k, stiffness_k = ω_k², damping_k = 2 ζ_k ω_k.
struct EquivalentTrackDynamics {
    std::vector<double> gain, stiffness, damping;
    EquivalentTrackDynamics() = default;
    explicit EquivalentTrackDynamics(const EquivalentTrack& eq);
    int size() const { return static_cast<int>(gain.size()); }
    /// q̈ of one wheel's oscillators (arrays of size()) under the rail force F (N, up positive).
    void accelerations(double force, const double* q, const double* qdot, double* qddot) const {
        for (int k = 0; k < size(); ++k) qddot[k] = gain[k] * force - stiffness[k] * q[k] - damping[k] * qdot[k];
    }
};

struct EquivalentTrackFitSettings {
    double fitLowHz = 0.25, fitHighHz = 600.0; ///< receptance samples (beyond the checked band)
    int samplesPerOctave = 24;
    double checkLowHz = 0.5, checkHighHz = 300.0;
    double dictionaryLowHz = 0.25;             ///< lowest oscillator frequency
    int oscillatorsPerOctave = 24;
    /// Twice the section's smallest Rayleigh ratio (1.5 % on the default track) and up: the
    /// section's sharpest features (soil-column modes) down to the broad track resonance.
    std::vector<double> dampingRatios = {0.03, 0.06, 0.12, 0.25, 0.5};
    double maxFrequency = 0.0;   ///< rad/s: no oscillator above (0: no limit)
    double maxDampingRate = 0.0; ///< 1/s: no oscillator with 2 ζ ω above (0: no limit)
    double targetError = 0.05;   ///< stop when |H_eq/H − 1| ≤ this at every sample
};

/// Angular frequencies (rad/s) of the fit samples: `samplesPerOctave` per octave from
/// fitLowHz to fitHighHz.
std::vector<double> equivalentTrackSampleFrequencies(const EquivalentTrackFitSettings& settings);

/// Fits an equivalent track to the receptance `target` (m/N) sampled at `omega` (rad/s).
EquivalentTrack fitEquivalentTrack(const std::vector<double>& omega,
                                   const std::vector<std::complex<double>>& target,
                                   const EquivalentTrackFitSettings& settings);

/// The rail points whose receptance the off-section track matches: the left rail at mid-length
/// and half a fastener spacing further, i.e. over a sleeper and at midspan (sleepers sit at
/// (i + ½)·spacing, track/embankment_mesher.cpp). Their receptances differ by < 2 % below
/// 300 Hz on the default track; a wheel spends as long near each, so their mean is used.
std::vector<RailPoint> equivalentTrackMatchPoints(const track::ReducedModel& model, double fastenerSpacing);

/// The section's receptance at equivalentTrackMatchPoints (mean of the two) and the fit, with
/// the oscillators limited to the section's highest dynamic frequency and damping rate.
/// Kept in `store` (the host's, shared by the process's cases; null: fitted every time) under
/// the model's hash and the other inputs: the fit costs about 2 s for the default track. With
/// a `cacheDir`, also on disk beside the reduced model (equivalent_track_cache.h), so that
/// every later process loads it.
EquivalentTrack equivalentTrackOfSection(const track::ReducedModel& model, double fastenerSpacing,
                                         bool diagonalDamping, double maxFrequency,
                                         double maxDampingRate, ModelStore* store = nullptr,
                                         const std::string& cacheDir = "");

/// The load P (N, ≥ 0) of a wheel with free compression `compression` (m; what it would be if
/// the track's quasi-static part did not deflect) on a quasi-static compliance `compliance`
/// (m/N): P = h(compression − compliance·P), h Hertz with loss of contact, G `contactConstant`
/// (m/N^{2/3}). Newton from `guess`; f(P) = P − h(·) is increasing and concave, so it converges
/// from any start.
double solveHertzOnCompliance(double compression, double compliance, double contactConstant,
                              double guess);

/// JSON object for the case summary (terms, quasi-static and static compliance, fit errors).
std::string equivalentTrackSummaryJson(const EquivalentTrack& eq);

} // namespace trackbed::track_subgrade
