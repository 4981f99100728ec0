// TrackCouplingPort: the TrackCoupling interface (track_coupling.h) as it crosses the plugin
// boundary — every method returns a BoundaryStatus (boundary_status.h) and hands its result
// back through an out-parameter. Same scheme as scenario_port.h: TrackCouplingAdapter (plugin
// side, made by Registry::addTrackCoupling in the plugin's translation unit) catches on the
// plugin side; the host's proxy (framework/plugin/track_coupling_proxy.h) implements
// TrackCoupling, and the capabilities, on top of the port and throws the host's own exceptions.
//
// The capabilities (quasiStatic(), secondOrderStates(), batchedProbeTensors(), fieldSnapshots())
// are objects of the plugin: the port asks
// whether the coupling has one and calls it itself, so the host never calls them directly.
//
// Not through a port: Simbody calls the force elements that build() adds, and the plugin calls
// the host's ModelStore; an exception thrown there unwinds through Simbody or the store to the
// nearest catch (docs/plugins.md, "Errors").
#pragma once

#include "framework/api/boundary_status.h"
#include "framework/api/track_coupling.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace trackbed {

class TrackCouplingPort {
public:
    virtual ~TrackCouplingPort() = default;
    virtual BoundaryStatus prepare(const CouplingSetup& setup, PreparedTrack& out) noexcept = 0;
    virtual BoundaryStatus build(SimTK::MultibodySystem& system,
                                 SimTK::GeneralForceSubsystem& forces, const CoupledTrain& train,
                                 double runStart, double runEnd) noexcept = 0;
    virtual BoundaryStatus initialize(SimTK::State& state, double& sink) const noexcept = 0;
    virtual BoundaryStatus check(const SimTK::State& state) const noexcept = 0;
    virtual BoundaryStatus sample(const SimTK::State& state, CouplingSample& out) const noexcept = 0;
    virtual BoundaryStatus summary(CouplingSummary& out) const noexcept = 0;
    virtual BoundaryStatus linearBlockBounds(LinearBlockBounds& out) const noexcept = 0;

    /// Whether the coupling has the QuasiStaticResponse capability now.
    virtual BoundaryStatus hasQuasiStatic(bool& out) const noexcept = 0;
    /// Its staticProbeResponse(); a failure when the coupling does not have it.
    virtual BoundaryStatus staticProbeResponse(const std::vector<int>& rail,
                                               const std::vector<double>& x,
                                               const std::vector<double>& load,
                                               std::vector<double>& sigmaZZ,
                                               std::vector<double>& uz) const noexcept = 0;
    /// Whether the coupling has the SecondOrderStates capability now.
    virtual BoundaryStatus hasSecondOrderStates(bool& out) const noexcept = 0;
    /// Its secondOrderZ(); a failure when the coupling does not have it.
    virtual BoundaryStatus secondOrderZ(const SimTK::State& state,
                                        std::vector<SecondOrderZBlock>& out) const noexcept = 0;
    /// Whether the coupling has the BatchedProbeTensors capability now.
    virtual BoundaryStatus hasBatchedProbeTensors(bool& out) const noexcept = 0;
    /// Its deferProbeTensors() and completeProbeTensors(); failures without it.
    virtual BoundaryStatus deferProbeTensors(bool on) const noexcept = 0;
    virtual BoundaryStatus completeProbeTensors(std::vector<CouplingSample>& samples) const noexcept = 0;
    /// Whether the coupling has the FieldSnapshots capability now; its methods (failures
    /// when it does not have it).
    virtual BoundaryStatus hasFieldSnapshots(bool& out) const noexcept = 0;
    virtual BoundaryStatus fieldGeometry(FieldGeometry& out) const noexcept = 0;
    virtual BoundaryStatus sampleField(const SimTK::State& state, FieldSample& out) const noexcept = 0;
};

/// The plugin side of a TrackCouplingPort: calls the plugin's TrackCoupling, catches on the
/// plugin side. Defined in this header: instantiated where a plugin registers.
class TrackCouplingAdapter final : public TrackCouplingPort {
public:
    explicit TrackCouplingAdapter(std::unique_ptr<TrackCoupling> coupling)
        : coupling_(std::move(coupling)) {}

