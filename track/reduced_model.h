// ReducedModel: the track–subgrade model the coupled run embeds. Built from a FullModel
// (track/model_reduction.*), cached on disk (track/reduced_model_cache.*); during a run it
// is used read-only and never touches full-order data.
//
// Frame and units as FullModel (track frame, x along track, y left, z up; SI).
//
// Equations. Reduced coordinates q (size n) from a mass-normalised basis Φ (u ≈ Φ q),
// diagonalised by Rayleigh–Ritz, so that for every coordinate i
//     q_i'' + Σ_j D_ij q_j' + ω_i² q_i = g_i ,   g = Φᵀ F,
// with D = diag(α + β ω_i²) + Φᵀ C_extra Φ (dense when there are dampers that are not
// Rayleigh). Coordinates are sorted by ω. The first dynamicCount() are integrated in time;
// the rest are quasi-static: q_i = g_i / ω_i² (their inertia and damping are dropped; this
// keeps the static response exact while the time step is set by the dynamic band only).
//
// Rail kinematics. The vertical displacement of rail r at x is w(x) = row(r, x) · q, with
// row from cubic Hermite interpolation of the rail nodes' (uz, θy) rows (dw/dx = −θy).
// A vertical point force Fz at (r, x) adds Fz · row(r, x)ᵀ to g (the same row: consistent).
#pragma once

#include "track/full_model.h"

#include <Eigen/Dense>

#include <array>
#include <string>
#include <vector>

namespace trackbed::track {

struct ReducedModel {
    // --- coordinates -----------------------------------------------------------------
    Eigen::VectorXd omegaSquared;     ///< ω_i² (rad²/s²), increasing
    int dynamicCount = 0;             ///< coordinates [0, dynamicCount) are dynamic
    /// Damping of the dynamic coordinates, dynamicCount × dynamicCount (1/s).
    Eigen::MatrixXd damping;
    bool dampingIsDiagonal = true;

    // --- rails -----------------------------------------------------------------------
    struct Rail {
        double y = 0.0;
        double zTop = 0.0;
        std::vector<double> x;     ///< node positions, strictly increasing
        Eigen::MatrixXd uzRows;    ///< nodes × n: uz of each rail node = row · q
        Eigen::MatrixXd thetaYRows;///< nodes × n: θy of each rail node = row · q
    };
    std::array<Rail, 2> rails;     ///< [0] left (+y), [1] right (−y)

    // --- probes ----------------------------------------------------------------------
    std::vector<ProbePoint> probes;
    Eigen::MatrixXd probeStressZZRows;    ///< probes × n (Pa per unit q), tension positive
    Eigen::MatrixXd probeDisplacementZRows; ///< probes × n (m per unit q)
    /// 6·probes × n: the stress tensor of probe p in rows 6p..6p+5 = σxx, σyy, σzz, σyz, σxz,
    /// σxy (Pa per unit q, tension positive; track/probe_recovery.h: point values, so row
    /// 6p+2 differs from probeStressZZRows' interpolated σzz).
    Eigen::MatrixXd probeStressRows;
    /// 6·probes × n: the strain tensor likewise (εxx, εyy, εzz, γyz, γxz, γxy; per unit q).
    Eigen::MatrixXd probeStrainRows;

    // --- quasi-static part (coordinates [dynamicCount, size())) -------------------------
    // Rail-node generalized loads P (force on uz, moment on θy of each rail node; a point
    // force Fz at (r, x) gives P = Fz · railHermite weights on the two nodes of its
    // segment), indexed by railDofIndex(). These matrices give the contribution of the
    // quasi-static coordinates directly from P, so a caller need not form full rows:
    //   w_qs(rail DOF j) = Σ_l quasiStaticRailFlexibility(j, l) · P_l     (m or rad)
    //   σzz_qs(probe p)  = Σ_l quasiStaticProbeStressZZ(p, l) · P_l       (Pa)
    //   uz_qs(probe p)   = Σ_l quasiStaticProbeDisplacementZ(p, l) · P_l  (m)
    // Each equals Σ_{i ≥ dynamicCount} row_i · (row_l,i / ω_i²), computed as (exact full-order
    // static flexibility) − (dynamic part), so dynamic + quasi-static statics are exact.
    Eigen::MatrixXd quasiStaticRailFlexibility;   ///< railDofCount() × railDofCount()
    Eigen::MatrixXd quasiStaticProbeStressZZ;     ///< probes × railDofCount()
    Eigen::MatrixXd quasiStaticProbeDisplacementZ;///< probes × railDofCount()
    Eigen::MatrixXd quasiStaticProbeStress;       ///< 6·probes × railDofCount()
    Eigen::MatrixXd quasiStaticProbeStrain;       ///< 6·probes × railDofCount()

    // --- fields (optional: empty unless built with field output, track/field_set.h) --------
    // As the probes', over the dynamic coordinates only (a run's fields are rows · q_d plus
    // the quasi-static part from the rail-node loads P, as the probes'):
    //   u(point i)  = fieldDisplacementRows(3i..3i+2, :) · q_d + quasiStaticFieldDisplacement(3i.., :) · P
    //   σ(point i)  = fieldStressRows(6i..6i+5, :) · q_d + quasiStaticFieldStress(6i.., :) · P
    //   σzz(point i) = fieldStressZZRows(i, :) · q_d + quasiStaticFieldStressZZ(i, :) · P
    // (m, Pa tension positive, Voigt as probeStressRows).
    FieldPoints fieldPoints;
    Eigen::MatrixXd fieldDisplacementRows, fieldStressRows, fieldStressZZRows; ///< × dynamicCount
    Eigen::MatrixXd quasiStaticFieldDisplacement, quasiStaticFieldStress,
        quasiStaticFieldStressZZ; ///< × railDofCount()

    std::string hash;              ///< cache key of the FullModel definition + reduction settings
    std::string method;            ///< e.g. "load-dependent Ritz, 1068 static + 2x200 Krylov"

    int size() const { return static_cast<int>(omegaSquared.size()); }
    bool hasFields() const { return !fieldPoints.points.empty(); }
    /// Rail-node DOFs of both rails: 2 per node (uz, θy), rail 0 first.
    int railDofCount() const {
        return 2 * static_cast<int>(rails[0].x.size() + rails[1].x.size());
    }
    /// Index of (rail, node, component) in the quasi-static matrices; component 0 = uz,
    /// 1 = θy.
    int railDofIndex(int rail, int node, int component) const {
        return (rail == 0 ? 0 : 2 * static_cast<int>(rails[0].x.size())) + 2 * node + component;
    }
    double railStart(int r) const { return rails[r].x.front(); }
    double railEnd(int r) const { return rails[r].x.back(); }

    /// Writes row(r, x) (length size()) into `row`: w(x) = row · q. x must lie in
    /// [railStart(r), railEnd(r)].
    void railVerticalRow(int rail, double x, double* row) const;
    /// Hermite shape-function weights: w(x) = a0 w_k + a1 θy_k + a2 w_{k+1} + a3 θy_{k+1};
    /// returns k. Lets callers combine precomputed node rows without a full row.
    int railHermite(int rail, double x, double weights[4]) const;
};

} // namespace trackbed::track
