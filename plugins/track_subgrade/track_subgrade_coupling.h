// TrackSubgradeCoupling: the TrackCoupling the `track_subgrade` plugin registers. Per case it
// reads the track description, builds (or loads from the cache) the reduced track–subgrade
// model with the case's probes, generates the irregularity, and adds a TrackSubgradeForce
// for every wheel of the train.
// Frame: track frame = Simbody Ground (x along the track, y left, z up); SI units.
#pragma once

#include "contact/contact_model_spec.h"
#include "framework/api/track_coupling.h"
#include "plugins/track_subgrade/coupled_track.h"
#include "plugins/track_subgrade/probe_tensor_batch.h"
#include "plugins/track_subgrade/track_subgrade_force.h"

#include <memory>

namespace trackbed::track_subgrade {

class TrackSubgradeCoupling : public TrackCoupling,
                              private QuasiStaticResponse,
                              private SecondOrderStates,
                              private BatchedProbeTensors,
                              private FieldSnapshots {
public:
    /// `loadSection` false: every wheel rides the equivalent track (CoupledTrack::sectionLoaded).
    explicit TrackSubgradeCoupling(bool loadSection = true) : loadSection_(loadSection) {}
    PreparedTrack prepare(const CouplingSetup& setup) override;
    void build(SimTK::MultibodySystem& system, SimTK::GeneralForceSubsystem& forces,
               const CoupledTrain& train, double runStart, double runEnd) override;
    double initialize(SimTK::State& state) const override;
    void sample(const SimTK::State& state, CouplingSample& out) const override;
    void check(const SimTK::State& state) const override;
    CouplingSummary summary() const override;
    const QuasiStaticResponse* quasiStatic() const override { return this; }
    const SecondOrderStates* secondOrderStates() const override { return this; }
    const BatchedProbeTensors* batchedProbeTensors() const override { return this; }
    /// When prepared with CouplingSetup::fields: the reduced model then carries field rows.
    const FieldSnapshots* fieldSnapshots() const override {
        return track_ && track_->reduced->hasFields() ? this : nullptr;
    }
    /// The track block's bounds (after prepare) and the creep damping rate of the wheelsets
    /// at the case's speed and static loads (after build; creep_damping.h).
    LinearBlockBounds linearBlockBounds() const override {
        return track_ ? LinearBlockBounds{track_->maxFrequency, track_->maxDampingRate, creepDampingRate_}
                      : LinearBlockBounds{};
    }

private:
    std::vector<SecondOrderZBlock> secondOrderZ(const SimTK::State& state) const override;
    void staticProbeResponse(const std::vector<int>& rail, const std::vector<double>& x,
                             const std::vector<double>& load, std::vector<double>& sigmaZZ,
                             std::vector<double>& uz) const override;
    void deferProbeTensors(bool on) const override;
    void completeProbeTensors(std::vector<CouplingSample>& samples) const override;
    FieldGeometry fieldGeometry() const override;
    void sampleField(const SimTK::State& state, FieldSample& out) const override;
    /// The contact evaluation of `state`, the one check() or sample() made for it if any.
    const ContactEvaluation& evaluationOf(const SimTK::State& state) const;

    CouplingSetup setup_;
    bool loadSection_ = true;
    std::string origin_; ///< how the reduced model was obtained (cache hit, built in … s)
    bool creepOn_ = false;
    double creepDampingRate_ = 0.0; ///< 1/s, the largest of the wheelsets' (creep_damping.h)
    contact::ContactModelSpec contact_; ///< the track description's [contact] table
    double railLateralPosition_ = 0.0;  ///< m, the track description's rail centre lines
    std::shared_ptr<const CoupledTrack> track_;
    std::vector<SimTK::MobilizedBody> wheelsets_; ///< for the derailment check
    TrackSubgradeForce* force_ = nullptr; // owned by the Simbody force subsystem
    VerticalIrregularity irregularity_;
    /// Per wheel: the time its contact was lost (−1 while in contact); check() updates it.
    mutable std::vector<double> lostContactSince_;
    /// The evaluation of the last check(), and its time (sample() reuses it).
    mutable ContactEvaluation lastSample_;          ///< used when the force's own cannot be
    mutable const ContactEvaluation* current_ = nullptr; ///< the evaluation of the sampled state
    mutable double lastSampleTime_ = -1.0;
    /// The probe tensors' rows and the samples waiting for them (made in build()).
    mutable std::unique_ptr<ProbeTensorBatch> tensors_;
    mutable bool deferTensors_ = false;
};

} // namespace trackbed::track_subgrade
