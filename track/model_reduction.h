// Model reduction of the full-order track–subgrade model by load-dependent Ritz vectors.
//
// Basis (u ≈ Φ q), all in the FullModel's free-DOF numbering, track frame, SI:
//  1. static block: X0 = K⁻¹ F for a unit vertical force and a unit θy moment at every rail
//     node of both rails. A Hermite-consistent point load anywhere on a rail is a
//     combination of these columns, so its static response lies in span(X0) exactly. The
//     basis holds an M-orthonormal Q0 = K⁻¹ F W of the same span, solved for directly, with
//     refined solves (track/refined_solve.h): X0's nearly parallel columns fix their span in
//     double precision only to about 1e-10, which the Krylov blocks would amplify.
//  2. Krylov blocks: S1 = the krylovBlockSize lowest Ritz vectors of the static block, then
//     X_k = K⁻¹ M S_k, M-orthogonalised against everything before (twice), and the
//     principal directions of what is left kept (deflating dependent vectors); S_{k+1} = X_k.
//  3. Rayleigh–Ritz on the whole basis: mass-normalised coordinates, diagonal stiffness,
//     sorted by ω. K's projection onto Q0 is taken from K Q0 = F W (no sparse product), which
//     is what keeps the reduced static response equal to the full-order one to round-off.
//  4. Split: coordinates up to the widest gap in the Ritz spectrum just below the cut-off are
//     dynamic, the rest quasi-static.
// docs/reduction.md gives the reasons and the measurements.
#pragma once

#include "track/field_set.h"
#include "track/full_model.h"
#include "track/reduced_model.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace trackbed::track {

struct ReductionSettings {
    /// Krylov enrichment blocks after the static block (0: static Ritz vectors only), at
    /// each shift. Each block adds about one vector per rail seat (the soil sees the rails
    /// only through the seats). 6: measured on the meshed 12 m test track
    /// (docs/reduction.md), worst peak az error against full order: 3 blocks −7.7 %,
    /// 6 −5.4 %, 8 −8.3 %, 10 +4.4 %, 20 −1.9 % (not monotone); 6 is the smallest with
    /// half the 10 % bound left, and the default track builds it in minutes.
    int krylovBlocks = 6;
    /// Vectors per Krylov block (at most; fewer if deflation drops dependent ones).
    int krylovBlockSize = 200;
    /// A Krylov direction whose M-norm, after orthogonalisation against the basis, is below
    /// this fraction of its norm before is dependent and dropped.
    double deflationTolerance = 1e-7;
    /// Coordinates with a frequency at or below this are dynamic (up to the gap below), the
    /// rest quasi-static.
    /// 300 Hz: measured (docs/reduction.md) to cost nothing against 1000 Hz on the meshed
    /// test track (the Ritz values of a few shift-0 blocks cluster low), while it keeps the
    /// fastest dynamic coordinate slow for the coupled run's explicit integrator.
    double dynamicCutoffHz = 300.0;
    /// The split between dynamic and quasi-static coordinates is placed in the widest gap
    /// between neighbouring Ritz frequencies whose lower end lies within this fraction below
    /// dynamicCutoffHz, so that round-off moving a Ritz value by a little cannot move it across
    /// the split (docs/reduction.md, "Reproducibility"). 0: split at dynamicCutoffHz itself.
    double cutoffGapWindow = 0.05;
    /// Shift frequencies f_j (Hz) of the Krylov sequences; krylovBlocks blocks at each.
    /// Empty: shift 0 only (the default: shifts 0, 25, 50, 75, 100 Hz measured worse on the
    /// meshed test track, and each needs a slow indefinite LDLᵀ factor of K − σM).
    std::vector<double> shiftFrequenciesHz;
    /// The first dashpotBlocks Krylov blocks of each sequence solve for C_extra S (the
    /// absorbing dashpots and fastener dampers) beside M S and keep up to twice
    /// krylovBlockSize directions: the dashpots' response enters the frequency response at
    /// first order in ω, which M-Krylov vectors do not hold (docs/reduction.md, "Dashpot
    /// directions"). 1: measured on the default track (viscous-spring base, six blocks) under
    /// broadband wheel forces, bedding-surface acceleration reduced/full in 10–20 Hz 0.99/1.00
    /// (centreline/rail) against 1.31/1.15 without, every probe within 6 % up to 20 Hz; the
    /// basis grows from 1 344 to 1 808 coordinates (832 to 1 220 dynamic), as nine plain
    /// blocks do, which reach only 1.12/1.06 in 1–50 Hz.
    int dashpotBlocks = 1;
    /// Field rows (track/field_set.h); the FullModel must carry them (buildFullModelWithFields).
    FieldSetSpec fields;

    /// Canonical text of every setting (part of the cache key); the field set's only when
    /// enabled, so that a model without fields has the text it had before fields existed.
    std::string describe() const;
};

/// What the reduction did and how long it took (for the benchmark and `describe track`).
struct ReductionStatistics {
    int staticVectors = 0;
    int krylovVectors = 0;
    int deflatedVectors = 0;
    int krylovBlocksDone = 0;
    double shiftFactorSeconds = 0.0;   ///< all indefinite factorisations together
    std::size_t shiftFactorBytes = 0;  ///< largest indefinite factor
    int refinementSteps = 0;           ///< iterative-refinement steps, all solves together
    double factorSeconds = 0.0;
    double staticSolveSeconds = 0.0;
    double krylovSeconds = 0.0;
    double rayleighRitzSeconds = 0.0;
    double totalSeconds = 0.0;
    std::size_t factorBytes = 0;
};

/// How a build goes: the stage ("factorising K", "static solves", "Krylov block 3 of 7",
/// "Rayleigh-Ritz") and the estimated fraction of the whole build done, 0 … 1, non-decreasing,
/// 1 at the end. The fraction weighs the stages by their measured shares of a default-track
/// build (reductionStageWeights), so an ETA from it is an estimate.
using ReductionProgress = std::function<void(const std::string& stage, double fraction)>;

/// The stages' shares of a build: factor, static solves, Krylov blocks, Rayleigh–Ritz. From
/// the 81 m default-track build of docs/reduction.md ("Memory of the build": 9.3, 58.6, 1 207,
/// 107.5 s), rounded; they sum to 1.
struct ReductionStageWeights {
    double factor = 0.01, staticSolves = 0.05, krylov = 0.84, rayleighRitz = 0.10;
};

/// Builds the reduced model; its hash is reducedModelDefinition(full.definition, settings).key
/// (model_definition.h). Throws NumericalError if K is not positive definite or the
/// basis is numerically dependent beyond repair. `progress` (may be empty) hears each stage.
ReducedModel reduceModel(const FullModel& full, const ReductionSettings& settings = {},
                         ReductionStatistics* statistics = nullptr,
                         const ReductionProgress& progress = {});

} // namespace trackbed::track
