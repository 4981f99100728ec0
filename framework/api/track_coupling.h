// TrackCoupling: the interface of a force plugin that couples a train to a track model
// (the force plugins in plugins/). One object per case, owned by the run loop.
//
// Data flow of a case (framework/run/case_runner.cpp):
//   prepare(setup)        → PreparedTrack: where the track model lies, the probes placed on it
//                           and the identity of the model (for reuse of finished cases);
//   build(system, train)  → adds the coupling's forces to the Simbody system;
//   initialize(state)     → track states at static equilibrium; returns how far the train sinks;
//   check / sample        → at every output time;
//   summary()             → typed facts about the model and the time spent, for summary.json.
// Optional capabilities (each nullptr when the coupling does not have it), so that the core
// interface stays small: quasiStatic() (static probe response to moving loads),
// secondOrderStates() (its Z as position/velocity pairs for the velocity Verlet integrator),
// linearBlockBounds() (for the integrators' stability check), batchedProbeTensors() (the probe
// tensors of many output samples in one product), fieldSnapshots() (whole fields for the VTK
// time series, field_snapshots.h).
//
// Frames: track frame = Simbody Ground (x along the track in the running direction, y left,
// z up, z = 0 the undeflected rail top); SI units.
#pragma once

#include "framework/api/case_spec.h"
#include "framework/api/field_snapshots.h"
#include "framework/api/model_store.h"
#include "framework/api/state_layout.h"

