// Moving vertical point loads on the rails, integrated in time by Newmark's average-
// acceleration rule (β = 1/4, γ = 1/2: unconditionally stable, no numerical damping), for
// the full-order model (the reference, factor once) and for the reduced model (the same
// loads and the same rule on the reduced equations), so that the two can be compared.
//
// Frame: track frame (x along the track in the running direction, y left, z up); loads act
// downward (−z) with the magnitude given. Units SI. Both runs start from static equilibrium
// under the loads at t = 0.
#pragma once

#include "common/zero_phase_low_pass.h"
#include "track/full_model.h"
#include "track/reduced_model.h"

#include <Eigen/Dense>

#include <vector>

namespace trackbed::track {

/// A train of axles moving at constant speed: wheel i of each axle is at
/// x = leadPositionAtStart + speed·t + axleOffsets[i] on both rails. A wheel acts only
/// while it is on the modelled rail (between its first and last node).
struct MovingAxleLoads {
    std::vector<double> axleOffsets; ///< m, relative to the lead axle (≤ 0 behind it)
    double wheelLoad = 0.0;          ///< N per wheel, downward
    double speed = 0.0;              ///< m/s
    double leadPositionAtStart = 0.0;///< m
    /// Length (m) over which a wheel's load builds up after it enters the modelled rail and
    /// dies down before it leaves, by the smoothstep 3s² − 2s³ of s = distance to the nearer
    /// rail end / rampLength: the blend the coupled run uses at the ends of the FE section
    /// (plugins/track_subgrade). 0: the full load from the first node to the last (a wheel
    /// entering or leaving is then a step load at the cut face).
    double rampLength = 0.0;
    /// Optional dynamic part of the wheel forces (N, downward positive), added to wheelLoad
    /// before the ramp weight: column 2·i + r is axle i on rail r (0 left, 1 right), row k is
    /// time k·fluctuationTimeStep, linearly interpolated, 0 after the last row. Empty: none.
    /// A broadband record here drives both runs with the same wheel forces, as the coupled
    /// run's contact does (the reduction's verification under broadband load).
    Eigen::MatrixXd forceFluctuations;
    double fluctuationTimeStep = 0.0; ///< s
};

struct NewmarkSettings {
    double timeStep = 2.5e-4; ///< s
    double duration = 0.5;    ///< s
};

/// Probe histories: row k is time k·Δt (k = 0 … steps).
struct ProbeHistories {
    Eigen::VectorXd time;           ///< s
    Eigen::MatrixXd stressZZ;       ///< Pa, tension positive (steps+1 × probes)
    Eigen::MatrixXd displacementZ;  ///< m
    Eigen::MatrixXd accelerationZ;  ///< m/s²
    double wallSeconds = 0.0;       ///< integration wall time (excluding set-up)
    double setupSeconds = 0.0;      ///< factorisation / preparation
};

ProbeHistories runFullOrderNewmark(const FullModel& full, const MovingAxleLoads& loads,
                                   const NewmarkSettings& settings);

/// The reduced equations of reduced_model.h: dynamic coordinates by Newmark, quasi-static
/// ones q_i = g_i / ω_i² (their velocity and acceleration follow from the same Newmark
/// relations, as they would in the full-order run, so the two are compared like for like).
ProbeHistories runReducedNewmark(const ReducedModel& reduced, const MovingAxleLoads& loads,
                                 const NewmarkSettings& settings);


} // namespace trackbed::track
