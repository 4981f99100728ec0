// CaseSpec: one run of the coupled model — what a scenario returns, what the run loop builds.
// Units: km/h and t only here at the edge (as the study reports them); converted once by the
// run loop. Positions in the track frame (x along the track, y left, z up), metres.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace trackbed {

/// A point below the track where stress and acceleration are recorded.
struct ProbeSpec {
    double depth = 0.0;   ///< m below the top of the bedding surface layer
    double lateral = 0.0; ///< y (m): 0 = track centreline, +0.75 ≈ under the left rail
    double x = -1.0;      ///< along the track (m); negative = the model's mid-length
    std::string label;
};

/// The track irregularity a case runs on (converted to contact::IrregularitySpec).
struct IrregularitySettings {
    bool enabled = false;
    int fraClass = 6;
    /// Sato spectrum coefficient (m²·rad/m); no default: a scenario that enables the
    /// irregularity chooses it (the run refuses a non-positive value).
    double satoA = 0.0;
    double lambdaMin = 0.1;        ///< m
    double lambdaMax = 50.0;       ///< m
    double lambdaSwitch = 1.0;     ///< m: FRA above, Sato below
    std::uint64_t seed = 1;
};

/// Where the run loop places the train and how finely the quasi-static shortcut steps.
struct RunGeometry {
    double leadDistance = 2.0;          ///< m from the front wheelset to the track model at t = 0
    /// Lead distance when the track has an irregularity: room for it to fade in (m).
    double leadDistanceIrregular = 20.0;
    double trailDistance = 12.0;        ///< m the last wheelset runs past the farthest probe
    double quasiStaticStep = 0.05;      ///< m between train positions of a quasi-static case
};

/// How a dynamic case's running safety and ride are evaluated (docs/safety-and-ride.md):
/// the standard decides the filter, the sliding window and the default limits; a limit set
/// here (> 0) replaces the standard's.
struct SafetyRideSettings {
    std::string standard = "en14363";     ///< "en14363" or "gbt5599"
    double limitYOverQ = 0.0;             ///< derailment quotient limit; 0: the standard's
    double limitWheelUnloading = 0.0;     ///< ΔQ/Q limit; 0: the standard's
    double prudhommeAlpha = 0.85;         ///< α of ΣY_lim = α (10 kN + P/3), 0.85 for wagons
    /// Height (m) above the rail top of the car-body floor, where the ride points lie (over
    /// the bogie centres, on the car's centre line).
    double floorHeight = 1.1;
};

struct CaseSpec {
    std::string id;               ///< unique, file-name safe: the case folder's name
    /// The registered track coupling (force plugin) the case runs on (`trackbed list`).
    std::string coupling;
    std::string vehicleFile;      ///< URDF with rail tags (ignored when consistFile is set)
    int cars = 8;                 ///< cars of vehicleFile (ignored when consistFile is set)
    /// A consist file (mixed train, e.g. locomotive + wagons); empty: `cars` × vehicleFile.
    std::string consistFile;
    double speedKmh = 0.0;
    double axleLoadT = 0.0;       ///< for reports (the vehicle file defines the real load)
    std::string trackFile;        ///< track description (TOML)
    IrregularitySettings irregularity;
    std::vector<ProbeSpec> probes;
    double outputRateHz = 1000.0;
    /// Files of the time histories: "csv", "hdf5" or "both" (framework/api/output_format.h).
    std::string outputFormat = "csv";
    /// Rate (Hz) of the VTK field snapshots of a dynamic case (framework/api/field_output.h);
    /// 0: none.
    double fieldOutputHz = 0.0;
    double timeStep = 0.0;        ///< 0: the integrator's default
    /// "auto" (velocity Verlet where it is stable at the step for the track model, else RK3),
    /// "verlet" (one evaluation per step) or "rk3" (Kutta's RK3, three); docs/coupling.md,
    /// "Time step and integrator".
    std::string integrator = "auto";
    /// true: the track's reduced damping is used as modal (diagonal) damping only.
    bool modalTrackDamping = false;
    /// true: move the static wheel loads along the track instead of integrating in time
    /// (needs a coupling with the QuasiStaticResponse capability).
    bool quasiStatic = false;
    RunGeometry geometry;
    SafetyRideSettings safetyRide;
    /// Free-form labels for tables (e.g. "speed_kmh"="100"); written into the summary.
    std::vector<std::pair<std::string, std::string>> tags;
};

} // namespace trackbed
