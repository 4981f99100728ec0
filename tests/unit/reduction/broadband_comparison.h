// The reduced model against full order under broadband wheel forces, band by band at every
// probe: the verification behind ResolvedBandRule::reductionVerifiedHz (track/resolved_band.h,
// docs/reduction.md "Verified band").
//
// Load: one bogie standing at the probes' section (two axles 1.83 m apart, centred on the
// section), both rails, each wheel a static 150 kN (30 t axle) plus its own band-limited
// Gaussian force record (flat spectrum 1–300 Hz, 10 kN RMS: the coupled run's wheel forces
// above 20 Hz have 10.6 kN RMS on class-6 + Sato track at 100 km/h), faded in over 0.05 s
// from static equilibrium. The same Newmark rule and step on both models (track/newmark.h),
// so the comparison is of the reduction alone. RMS by zero-phase FFT band-pass
// (contact/band_pass.h) of the fluctuation about the static value, after the fade-in.
// Frequencies in Hz; acceleration m/s², stress Pa.
#pragma once

#include "track/full_model.h"
#include "track/reduced_model.h"

#include <string>
#include <vector>

namespace trackbed::track::testing {

struct BroadbandLoadSettings {
    double duration = 0.6;       ///< s
    double timeStep = 5e-4;      ///< s (6.7 steps per period at 300 Hz; same for both runs)
    double forceRmsN = 10e3;     ///< per wheel
    double lowHz = 1.0, highHz = 300.0;
    double fadeIn = 0.05;        ///< s
    unsigned seed = 1;
};

/// Frequency bins a compared band must hold (see BandResult::estimable).
constexpr double kMinimumBins = 8.0;

struct BandResult {
    int probe = 0;
    std::string label;
    double depth = 0.0;
    double lowHz = 0.0, highHz = 0.0; ///< the band as compared (capped at the resolved band)
    bool resolved = false;            ///< the whole band lies at or below the resolved band
    /// The band holds at least kMinimumBins frequency bins of the record (1/duration wide):
    /// a narrower band's RMS, from a Hann-windowed periodogram, is not an estimate (the
    /// window's main lobe is 4 bins wide). Such a band is printed but not compared.
    bool estimable = false;
    double fullAz = 0.0, reducedAz = 0.0;       ///< RMS m/s²
    double fullSzz = 0.0, reducedSzz = 0.0;     ///< RMS Pa
};

/// The band edges the verification uses: ≤ 50, 50–100, 100–200, 200–300 Hz (from 1 Hz).
std::vector<std::pair<double, double>> verificationBands();

/// Runs full order once and each reduced model, and returns per reduced model, for every probe
/// and band, the RMS of both. A band whose lower edge lies below the probe's resolved band
/// but whose upper edge does not is split: the part up to the resolved band is `resolved`,
/// the rest is not.
std::vector<std::vector<BandResult>> compareUnderBroadbandForces(
    const FullModel& full, const std::vector<const ReducedModel*>& reduced,
    const std::vector<double>& resolvedBandHz, const BroadbandLoadSettings& settings = {});

/// Prints one line per result (reduced/full ratios), for the docs' tables.
void printBandResults(const std::vector<BandResult>& results);

} // namespace trackbed::track::testing
