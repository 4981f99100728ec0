// TrackCouplingProxy: the host's TrackCoupling for a coupling that a plugin registered. Each
// method, and each capability's, calls the plugin's TrackCouplingPort
// (framework/api/track_coupling_port.h) and turns a failed status into the host's own
// exception naming the plugin (boundary_error.h): check()'s NumericalError stays a
// NumericalError, bad input an InputError. Made by Registry::makeTrackCoupling; owns the port
// (and through it the plugin's object). Frames and units: those of TrackCoupling.
#pragma once

#include "framework/api/track_coupling.h"
#include "framework/api/track_coupling_port.h"

#include <memory>
#include <string>
#include <vector>

namespace trackbed {

class TrackCouplingProxy final : public TrackCoupling {
public:
    /// `origin`: "track-coupling 'NAME' of plugin 'PLUGIN' (FILE)", the start of every error
    /// message.
    TrackCouplingProxy(std::unique_ptr<TrackCouplingPort> port, std::string origin);
    // The capability objects refer to this proxy: it stays where it was made.
    TrackCouplingProxy(const TrackCouplingProxy&) = delete;
    TrackCouplingProxy& operator=(const TrackCouplingProxy&) = delete;

    PreparedTrack prepare(const CouplingSetup& setup) override;
    void build(SimTK::MultibodySystem& system, SimTK::GeneralForceSubsystem& forces,
               const CoupledTrain& train, double runStart, double runEnd) override;
    double initialize(SimTK::State& state) const override;
    void check(const SimTK::State& state) const override;
    void sample(const SimTK::State& state, CouplingSample& out) const override;
    CouplingSummary summary() const override;
    /// This proxy's own capability objects, when the plugin's coupling has them.
    const QuasiStaticResponse* quasiStatic() const override;
    const SecondOrderStates* secondOrderStates() const override;
    const BatchedProbeTensors* batchedProbeTensors() const override;
    const FieldSnapshots* fieldSnapshots() const override;
    LinearBlockBounds linearBlockBounds() const override;

private:
    class QuasiStaticProxy final : public QuasiStaticResponse {
    public:
        explicit QuasiStaticProxy(const TrackCouplingProxy& owner) : owner_(owner) {}
        void staticProbeResponse(const std::vector<int>& rail, const std::vector<double>& x,
                                 const std::vector<double>& load, std::vector<double>& sigmaZZ,
                                 std::vector<double>& uz) const override;

    private:
        const TrackCouplingProxy& owner_;
    };
    class SecondOrderProxy final : public SecondOrderStates {
    public:
        explicit SecondOrderProxy(const TrackCouplingProxy& owner) : owner_(owner) {}
        std::vector<SecondOrderZBlock> secondOrderZ(const SimTK::State& state) const override;

    private:
        const TrackCouplingProxy& owner_;
    };

    class BatchedTensorsProxy final : public BatchedProbeTensors {
    public:
        explicit BatchedTensorsProxy(const TrackCouplingProxy& owner) : owner_(owner) {}
        void deferProbeTensors(bool on) const override;
        void completeProbeTensors(std::vector<CouplingSample>& samples) const override;

    private:
        const TrackCouplingProxy& owner_;
    };
    class FieldSnapshotsProxy final : public FieldSnapshots {
    public:
        explicit FieldSnapshotsProxy(const TrackCouplingProxy& owner) : owner_(owner) {}
        FieldGeometry fieldGeometry() const override;
        void sampleField(const SimTK::State& state, FieldSample& out) const override;

    private:
        const TrackCouplingProxy& owner_;
    };

    void expectOk(const BoundaryStatus& status, const char* method) const;

    std::unique_ptr<TrackCouplingPort> port_;
    std::string origin_;
    QuasiStaticProxy quasiStatic_{*this};
    SecondOrderProxy secondOrder_{*this};
    BatchedTensorsProxy batchedTensors_{*this};
    FieldSnapshotsProxy fieldSnapshots_{*this};
};

} // namespace trackbed