#include <SimTKsimbody.h>

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace trackbed {

/// What the coupling needs to know about the case beyond the Simbody system.
struct CouplingSetup {
    std::string trackFile;
    std::string cacheDir;               ///< where the coupling may cache models on disk
    /// Models shared between the cases of this process (owned by the host; may be null).
    ModelStore* models = nullptr;
    IrregularitySettings irregularity;
    std::vector<ProbeSpec> probes;
    double speed = 0.0;                 ///< m/s
    /// Use only the diagonal of the track damping (faster; see the coupling's docs).
    bool modalDamping = false;
    /// Prepare the model so that fieldSnapshots() can reconstruct fields (the case writes them).
    bool fields = false;
    /// Where prepare() reports a long build of its model: the stage, and the estimated
    /// fraction of the build done (0 … 1, non-decreasing). Empty: report nothing.
    std::function<void(const std::string& stage, double fraction)> progress;
};

/// The result of prepare(): known before the train is placed.
struct PreparedTrack {
    double modelStart = 0.0;            ///< track x where the track model begins (m)
    double modelEnd = 0.0;              ///< … and ends (m); the train must cross [start, end]
    std::vector<ProbeSpec> probes;      ///< the case's probes, placed (x resolved)
    /// Identity of the model actually used: changes whenever its results could.
    std::string modelHash;
    /// Per probe (same order): the highest frequency (Hz) up to which the model's response
    /// at the probe is verified (mesh and model reduction); 0 = not known. Accelerations are
    /// reported low-passed at this band (summary.json max_az_resolved_m_s2).
    std::vector<double> resolvedBandHz;
    /// How resolvedBandHz was decided, in words (summary.json track_model.resolved_band_basis).
    std::string resolvedBandBasis;
};

/// One wheelset as a coupling sees it. Stations are in the wheelset body frame (origin at
/// the axle centre, axes parallel to the track frame in the design configuration).
struct CoupledWheelset {
    SimTK::MobilizedBody body;                   ///< the wheelset body
    double nominalX = 0.0;                       ///< design x behind the train's front (m), ≤ 0
    double wheelRadius = 0.0;                    ///< m
    double contactHalfSpacing = 0.0;             ///< m: lateral distance axle centre → contact
    std::array<SimTK::Vec3, 2> contactStation;   ///< left, right (m, body frame)
    std::array<double, 2> staticLoad{};          ///< left, right (N, downward on the rail)
    std::string profile;                         ///< wheel profile name ("" = the default)
};

/// The train as a coupling sees it: wheelsets front to back, and how it moves.
struct CoupledTrain {
    double speed = 0.0;                          ///< m/s
    double frontAxleX0 = 0.0;                    ///< track x of the leading wheelset at t = 0 (m)
    std::vector<CoupledWheelset> wheelsets;
};

/// One output sample: probe values and wheel–rail forces at a time.
struct CouplingSample {
    double time = 0.0;
    std::vector<double> probeSigmaZZ;   ///< Pa, compression positive
    std::vector<double> probeAz;        ///< m/s², up positive
    std::vector<double> probeUz;        ///< m, up positive
    std::vector<double> wheelLoads;     ///< N, per wheel: wheelset-major, left then right
    /// N, per wheel in the same order: the force of the rail on the wheel along track y
    /// (lateral, left positive) and along z (vertical: the normal force and the vertical part
    /// of any creep force). Both empty when the coupling has no tangential contact forces:
    /// then the lateral force is 0 and the vertical one is wheelLoads.
    std::vector<double> wheelLateralForces;
    std::vector<double> wheelVerticalForces;
    /// The stress and strain tensors at each probe, 6 per probe in Voigt order xx, yy, zz, yz,
    /// xz, xy (Pa; strain 1 with engineering shear γ = 2ε), compression positive (the negated
    /// tensile-positive tensor). Point values of the element holding the probe, so the zz
    /// entry may differ from probeSigmaZZ (track/probe_recovery.h). Empty when the coupling
    /// has no tensors.
    std::vector<double> probeStress;
    std::vector<double> probeStrain;
};

/// Facts about the model a case ran on (summary.json "track_model") and the time the
/// coupling spent (summary.json "timing"). Names are snake_case with their unit as suffix.
struct CouplingSummary {
    std::string method;                                       ///< e.g. "reduced FE, 839 coordinates"
    std::vector<std::pair<std::string, double>> numbers;      ///< e.g. {"section_start_m", 0.0}
    std::vector<std::pair<std::string, std::string>> texts;   ///< e.g. {"contact", "Hertz"}
    /// How the model was obtained this time ("cache hit", "built in 312 s"): differs between
    /// runs, so it is reported on the console, not in the summary.
    std::string origin;
    double trackSeconds = 0.0;     ///< s spent in the track model's equations
    double contactSeconds = 0.0;   ///< s spent in the contact (the rest of the force element)
    long forceEvaluations = 0;     ///< evaluations of the coupling's forces
};

/// Capability: the static response at the probes to vertical wheel loads, for the
/// quasi-static shortcut of the slowest runs.
class QuasiStaticResponse {
public:
    virtual ~QuasiStaticResponse() = default;
    /// Loads (N, downward positive) on rails (0 left, 1 right) at track x (m) → σzz (Pa,
    /// compression positive) and uz (m, up positive) per probe.
    virtual void staticProbeResponse(const std::vector<int>& rail, const std::vector<double>& x,
                                     const std::vector<double>& load, std::vector<double>& sigmaZZ,
                                     std::vector<double>& uz) const = 0;
};

/// Capability: the coupling's auxiliary states (Z) as position/velocity pairs.
class SecondOrderStates {
public:
    virtual ~SecondOrderStates() = default;
    /// In the system's Z indexing (state realized to Model). A coupling whose Z are not all
    /// such pairs does not offer this capability and runs with RK3 only.
    virtual std::vector<SecondOrderZBlock> secondOrderZ(const SimTK::State& state) const = 0;
};

/// Capability: the probe tensors (CouplingSample::probeStress, probeStrain) of a block of
/// output samples at once. They are the costliest part of a sample: a product over all the
/// model's coordinates per sample, which a block of samples does as one matrix product.
class BatchedProbeTensors {
public:
    virtual ~BatchedProbeTensors() = default;
    /// While on, sample() leaves probeStress and probeStrain empty and keeps what they need.
    virtual void deferProbeTensors(bool on) const = 0;
    /// Fills probeStress and probeStrain of `samples`: the samples sample() took since the
    /// previous call (or since deferral began), oldest first, exactly that many.
    virtual void completeProbeTensors(std::vector<CouplingSample>& samples) const = 0;
};

class TrackCoupling {
public:
    virtual ~TrackCoupling() = default;
    /// Reads the track description and loads (or builds and caches) the track model.
    virtual PreparedTrack prepare(const CouplingSetup& setup) = 0;
    /// Adds the contact and track forces to the system (before realizeTopology). The wheels
    /// will run over track x in [runStart, runEnd] (an irregularity must cover it).
    virtual void build(SimTK::MultibodySystem& system, SimTK::GeneralForceSubsystem& forces,
                       const CoupledTrain& train, double runStart, double runEnd) = 0;
    /// Sets the coupling's states for the train at rest in its design configuration (after
    /// realizeTopology) and returns how far (m, positive down) the whole train must sink
    /// for static equilibrium on this track; the run loop moves every body of the train.
    virtual double initialize(SimTK::State& state) const = 0;
    /// Throws NumericalError if the state shows trouble (NaN, lost contact too long, derailment).
    virtual void check(const SimTK::State& state) const = 0;
    /// Reads probes and forces (realizes the state to Acceleration as needed).
    virtual void sample(const SimTK::State& state, CouplingSample& out) const = 0;
    /// After prepare (and, for the timings, after the run).
    virtual CouplingSummary summary() const = 0;

    virtual const QuasiStaticResponse* quasiStatic() const { return nullptr; }
    virtual const SecondOrderStates* secondOrderStates() const { return nullptr; }
    virtual const BatchedProbeTensors* batchedProbeTensors() const { return nullptr; }
    /// After a prepare() with CouplingSetup::fields.
    virtual const FieldSnapshots* fieldSnapshots() const { return nullptr; }
    /// Bounds of the coupling's linear block for the stability check (after prepare);
    /// zeros when not known.
    virtual LinearBlockBounds linearBlockBounds() const { return {}; }
};

} // namespace trackbed
