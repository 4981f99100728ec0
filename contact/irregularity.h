// Random track irregularity samples for both rails, from the FRA spectra (long waves) and
// Sato's spectrum (short waves), by spectral representation synthesised with an FFT.
//
// Frame: track frame, x along the track (m), y left. Rail 0 = left (+y), rail 1 = right.
// vertical(rail, x): rail-top height error, m, positive = rail top HIGHER than nominal,
//   so with z up the compression is δ = z_rail + η − z_wheel (+ static terms); the study's
//   Z0, written with z positive downwards, is −η.
// lateral(rail, x): rail lateral position error, m, positive = rail shifted to +y (left).
// Rail values from the components (one-sided PSDs, see irregularity_spectra.h):
//   vertical(L) = v + c/2 + s_L,  vertical(R) = v − c/2 + s_R,
//   lateral(L)  = a + g/2,        lateral(R)  = a − g/2,
// v vertical profile, c cross-level (left − right), a alignment, g gauge widening, s_L, s_R
// Sato short-wave roughness, independent on each rail. FRA lines cover
// [2π/λmax, 2π/λswitch] when Sato is on (A > 0), else [2π/λmax, 2π/λmin]; Sato covers
// [2π/λswitch, 2π/λmin]. Line k sits at Ω_k = kΔΩ, ΔΩ = 2π/P, with amplitude
// √(2 ∫_cell G dΩ) (cell integral by Simpson's rule, clipped to the band) and a uniform
// random phase; so over one period P the sample variance equals the sum of the cell
// integrals exactly, and that sum equals the closed-form band variance to ~1e-9.
// Periodicity: the sample is PERIODIC with period P = N·dx >= the requested length
// (N a power of two); x outside [0, P) wraps. Between grid points: cubic Catmull–Rom
// (interpolating, C¹); keep dx <= λmin/8 for a smooth path at the shortest waves.
// Reproducibility: phases come from RandomStream(seed, channel), so the same spec gives
// the same sample on every run and platform.
// Thread safety: a built sample is immutable; vertical()/lateral() may be called from
// any number of threads.
#pragma once

#include "common/toml_input.h"
#include "contact/irregularity_spectra.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace trackbed::contact {

struct IrregularitySpec {
    int fraClass = 6;            ///< FRA class 1 … 6
    double satoA = 0.0;          ///< Sato A, m²·(rad/m)²; 0 = no short waves
    double lambdaMin = 1.0;      ///< shortest wavelength, m
    double lambdaMax = 304.8;    ///< longest wavelength, m (FRA range 1.524–304.8 m)
    double lambdaSwitch = 1.0;   ///< FRA above, Sato below (used when satoA > 0), m
    std::uint64_t seed = 1;
    double length = 1000.0;      ///< the sample covers at least [0, length), m
    double dx = 0.1;             ///< grid spacing, m; must be <= λmin/2 (Nyquist)
    bool vertical = true, alignment = true, crossLevel = true, gauge = true; ///< FRA components
};

/// Checks a spec; throws InputError naming `where` (file or "command line") and the field
/// with its value: class outside 1…6, A < 0, λmin >= λmax, λswitch outside (λmin, λmax)
/// with Sato on, length <= 0, dx <= 0 or dx > λmin/2 (Nyquist).
void validateIrregularitySpec(const IrregularitySpec& spec, const std::string& where);
/// The same checks; `locate` turns a spec key ("class", "sato_A", "lambda_min", "lambda_max",
/// "lambda_switch", "length", "dx") into the location quoted in the message (for example
/// a command-line option name).
void validateIrregularitySpec(const IrregularitySpec& spec,
                              const std::function<InputLocation(const std::string&)>& locate);

/// Reads a spec from a TOML table. Keys (all checked; only `class` is required):
/// class (1…6), sato_A (>= 0), lambda_min, lambda_max, lambda_switch (m), seed (>= 0),
/// length (m), dx (m), components (array of "vertical", "alignment", "cross_level",
/// "gauge"; default all). lambda_min defaults to 0.1 m when sato_A > 0, else 1 m.
/// Calls validateIrregularitySpec and table.finish().
IrregularitySpec readIrregularitySpec(TomlTable& table);

/// The separately generated processes of a sample (for tests and output).
enum class IrregularityChannel {
    VerticalProfile = 0, Alignment, CrossLevel, Gauge, SatoLeft, SatoRight, Count
};

class IrregularitySample {
public:
    /// Generates the sample (validates the spec first). Cost: six FFTs of N points.
    explicit IrregularitySample(const IrregularitySpec& spec);

    /// Rail-top height error of rail 0 (left) or 1 (right) at x (m), m; periodic in x.
    double vertical(int rail, double x) const { return interpolate(rails_[rail == 0 ? 0 : 1], x); }
    /// Lateral rail position error (positive to +y) of rail 0 or 1 at x (m), m.
    double lateral(int rail, double x) const { return interpolate(rails_[rail == 0 ? 2 : 3], x); }

    double period() const { return period_; }
    double dx() const { return dx_; }
    std::size_t gridSize() const { return n_; }
    const IrregularitySpec& spec() const { return spec_; }
    /// Grid values x_j = j·dx, j = 0 … N−1 of one channel (zeros if switched off).
    const std::vector<double>& channel(IrregularityChannel c) const {
        return channels_[static_cast<int>(c)];
    }
    /// Σ a_k²/2 of the channel's lines: its variance over one whole period, m².
    double lineVariance(IrregularityChannel c) const { return lineVariance_[static_cast<int>(c)]; }
    /// Closed-form band variance of the channel's target PSD over its band, m².
    double targetVariance(IrregularityChannel c) const;
    /// Target one-sided PSD of a channel at Ω (0 outside its band), m²/(rad/m).
    double targetPsd(IrregularityChannel c, double omega) const;
    /// Band of a channel, rad/m (empty band: both 0).
    std::array<double, 2> band(IrregularityChannel c) const;

private:
    double interpolate(const std::vector<double>& g, double x) const;

    IrregularitySpec spec_;
    std::size_t n_ = 0;
    double dx_ = 0.0, period_ = 0.0;
    static constexpr int kChannels = static_cast<int>(IrregularityChannel::Count);
    std::array<std::vector<double>, kChannels> channels_;
    std::array<double, kChannels> lineVariance_{};
    std::array<std::vector<double>, 4> rails_; ///< vertical L, vertical R, lateral L, lateral R
};

} // namespace trackbed::contact
