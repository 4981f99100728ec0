#include "plugins/winkler_beam/winkler_beam_coupling.h"

#include "common/input_error.h"
#include "contact/hertz_contact.h"
#include "plugins/winkler_beam/foundation_fit.h"
#include "track/track_description.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace trackbed::winkler_beam {

namespace {
/// The highest dynamic frequency (Hz): the band of the reduced FE model's dynamic coordinates
/// (docs/reduction.md), so that both couplings carry the track's inertia over the same band;
/// the modes above respond quasi-statically.
constexpr double kDynamicCutoffHz = 300.0;
/// Beyond the end clearance (modal_winkler_beam.h), the beam extends this far past the run (m).
constexpr double kBeamExtra = 1.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Where the track description's model begins (track frame x, m; track/track_description.h).
constexpr double kModelStart = 0.0;

std::string numberText(double v) {
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}
} // namespace

WinklerTrack readWinklerTrack(const std::string& trackFile, const std::string& cacheDir, ModelStore* store) {
    const track::TrackDescription desc = track::readTrackDescription(trackFile);
    const contact::ContactModelSpec contactSpec = contact::readTrackContactModel(trackFile);
    const RailSeatStiffness k = loadOrCalcRailSeatStiffness(desc, cacheDir, store);
    WinklerTrack t;
    t.rail = fitWinklerRail(desc, k.stiffness);
    t.railLateralPosition = desc.rail.lateralPosition;
    t.modelLength = desc.modelLength;
    t.railSeatStiffness = k.stiffness;
    t.railSeatX = k.x;
    t.origin = "rail-seat stiffness " + k.origin;
    t.contact = contactSpec;
    return t;
}

PreparedTrack WinklerBeamCoupling::prepare(const CouplingSetup& setup) {
    return prepareWith(setup, readWinklerTrack(setup.trackFile, setup.cacheDir, setup.models));
}

PreparedTrack WinklerBeamCoupling::prepareWith(const CouplingSetup& setup, const WinklerTrack& track) {
    setup_ = setup;
    track_ = track;
    PreparedTrack out;
    out.modelStart = kModelStart;
    out.modelEnd = track.modelLength;
    probes_.clear();
    for (ProbeSpec p : setup.probes) {
        if (p.x < 0) p.x = 0.5 * track.modelLength;
        probes_.push_back(p);
    }
    out.probes = probes_;
    // Readable instead of hashed: everything the results depend on beyond the case's inputs.
    const WinklerBeamProperties& r = track.rail;
    out.modelHash = "winkler_beam-1 EI=" + numberText(r.bendingStiffness) + " m=" +
                    numberText(r.massPerLength) + " k=" + numberText(r.foundationStiffness) +
                    " c=" + numberText(r.foundationDamping) + " cutoff_Hz=" + numberText(kDynamicCutoffHz);
    return out;
}

void WinklerBeamCoupling::build(SimTK::MultibodySystem&, SimTK::GeneralForceSubsystem& forces,
                                const CoupledTrain& train, double runStart, double runEnd) {
    // One beam under the whole run, its simply supported ends far enough out that the wheels
    // see the infinite beam (modal_winkler_beam.h).
    const double clearance = ModalWinklerBeam::endClearance(track_.rail) + kBeamExtra;
    double lo = runStart, hi = runEnd;
    for (const ProbeSpec& p : probes_) {
        lo = std::min(lo, p.x);
        hi = std::max(hi, p.x);
    }
    auto beam = std::make_shared<const ModalWinklerBeam>(track_.rail, lo - clearance,
                                                         hi - lo + 2 * clearance,
                                                         2 * M_PI * kDynamicCutoffHz);
    // The same fade-in as track_subgrade: from behind the front wheelset's start to 1 m
    // before the model, so that the train starts in equilibrium on a smooth rail.
    contact::VerticalIrregularity irregularity;
    const IrregularitySettings& s = setup_.irregularity;
    if (s.enabled) {
        contact::IrregularitySpec spec;
        spec.fraClass = s.fraClass;
        spec.satoA = s.satoA;
        spec.lambdaMin = s.lambdaMin;
        spec.lambdaMax = s.lambdaMax;
        spec.lambdaSwitch = s.lambdaSwitch;
        spec.seed = s.seed;
        irregularity = contact::fadedVerticalIrregularity(spec, runStart, runEnd,
                                                          train.frontAxleX0 + 0.5, kModelStart - 1.0);
    }
    std::vector<WheelOnRail> wheels;
    for (const CoupledWheelset& ws : train.wheelsets) {
        // The [contact] table's source of G, as track_subgrade (default: Zhai, worn tread).
        const contact::ContactModelSpec& cs = track_.contact;
        const double G = contact::contactConstantOf(
            cs, ws.wheelRadius,
            contact::centredCurvatures(cs, ws.wheelRadius, ws.contactHalfSpacing, track_.railLateralPosition));
        for (int side = 0; side < 2; ++side)
            wheels.push_back({ws.body, ws.contactStation[side], side, G, ws.staticLoad[side]});
    }
    designX_.clear();
    for (const CoupledWheelset& ws : train.wheelsets)
        for (int side = 0; side < 2; ++side)
            designX_.push_back(train.frontAxleX0 + ws.nominalX + ws.contactStation[side][0]);
    force_ = new WinklerBeamForce(forces, std::move(beam), std::move(wheels), std::move(irregularity));
    SimTK::Force::Custom(forces, force_); // the subsystem owns the implementation
    lostContactSince_.clear();
    current_ = nullptr;
    currentTime_ = -1.0;
}

