// WinklerBeamCoupling: the TrackCoupling the `winkler_beam` plugin registers — a seconds-long
// preview of a case on a far simpler track than track_subgrade's: each rail an Euler–Bernoulli
// beam on a Winkler–Kelvin foundation fitted to the track description's static stiffness
// (foundation_fit.h), in sine modes up to 300 Hz plus the quasi-static response of the rest
// (modal_winkler_beam.h), with Hertz contact and loss of contact per wheel, no creep, and the
// case's irregularity. docs/winkler-beam.md.
//
// Probes: the model has no soil. A probe's uz is the rail deflection at the probe's x (the
// two rails' deflections interpolated linearly by the probe's lateral position, clamped to
// the rails), whatever its depth; its σzz and az are not modelled and are NaN (null in
// summary.json), so that no number stands where the model has none.
//
// Frame: track frame = Simbody Ground (x along the track in the running direction, y left,
// z up, z = 0 the undeflected rail top); SI units.
#pragma once

#include "contact/contact_model_spec.h"
#include "framework/api/track_coupling.h"
#include "plugins/winkler_beam/winkler_beam_force.h"
#include "plugins/winkler_beam/winkler_foundation.h"

#include <memory>
#include <string>
#include <vector>

namespace trackbed::winkler_beam {

/// What the coupling takes from a track description.
struct WinklerTrack {
    WinklerBeamProperties rail;
    double railLateralPosition = 0.0; ///< |y| of each rail centre line (m)
    /// The description's model length (m): probes with x < 0 sit at its middle, and the run
    /// loop takes the train across [0, modelLength], as on the FE model.
    double modelLength = 0.0;
    double railSeatStiffness = 0.0;   ///< the FE model's K the foundation was fitted to (N/m)
    double railSeatX = 0.0;           ///< where K was taken (m)
    std::string origin;               ///< how K was obtained this time
    /// The description's [contact] table: the source of G and the loss-of-contact limit are
    /// used (this model has no creep and no lateral motion to check).
    contact::ContactModelSpec contact;
};

/// Reads the description and fits the rail (K from `store`, the cache or one static solve).
WinklerTrack readWinklerTrack(const std::string& trackFile, const std::string& cacheDir, ModelStore* store);

class WinklerBeamCoupling : public TrackCoupling,
                            private QuasiStaticResponse,
                            private SecondOrderStates {
public:
    PreparedTrack prepare(const CouplingSetup& setup) override;
    /// prepare() on a given track (no description file, no static solve).
    PreparedTrack prepareWith(const CouplingSetup& setup, const WinklerTrack& track);
    void build(SimTK::MultibodySystem& system, SimTK::GeneralForceSubsystem& forces,
               const CoupledTrain& train, double runStart, double runEnd) override;
    double initialize(SimTK::State& state) const override;
    void check(const SimTK::State& state) const override;
    void sample(const SimTK::State& state, CouplingSample& out) const override;
    CouplingSummary summary() const override;
    const QuasiStaticResponse* quasiStatic() const override { return this; }
    const SecondOrderStates* secondOrderStates() const override { return this; }
    LinearBlockBounds linearBlockBounds() const override;

    /// The force element (after build; owned by the Simbody force subsystem).
    const WinklerBeamForce* force() const { return force_; }
    /// Rail deflection (m, up positive) of the probe's line at x and lateral y from rail
    /// deflections wLeft and wRight (m).
    double betweenRails(double lateral, double wLeft, double wRight) const;

private:
    std::vector<SecondOrderZBlock> secondOrderZ(const SimTK::State& state) const override;
    void staticProbeResponse(const std::vector<int>& rail, const std::vector<double>& x,
                             const std::vector<double>& load, std::vector<double>& sigmaZZ,
                             std::vector<double>& uz) const override;

    CouplingSetup setup_;
    WinklerTrack track_;
    std::vector<ProbeSpec> probes_;
    std::vector<double> designX_; ///< each wheel's contact x at t = 0 (m)
    WinklerBeamForce* force_ = nullptr; // owned by the Simbody force subsystem
    mutable std::vector<double> lostContactSince_;
    mutable BeamEvaluation spare_;
    mutable const BeamEvaluation* current_ = nullptr;
    mutable double currentTime_ = -1.0;
};

} // namespace trackbed::winkler_beam
