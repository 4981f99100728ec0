// CaseSummary: what a finished case reports, as typed data. The run loop fills it and writes
// it as the case's summary.json (schema: docs/results-format.md and
// docs/schema/case-summary.schema.json); a scenario's report() reads it from CaseResult
// without parsing JSON. Units inside are SI (Pa, m, m/s², s); the JSON file states kPa and mm
// where the keys say so.
#pragma once

#include "framework/api/case_spec.h"

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace trackbed {

/// Maxima of one probe over the case.
struct ProbeResult {
    ProbeSpec probe;                   ///< as placed (x resolved)
    double maxSigmaZZ = 0.0;           ///< Pa, compression positive
    double timeOfMaxSigmaZZ = 0.0;     ///< s
    double maxAz = 0.0;                ///< m/s², largest |az| of the raw output samples
    double timeOfMaxAz = 0.0;          ///< s
    /// Largest |az| after a zero-phase low-pass at each cut-off: (cut-off Hz, m/s²).
    std::vector<std::pair<double, double>> maxAzLowPass;
    double maxSettlement = 0.0;        ///< m, largest downward displacement
    /// The band (Hz) in which the coupling verified its response at this probe (0: unknown),
    /// and the largest |az| after a zero-phase low-pass at it (NaN when not computed:
    /// quasi-static runs, unknown band).
    double resolvedBandHz = 0.0;
    double maxAzResolved = std::numeric_limits<double>::quiet_NaN();
    /// The stress state (framework/run/stress_state_recorder.h; NaN when the coupling gives no
    /// tensors): largest σ1, σ1 − σ3 and octahedral shear stress (Pa, compression positive),
    /// largest vertical compressive strain and maximum shear strain ε1 − ε3 (engineering), and
    /// the rainflow count of the tensor's σzz: load cycles counted and the largest range (Pa).
    double maxMajorPrincipal = std::numeric_limits<double>::quiet_NaN();
    double maxDeviator = std::numeric_limits<double>::quiet_NaN();
    double timeOfMaxDeviator = std::numeric_limits<double>::quiet_NaN();
    double maxOctahedralShear = std::numeric_limits<double>::quiet_NaN();
    double maxStrainZZ = std::numeric_limits<double>::quiet_NaN();
    double maxShearStrain = std::numeric_limits<double>::quiet_NaN();
    double rainflowCycles = std::numeric_limits<double>::quiet_NaN();
    double rainflowMaxRange = std::numeric_limits<double>::quiet_NaN();
    /// Largest |az| after the low-pass at `cutoffHz`; NaN when that band was not computed.
    double maxAzBelow(double cutoffHz) const;
};

/// Where the time of a case went (s).
struct CaseTiming {
    double wall = 0.0;
    double vehicle = 0.0;              ///< integration minus the coupling's force element
    double track = 0.0;
    double contact = 0.0;
    double probes = 0.0;
    double output = 0.0;
    /// Reconstructing and writing the field snapshots (docs/fields.md); 0 without them.
    double fields = 0.0;
    long forceEvaluations = 0;
};

// ---- running safety and ride (docs/safety-and-ride.md) ------------------------------------
// Frames: track frame (x along the track in the running direction, y left, z up); wheelsets
// are counted from the front of the train (1 = the leading one); left is the rail at +y.

/// One running-safety index at its worst over the evaluated zone: the largest windowed value
/// (docs/safety-and-ride.md, "Windows and filters"), its limit, and where and when it was.
struct SafetyExtreme {
    double value = std::numeric_limits<double>::quiet_NaN(); ///< Y/Q, ΔQ/Q: ratio; ΣY: N
    double limit = 0.0;            ///< same unit as value
    bool pass = false;             ///< value ≤ limit (false when value is NaN: not judged)
    int wheelset = 0;              ///< 1-based from the front
    std::string side;              ///< "left" or "right"; "" for an axle (ΣY)
    double time = 0.0;             ///< s, the middle of the window
    double x = 0.0;                ///< m, track x of the wheelset then
};

/// One wheel over the evaluated zone. Forces are those of the rail on the wheel.
struct WheelSafety {
    int wheelset = 0;              ///< 1-based from the front
    std::string side;              ///< "left" or "right"
    double staticLoad = 0.0;       ///< Q0 (N), the reference of ΔQ/Q
    double meanVerticalForce = 0.0, minVerticalForce = 0.0, maxVerticalForce = 0.0; ///< Q (N), output samples
    double maxAbsLateralForce = 0.0; ///< |Y| (N), output samples
    /// Mean Y (N) over the output samples, the force of the wheel on its rail along y,
    /// positive towards the outside of the track (running_safety.h).
    double meanLateralForce = 0.0;
    /// Windowed maxima; NaN when no whole window of the wheel lies in the zone.
    double maxYOverQ = std::numeric_limits<double>::quiet_NaN();
    double maxWheelUnloadingRatio = std::numeric_limits<double>::quiet_NaN();
};

/// One wheelset's track-shifting force over the evaluated zone.
struct AxleSafety {
    int wheelset = 0;              ///< 1-based from the front
    double axleLoad = 0.0;         ///< P (N): the static loads of its two wheels
    double limitSumY = 0.0;        ///< α (10 kN + P/3), N
    double maxSumY = std::numeric_limits<double>::quiet_NaN(); ///< windowed |ΣY| (N); NaN: no window
};

struct RunningSafetySummary {
    std::string standard;          ///< "en14363" or "gbt5599"
    std::string lateralForces;     ///< what Y holds, in words (the coupling's forces)
    double zoneStart = 0.0, zoneEnd = 0.0; ///< m: a wheel counts while its x is inside
    double lowPassHz = 0.0;        ///< zero-phase low-pass of Q and Y before the windows
    double windowLength = 0.0;     ///< m of the sliding mean (0: every sample alone)
    double windowStep = 0.0;       ///< m between windows
    double prudhommeAlpha = 0.0;
    SafetyExtreme maxYOverQ, maxWheelUnloadingRatio, maxSumY;
    std::vector<WheelSafety> wheels;
    std::vector<AxleSafety> axles;
};

/// One ride point: the car-body floor over a bogie centre. Accelerations are those an
/// accelerometer fixed to the floor reads (car-body axes, gravity's share through roll and
/// pitch included, 1 g taken off the vertical), m/s².
struct RidePoint {
    int car = 0;                   ///< 1-based from the front
    std::string bogie;             ///< "front" or "rear"
    double x = 0.0, z = 0.0;       ///< position in the car frame (m; z above the rail top)
    double recordStart = 0.0;      ///< s: the car's last wheelset enters the evaluated zone
    double recordLength = 0.0;     ///< s, to the end of the run
    double maxAbsVertical = 0.0, maxAbsLateral = 0.0;
    double rmsVertical = 0.0, rmsLateral = 0.0;
    /// Sperling's Wz; NaN when the record is shorter than the band's lowest frequency allows.
    double sperlingVertical = std::numeric_limits<double>::quiet_NaN();
    double sperlingLateral = std::numeric_limits<double>::quiet_NaN();
    /// EN 12299 continuous comfort Cc_z (Wb) and Cc_y (Wd): the largest 5 s rms (m/s²);
    /// NaN when the record is shorter than 5 s.
    double comfortVertical = std::numeric_limits<double>::quiet_NaN();
    double comfortLateral = std::numeric_limits<double>::quiet_NaN();
};

struct RideSummary {
    double floorHeight = 0.0;      ///< m above the rail top
    double sperlingLowHz = 0.0, sperlingHighHz = 0.0; ///< the band Wz sums over
    std::vector<RidePoint> points; ///< per car: front bogie, rear bogie
};

struct CaseSummary {
    std::string id;
    std::string coupling;
    double axleLoadT = 0.0;            ///< t, as the scenario labelled the case
    double speedKmh = 0.0;             ///< km/h
    int cars = 0;
    std::string vehicle, consist, track;
    std::string method;                ///< how the case was integrated, in words
    std::string trackDamping;          ///< "full" or "modal"
    IrregularitySettings irregularity;
    std::vector<std::pair<std::string, std::string>> tags;
    std::vector<ProbeResult> probes;
    /// The coupling's model: method, named numbers and texts (CouplingSummary without timings).
    std::string trackModelMethod;
    std::vector<std::pair<std::string, double>> trackModelNumbers;
    std::vector<std::pair<std::string, std::string>> trackModelTexts;
    std::string trackModelHash;
    double frontAxleX0 = 0.0;          ///< m
    double simulatedTime = 0.0;        ///< s
    long steps = 0;
    double timeStep = 0.0;             ///< s taken (0 for quasi-static runs)
    double timeStepRequested = 0.0;    ///< s asked for, when larger than the step taken
    CaseTiming timing;
    /// Dynamic cases only (quasi-static runs have no dynamics to judge).
    std::optional<RunningSafetySummary> safety;
    std::optional<RideSummary> ride;
    std::string version;               ///< trackbed version that produced it
    /// Everything that defines the results, as canonical JSON text (compared on a rerun).
    std::string inputsJson;
};

} // namespace trackbed