double WinklerBeamCoupling::initialize(SimTK::State& state) const {
    // The rails statically deflected under every wheel's static load; the train sinks by the
    // mean of each wheel's rail deflection plus its Hertz approach.
    if (!force_) throw std::logic_error("WinklerBeamCoupling::initialize before build");
    const std::vector<double> w = force_->setStaticState(state, designX_);
    const int nw = force_->wheelCount();
    if (nw == 0) return 0.0;
    double sink = 0.0;
    for (int j = 0; j < nw; ++j) {
        const WheelOnRail& wheel = force_->wheels()[j];
        sink += -w[j] + contact::HertzContact{wheel.contactConstant}.compressionForLoad(wheel.staticLoad);
    }
    return sink / nw;
}

double WinklerBeamCoupling::betweenRails(double lateral, double wLeft, double wRight) const {
    const double b = track_.railLateralPosition;
    const double t = b > 0 ? std::clamp((lateral + b) / (2 * b), 0.0, 1.0) : 0.5;
    return t * wLeft + (1.0 - t) * wRight;
}

void WinklerBeamCoupling::check(const SimTK::State& state) const {
    const SimTK::Vector& z = state.getZ(force_->subsystem());
    for (int i = 0; i < z.size(); ++i) {
        if (!std::isfinite(z[i])) {
            std::ostringstream msg;
            msg << "rail state is not finite at t = " << state.getTime() << " s";
            throw NumericalError(msg.str());
        }
    }
    current_ = &force_->evaluationFor(state, spare_);
    currentTime_ = state.getTime();
    const BeamEvaluation& e = *current_;
    lostContactSince_.resize(e.load.size(), -1.0);
    for (size_t j = 0; j < e.load.size(); ++j) {
        if (e.load[j] > 0.0) {
            lostContactSince_[j] = -1.0;
        } else if (lostContactSince_[j] < 0.0) {
            lostContactSince_[j] = state.getTime();
        } else if (state.getTime() - lostContactSince_[j] > track_.contact.maxLossOfContact) {
            std::ostringstream msg;
            msg << "wheel " << j / 2 + 1 << (j % 2 ? " right" : " left") << " lost contact for more than "
                << track_.contact.maxLossOfContact << " s ([contact] max_loss_of_contact_time) at t = " << state.getTime() << " s, x = " << e.x[j] << " m";
            throw NumericalError(msg.str());
        }
    }
}