    BoundaryStatus prepare(const CouplingSetup& setup, PreparedTrack& out) noexcept override {
        return callGuarded([&] { out = coupling_->prepare(setup); });
    }
    BoundaryStatus build(SimTK::MultibodySystem& system, SimTK::GeneralForceSubsystem& forces,
                         const CoupledTrain& train, double runStart,
                         double runEnd) noexcept override {
        return callGuarded([&] { coupling_->build(system, forces, train, runStart, runEnd); });
    }
    BoundaryStatus initialize(SimTK::State& state, double& sink) const noexcept override {
        return callGuarded([&] { sink = coupling_->initialize(state); });
    }
    BoundaryStatus check(const SimTK::State& state) const noexcept override {
        return callGuarded([&] { coupling_->check(state); });
    }
    BoundaryStatus sample(const SimTK::State& state, CouplingSample& out) const noexcept override {
        return callGuarded([&] { coupling_->sample(state, out); });
    }
    BoundaryStatus summary(CouplingSummary& out) const noexcept override {
        return callGuarded([&] { out = coupling_->summary(); });
    }
    BoundaryStatus linearBlockBounds(LinearBlockBounds& out) const noexcept override {
        return callGuarded([&] { out = coupling_->linearBlockBounds(); });
    }
    BoundaryStatus hasQuasiStatic(bool& out) const noexcept override {
        return callGuarded([&] { out = coupling_->quasiStatic() != nullptr; });
    }
    BoundaryStatus staticProbeResponse(const std::vector<int>& rail, const std::vector<double>& x,
                                       const std::vector<double>& load,
                                       std::vector<double>& sigmaZZ,
                                       std::vector<double>& uz) const noexcept override {
        return callGuarded([&] {
            required(coupling_->quasiStatic(), "QuasiStaticResponse")
                .staticProbeResponse(rail, x, load, sigmaZZ, uz);
        });
    }
    BoundaryStatus hasSecondOrderStates(bool& out) const noexcept override {
        return callGuarded([&] { out = coupling_->secondOrderStates() != nullptr; });
    }
    BoundaryStatus secondOrderZ(const SimTK::State& state,
                                std::vector<SecondOrderZBlock>& out) const noexcept override {
        return callGuarded([&] {
            out = required(coupling_->secondOrderStates(), "SecondOrderStates").secondOrderZ(state);
        });
    }
    BoundaryStatus hasBatchedProbeTensors(bool& out) const noexcept override {
        return callGuarded([&] { out = coupling_->batchedProbeTensors() != nullptr; });
    }
    BoundaryStatus deferProbeTensors(bool on) const noexcept override {
        return callGuarded([&] {
            required(coupling_->batchedProbeTensors(), "BatchedProbeTensors").deferProbeTensors(on);
        });
    }
    BoundaryStatus completeProbeTensors(std::vector<CouplingSample>& samples) const noexcept override {
        return callGuarded([&] {
            required(coupling_->batchedProbeTensors(), "BatchedProbeTensors").completeProbeTensors(samples);
        });
    }
    BoundaryStatus hasFieldSnapshots(bool& out) const noexcept override {
        return callGuarded([&] { out = coupling_->fieldSnapshots() != nullptr; });
    }
    BoundaryStatus fieldGeometry(FieldGeometry& out) const noexcept override {
        return callGuarded([&] { out = required(coupling_->fieldSnapshots(), "FieldSnapshots").fieldGeometry(); });
    }
    BoundaryStatus sampleField(const SimTK::State& state, FieldSample& out) const noexcept override {
        return callGuarded([&] { required(coupling_->fieldSnapshots(), "FieldSnapshots").sampleField(state, out); });
    }

private:
    template <class Capability>
    static const Capability& required(const Capability* capability, const char* name) {
        if (capability == nullptr) {
            throw std::logic_error(std::string("the coupling has no ") + name + " capability");
        }
        return *capability;
    }

    std::unique_ptr<TrackCoupling> coupling_;
};

} // namespace trackbed
