// CoupledTrack: the read-only data the track–subgrade force element uses during a run,
// prepared once per case from the reduced model (track/reduced_model.h).
//
// Frame: track frame (x along the track in the running direction, y left, z up); SI units.
//
// Wheels inside the FE section load the reduced model; wheels outside run on an equivalent
// track (equivalent_track.h) whose vertical point receptance matches the section's at
// mid-length. Near each end of the FE section a blending weight s(x) (0 outside, 1 inside, a
// smooth C¹ ramp over `blendLength`, a whole number of fastener bays: the track description's
// [fe_section] handover_bays, default kBlendBays) shares each wheel's load between
// the two tracks, and the rail height the wheel sees is the same weighted mean, so a wheel
// enters without a jump.
#pragma once

#include "plugins/track_subgrade/equivalent_track.h"
#include "track/reduced_model.h"

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <memory>

namespace trackbed::track_subgrade {

/// The default hand-over zone at each end of the section, in fastener bays: long enough for a
/// smooth hand-over at heavy-haul speeds (3 m for 0.6 m bays: 0.11 s at 100 km/h), short
/// against a 40 m model, and a whole number of bays so that it spans the same sleeper pattern
/// at both ends. With other bays or speeds choose [fe_section] handover_bays (docs/coupling.md).
constexpr int kBlendBays = 5;

struct CoupledTrack {
    std::shared_ptr<const track::ReducedModel> reduced;
    int dynamicCount = 0;
    /// Per rail: columns 2k and 2k+1 = uz and θy of rail node k over the dynamic coordinates
    /// (stored as columns so each node's row of Φ is contiguous in memory).
    std::array<Eigen::MatrixXd, 2> railNodeColsDynamic;
    /// true: only the diagonal of the reduced damping is used (see prepareCoupledTrack).
    bool modalDamping = false;
    /// The quasi-static compliance between rail-node DOFs is the reduced model's
    /// quasiStaticRailFlexibility (m/N), indexed by railDofIndex().
    Eigen::VectorXd omegaSquaredDynamic;
    Eigen::VectorXd dampingDiagonal; ///< used when the reduced damping is diagonal
    /// The dynamic block of the reduced damping (1/s), symmetric, in single precision, lower
    /// triangle used: the product D·q̇ is memory-bound (nd² doubles ≈ 5.6 MB for nd = 839),
    /// and a float lower triangle reads a quarter of that. Its relative error in D·q̇ is
    /// ~1e-7 (float rounding over nd terms), far below the model's own errors; measured effect
    /// on probe maxima in docs/coupling.md. Empty when the damping is used as modal.
    Eigen::MatrixXf dampingLowerSingle;
    EquivalentTrack equivalent;
    /// For the integrators' stability check: the highest natural frequency (rad/s) and the
    /// largest damping rate (1/s: the largest eigenvalue of the dynamic damping block, or
    /// the equivalent track's largest 2ζω if larger) of what is integrated here.
    double maxFrequency = 0.0, maxDampingRate = 0.0;
    double sectionStart = 0.0, sectionEnd = 0.0, blendLength = 3.0;
    /// false: no wheel loads the FE section, every wheel rides the equivalent track (to compare
    /// the two tracks on one irregularity; tests/validation/coupled).
    bool sectionLoaded = true;

    /// Blending weight s(x) and its value range [0, 1].
    double blendWeight(double x) const;
    /// Rail-node index k and Hermite weights for rail r at x (x inside the section).
    int hermite(int rail, double x, double w[4]) const { return reduced->railHermite(rail, x, w); }
};

/// Builds the run-time data. `fastenerSpacing` (m, the track description's) sets the blend
/// length (`handoverBays` bays) and where the equivalent track's receptance is matched.
/// `modalDamping`: drop the off-diagonal terms of the reduced damping (the coupling through
/// fastener dampers and boundary dashpots); cost per evaluation then falls from O(nd²) to
/// O(nd). Its effect on the probe maxima is measured in tests/validation/coupled. The
/// equivalent track is fitted to the section with the same damping, and kept in `store` (the
/// host's; null: fitted here) and in `cacheDir` (on disk, equivalent_track_cache.h; empty: not).
CoupledTrack prepareCoupledTrack(std::shared_ptr<const track::ReducedModel> reduced,
                                 double fastenerSpacing, bool modalDamping,
                                 ModelStore* store = nullptr, int handoverBays = kBlendBays,
                                 const std::string& cacheDir = "");

/// Irregularity the wheels see: vertical (m, rail top higher = positive) per rail at x.
using VerticalIrregularity = std::function<double(int rail, double x)>;

} // namespace trackbed::track_subgrade