void WinklerBeamCoupling::sample(const SimTK::State& state, CouplingSample& out) const {
    if (!current_ || currentTime_ != state.getTime()) {
        current_ = &force_->evaluationFor(state, spare_);
        currentTime_ = state.getTime();
    }
    const BeamEvaluation& e = *current_;
    out.time = state.getTime();
    const size_t np = probes_.size();
    out.probeSigmaZZ.assign(np, kNaN);
    out.probeAz.assign(np, kNaN);
    out.probeUz.resize(np);
    double x = kNaN, left = 0.0, right = 0.0; // probes at one x share the rails' deflection
    for (size_t p = 0; p < np; ++p) {
        if (probes_[p].x != x) {
            x = probes_[p].x;
            left = force_->railDeflection(e, 0, x);
            right = force_->railDeflection(e, 1, x);
        }
        out.probeUz[p] = betweenRails(probes_[p].lateral, left, right);
    }
    out.wheelLoads = e.load;
}

std::vector<SecondOrderZBlock> WinklerBeamCoupling::secondOrderZ(const SimTK::State& state) const {
    if (!force_) throw std::logic_error("WinklerBeamCoupling::secondOrderZ before build");
    return force_->secondOrderZ(state);
}

void WinklerBeamCoupling::staticProbeResponse(const std::vector<int>& rail, const std::vector<double>& x,
                                              const std::vector<double>& load,
                                              std::vector<double>& sigmaZZ, std::vector<double>& uz) const {
    // The infinite beam's closed form, superposed: w(x) = −Σ_j G(x − x_j) P_j per rail.
    sigmaZZ.assign(probes_.size(), kNaN);
    uz.resize(probes_.size());
    for (size_t p = 0; p < probes_.size(); ++p) {
        double w[2] = {0.0, 0.0};
        for (size_t j = 0; j < x.size(); ++j)
            w[rail[j] == 0 ? 0 : 1] -= staticInfluence(track_.rail, probes_[p].x - x[j]) * load[j];
        uz[p] = betweenRails(probes_[p].lateral, w[0], w[1]);
    }
}

LinearBlockBounds WinklerBeamCoupling::linearBlockBounds() const {
    // Before build the beam's length is not known; its modes stay below the cut-off.
    const double rate = track_.rail.foundationDamping / track_.rail.massPerLength;
    return {force_ ? force_->beam().maxFrequency() : 2 * M_PI * kDynamicCutoffHz, rate};
}

CouplingSummary WinklerBeamCoupling::summary() const {
    const WinklerBeamProperties& r = track_.rail;
    CouplingSummary s;
    s.method = "Euler-Bernoulli rails on a Winkler-Kelvin foundation fitted to the FE model's "
               "rail-seat stiffness: sine modes <= " + numberText(kDynamicCutoffHz) +
               " Hz and the quasi-static response of the rest";
    s.numbers = {
        {"rail_seat_stiffness_N_m", track_.railSeatStiffness},
        {"rail_seat_x_m", track_.railSeatX},
        {"rail_bending_stiffness_N_m2", r.bendingStiffness},
        {"rail_mass_kg_m", r.massPerLength},
        {"foundation_stiffness_N_m2", r.foundationStiffness},
        {"foundation_damping_N_s_m2", r.foundationDamping},
        {"beta_per_m", r.beta()},
        {"foundation_frequency_Hz", r.naturalFrequency() / (2 * M_PI)},
        {"foundation_damping_ratio", r.dampingRatio()},
        {"critical_speed_m_s", r.criticalSpeed()},
        {"dynamic_cutoff_Hz", kDynamicCutoffHz},
    };
    if (force_) {
        const ModalWinklerBeam& b = force_->beam();
        s.numbers.push_back({"modes_per_rail", b.modeCount()});
        s.numbers.push_back({"max_frequency_Hz", b.maxFrequency() / (2 * M_PI)});
        s.numbers.push_back({"beam_start_m", b.start()});
        s.numbers.push_back({"beam_length_m", b.length()});
    }
    s.texts = {
        {"creep", "off"},
        {"contact", "Hertz (" + contact::describeContactConstant(track_.contact) +
                        ") in series with the rail's quasi-static compliance, loss of contact"},
        {"probes", "uz: rail deflection at the probe's x, between the rails by lateral position, at "
                   "every depth (the model has no soil); sigma_zz and az: not modelled (null)"},
    };
    s.origin = track_.origin;
    if (force_) {
        s.contactSeconds = force_->contactSeconds();
        s.trackSeconds = force_->calcForceSeconds() - force_->contactSeconds();
        s.forceEvaluations = force_->calcForceCalls();
    }
    return s;
}

} // namespace trackbed::winkler_beam
