// TrackCoupling: the interface of a force plugin that couples a train to a track model
// (the first is plugins/track_subgrade). One object per case, owned by the run loop.
// Frames: track frame (x along the track in the running direction, y left, z up); SI units.
#pragma once

#include "framework/api/case_spec.h"
#include "framework/api/state_layout.h"

#include <string>
#include <vector>

namespace SimTK {
class MultibodySystem;
class GeneralForceSubsystem;
class State;
} // namespace SimTK

namespace trackbed {
namespace vehicles {
struct TrainModel;
}

/// What the coupling needs to know about the case beyond the Simbody system.
struct CouplingSetup {
    std::string trackFile;
    std::string cacheDir;               ///< where reduced models are cached
    IrregularitySettings irregularity;
    std::vector<ProbeSpec> probes;
    double speed = 0.0;                 ///< m/s
    /// Use only the diagonal of the reduced track damping (faster; see the coupling's docs).
    bool modalDamping = false;
    /// Kalker creep forces on the wheels (off: vertical contact only).
    bool creep = true;
};

/// One output sample: probe values and wheel–rail forces at a time.
struct CouplingSample {
    double time = 0.0;
    std::vector<double> probeSigmaZZ;   ///< Pa, compression positive
    std::vector<double> probeAz;        ///< m/s², up positive
    std::vector<double> probeUz;        ///< m, up positive
    std::vector<double> wheelLoads;     ///< N, per wheel: wheelset-major, left then right
};

class TrackCoupling {
public:
    virtual ~TrackCoupling() = default;
    /// Loads (or builds and caches) the track model and the irregularity; after this the
    /// track range is known, so the run loop can place the train.
    virtual void prepare(const CouplingSetup& setup) = 0;
    /// Adds the contact and track forces to the system (before realizeTopology). The wheels
    /// will run over track x in [runStart, runEnd] (the irregularity must cover it).
    virtual void build(SimTK::MultibodySystem& system, SimTK::GeneralForceSubsystem& forces,
                       const vehicles::TrainModel& train, double runStart, double runEnd) = 0;
    /// Sets the track states and shifts the vehicle to static equilibrium (after realizeTopology).
    virtual void initialize(SimTK::State& state) const = 0;
    /// Reads probes and forces (realizes the state to Acceleration as needed).
    virtual void sample(const SimTK::State& state, CouplingSample& out) const = 0;
    /// The coupling's auxiliary states (Z) as position/velocity pairs, in the system's Z
    /// indexing (state realized to Model), for the second-order integrator; empty if the
    /// coupling adds no Z. A coupling whose Z are not all such pairs can run with RK3 only.
    virtual std::vector<SecondOrderZBlock> secondOrderZ(const SimTK::State& state) const {
        (void)state;
        return {};
    }
    /// Bounds of the coupling's linear block for the stability check (after prepare);
    /// zeros when not known.
    virtual LinearBlockBounds linearBlockBounds() const { return {}; }
    /// Throws NumericalError if the state shows trouble (NaN, lost contact too long, derailment).
    virtual void check(const SimTK::State& state) const = 0;
    /// Static response at the probes to vertical wheel loads (N, downward positive) on the
    /// given rails (0 left, 1 right) at track positions x (m): σzz (Pa, compression
    /// positive) and uz (m). Used by the quasi-static shortcut for the slowest runs.
    virtual void staticProbeResponse(const std::vector<int>& rail, const std::vector<double>& x,
                                     const std::vector<double>& load, std::vector<double>& sigmaZZ,
                                     std::vector<double>& uz) const = 0;
    /// Probe descriptions after placement (x resolved), and a hash of the track model used.
    virtual std::vector<ProbeSpec> probes() const = 0;
    virtual std::string trackModelHash() const = 0;
    /// A JSON object describing the track model used (sizes, method, where it came from).
    virtual std::string modelSummaryJson() const = 0;
    /// Track x range where the FE model lies (the train must cross it).
    virtual double trackStart() const = 0;
    virtual double trackEnd() const = 0;
};

} // namespace trackbed
