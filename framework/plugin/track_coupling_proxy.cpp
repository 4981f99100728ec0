// TrackCouplingProxy: see track_coupling_proxy.h.
#include "framework/plugin/track_coupling_proxy.h"

#include "framework/plugin/boundary_error.h"

#include <cassert>
#include <utility>

namespace trackbed {

TrackCouplingProxy::TrackCouplingProxy(std::unique_ptr<TrackCouplingPort> port,
                                       std::string origin)
    : port_(std::move(port)), origin_(std::move(origin)) {
    assert(port_ != nullptr && "TrackCouplingProxy without a port");
}

void TrackCouplingProxy::expectOk(const BoundaryStatus& status, const char* method) const {
    if (!status.ok()) {
        throwIfFailed(status, origin_ + ", in " + method + "()");
    }
}

PreparedTrack TrackCouplingProxy::prepare(const CouplingSetup& setup) {
    PreparedTrack out;
    expectOk(port_->prepare(setup, out), "prepare");
    return out;
}

void TrackCouplingProxy::build(SimTK::MultibodySystem& system,
                               SimTK::GeneralForceSubsystem& forces, const CoupledTrain& train,
                               double runStart, double runEnd) {
    expectOk(port_->build(system, forces, train, runStart, runEnd), "build");
}

double TrackCouplingProxy::initialize(SimTK::State& state) const {
    double sink = 0.0;
    expectOk(port_->initialize(state, sink), "initialize");
    return sink;
}

void TrackCouplingProxy::check(const SimTK::State& state) const {
    expectOk(port_->check(state), "check");
}

void TrackCouplingProxy::sample(const SimTK::State& state, CouplingSample& out) const {
    expectOk(port_->sample(state, out), "sample");
}

CouplingSummary TrackCouplingProxy::summary() const {
    CouplingSummary out;
    expectOk(port_->summary(out), "summary");
    return out;
}

const QuasiStaticResponse* TrackCouplingProxy::quasiStatic() const {
    bool has = false;
    expectOk(port_->hasQuasiStatic(has), "quasiStatic");
    return has ? &quasiStatic_ : nullptr;
}

const SecondOrderStates* TrackCouplingProxy::secondOrderStates() const {
    bool has = false;
    expectOk(port_->hasSecondOrderStates(has), "secondOrderStates");
    return has ? &secondOrder_ : nullptr;
}

const BatchedProbeTensors* TrackCouplingProxy::batchedProbeTensors() const {
    bool has = false;
    expectOk(port_->hasBatchedProbeTensors(has), "batchedProbeTensors");
    return has ? &batchedTensors_ : nullptr;
}

const FieldSnapshots* TrackCouplingProxy::fieldSnapshots() const {
    bool has = false;
    expectOk(port_->hasFieldSnapshots(has), "fieldSnapshots");
    return has ? &fieldSnapshots_ : nullptr;
}

LinearBlockBounds TrackCouplingProxy::linearBlockBounds() const {
    LinearBlockBounds out;
    expectOk(port_->linearBlockBounds(out), "linearBlockBounds");
    return out;
}

void TrackCouplingProxy::QuasiStaticProxy::staticProbeResponse(const std::vector<int>& rail,
                                                               const std::vector<double>& x,
                                                               const std::vector<double>& load,
                                                               std::vector<double>& sigmaZZ,
                                                               std::vector<double>& uz) const {
    owner_.expectOk(owner_.port_->staticProbeResponse(rail, x, load, sigmaZZ, uz),
                    "quasiStatic()->staticProbeResponse");
}

std::vector<SecondOrderZBlock>
TrackCouplingProxy::SecondOrderProxy::secondOrderZ(const SimTK::State& state) const {
    std::vector<SecondOrderZBlock> out;
    owner_.expectOk(owner_.port_->secondOrderZ(state, out), "secondOrderStates()->secondOrderZ");
    return out;
}

void TrackCouplingProxy::BatchedTensorsProxy::deferProbeTensors(bool on) const {
    owner_.expectOk(owner_.port_->deferProbeTensors(on), "batchedProbeTensors()->deferProbeTensors");
}

void TrackCouplingProxy::BatchedTensorsProxy::completeProbeTensors(
    std::vector<CouplingSample>& samples) const {
    owner_.expectOk(owner_.port_->completeProbeTensors(samples),
                    "batchedProbeTensors()->completeProbeTensors");
}

FieldGeometry TrackCouplingProxy::FieldSnapshotsProxy::fieldGeometry() const {
    FieldGeometry out;
    owner_.expectOk(owner_.port_->fieldGeometry(out), "fieldSnapshots()->fieldGeometry");
    return out;
}

void TrackCouplingProxy::FieldSnapshotsProxy::sampleField(const SimTK::State& state,
                                                           FieldSample& out) const {
    owner_.expectOk(owner_.port_->sampleField(state, out), "fieldSnapshots()->sampleField");
}

} // namespace trackbed
