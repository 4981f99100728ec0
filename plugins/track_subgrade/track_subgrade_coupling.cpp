#include "plugins/track_subgrade/track_subgrade_coupling.h"

#include "common/input_error.h"
#include "contact/contact_model_spec.h"
#include "contact/hertz_contact.h"
#include "plugins/track_subgrade/creep_damping.h"
#include "plugins/track_subgrade/irregularity_source.h"
#include "plugins/track_subgrade/reduced_model_source.h"
#include "plugins/track_subgrade/section_handover.h"
#include "track/resolved_band.h"
#include "track/track_description.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace trackbed::track_subgrade {

namespace {

/// Every wheelset's profile table has the cost of one contact search per 0.1 mm (a few ms):
/// wheelsets of one radius and contact spacing share theirs.
std::shared_ptr<const contact::ContactGeometryTable>
profileTableFor(const contact::ContactModelSpec& spec, double railLateralPosition,
                const CoupledWheelset& ws,
                std::vector<std::pair<std::array<double, 2>, std::shared_ptr<const contact::ContactGeometryTable>>>& made) {
    const std::array<double, 2> key{ws.wheelRadius, ws.contactHalfSpacing};
    for (const auto& m : made)
        if (m.first == key) return m.second;
    // The wheels' tape circles at the contact stations, the rails at the track
    // description's rail centre lines.
    const contact::WheelRailPlacement p =
        contact::profilePlacement(spec, ws.wheelRadius, ws.contactHalfSpacing, railLateralPosition);
    auto table = std::make_shared<const contact::ContactGeometryTable>(*spec.wheelProfile,
                                                                        *spec.railProfile, p);
    // Hertz needs a convex relative curvature at every contact the wheelset may reach; a
    // conformal pair (a worn hollow tread on a flat crown) is said here, not mid-run.
    for (double y = -p.maxDisplacement; y <= p.maxDisplacement; y += p.step) {
        for (const contact::WheelContactGeometry& g : {table->left(y), table->right(y)}) {
            try {
                (void)contact::calcHertzEllipseShape(g.curvatures, spec.steel(), spec.steel());
            } catch (const NumericalError& e) {
                std::ostringstream msg;
                msg << "contact geometry: " << contact::describeTreadGeometry(spec)
                    << " gives no Hertz ellipse at wheelset displacement " << y * 1e3 << " mm ("
                    << e.what() << ")";
                throw NumericalError(msg.str());
            }
        }
    }
    made.push_back({key, table});
    return table;
}

} // namespace

PreparedTrack TrackSubgradeCoupling::prepare(const CouplingSetup& setup) {
    setup_ = setup;
    // The tables beside the FE model's first: a bad key stops the run before a model is built.
    const track::TrackDescription desc = track::readTrackDescription(setup.trackFile);
    contact_ = contact::readTrackContactModel(setup.trackFile);
    const SectionHandover handover = readSectionHandover(setup.trackFile, desc);
    railLateralPosition_ = desc.rail.lateralPosition;
    ReducedModelOrigin origin;
    std::shared_ptr<const track::ReducedModel> reduced = loadOrBuildReducedModel(
        setup.trackFile, setup.probes, setup.cacheDir, setup.models, &origin, setup.progress,
        setup.fields);
    origin_ = origin.how;
    CoupledTrack ct = prepareCoupledTrack(reduced, desc.fastener.spacing, setup.modalDamping,
                                          setup.models, handover.bays, setup.cacheDir);
    ct.sectionLoaded = loadSection_;
    track_ = std::make_shared<CoupledTrack>(std::move(ct));
    PreparedTrack out;
    out.modelStart = track_->sectionStart;
    out.modelEnd = track_->sectionEnd;
    for (const auto& p : reduced->probes) out.probes.push_back({p.depth, p.lateral, p.x, p.label});
    out.modelHash = reduced->hash;
    // The bands depend on the track description and the probes, both in the model's hash; the
    // mesh they are read from is built once per process, not once per case.
    const track::ResolvedBandRule bandRule;
    auto computeBands = [&] {
        return track::resolvedBands(track::readTrackDescription(setup.trackFile), reduced->probes,
                                    bandRule);
    };
    out.resolvedBandHz =
        setup.models == nullptr
            ? computeBands()
            : *std::static_pointer_cast<const std::vector<double>>(setup.models->getOrMake(
                  "track_subgrade/resolved_bands/" + reduced->hash, [&]() -> std::shared_ptr<const void> {
                      return std::make_shared<const std::vector<double>>(computeBands());
                  }));
    out.resolvedBandBasis = bandRule.describe();
    return out;
}

void TrackSubgradeCoupling::build(SimTK::MultibodySystem&, SimTK::GeneralForceSubsystem& forces,
                                  const CoupledTrain& train, double runStart,
                                  double runEnd) {
    // The irregularity fades in between the front wheelset's start and 1 m before the FE
    // section, so the train starts in equilibrium on a smooth rail (case_runner places the
    // train far enough ahead when the irregularity is on).
    irregularity_ = makeVerticalIrregularity(setup_.irregularity, runStart, runEnd,
                                             train.frontAxleX0 + 0.5, track_->sectionStart - 1.0);
    std::vector<WheelContact> wheels;
    std::vector<WheelsetCreepModel> creep;
    const contact::ContactModelSpec& cs = contact_;
    CreepSettings creepSettings(cs);
    creepSettings.enabled = train.speed >= cs.creepMinSpeed;
    creepOn_ = creepSettings.enabled;
    creepDampingRate_ = 0.0;
    const bool profiles = cs.geometry == contact::TreadGeometry::Profiles;
    std::vector<std::pair<std::array<double, 2>, std::shared_ptr<const contact::ContactGeometryTable>>> tables;
    wheelsets_.clear();
    for (const auto& ws : train.wheelsets) {
        wheelsets_.push_back(ws.body);
        CreepSettings wsSettings = creepSettings;
        if (profiles) wsSettings.profiles = profileTableFor(cs, railLateralPosition_, ws, tables);
        creep.push_back(makeWheelsetCreepModel(wsSettings, ws.wheelRadius, ws.contactHalfSpacing));
        creepDampingRate_ = std::max(
            creepDampingRate_,
            calcCreepDampingRate(calcCreepDampingMatrix(creep.back(), ws.contactStation, ws.staticLoad, train.speed),
                                 ws.body.getBody().getDefaultRigidBodyMassProperties()));
        // The [contact] table's source of G (default: Zhai's fit for a worn LM-type freight
        // tread, docs/reference/contact-tables.md §1.2); a Hertz ellipse takes the curvatures
        // of the centred wheelset.
        const contact::ContactCurvatures centred =
            profiles ? wsSettings.profiles->solve(0.0).curvatures
                     : contact::equivalentConeCurvatures(cs, ws.wheelRadius);
        const double G = contact::contactConstantOf(cs, ws.wheelRadius, centred);
        for (int side = 0; side < 2; ++side) {
            WheelContact w;
            w.body = ws.body;
            w.station = ws.contactStation[side];
            w.rail = side;
            w.contactConstant = G;
            w.staticLoad = ws.staticLoad[side];
            wheels.push_back(w);
        }
    }
    tensors_ = std::make_unique<ProbeTensorBatch>(*track_->reduced, track_->dynamicCount);
    deferTensors_ = false;
    force_ = new TrackSubgradeForce(forces, track_, std::move(wheels), irregularity_,
                                    std::move(creep), train.speed);
    SimTK::Force::Custom(forces, force_); // the subsystem owns the implementation
}

double TrackSubgradeCoupling::initialize(SimTK::State& state) const {
    // Every wheel starts on the equivalent track, statically deflected under its load; the
    // vehicle sinks by that deflection plus the Hertz approach, so the start is an equilibrium.
    const int nw = force_->wheelCount();
    double meanDrop = 0.0;
    for (int j = 0; j < nw; ++j) {
        const WheelContact& w = force_->wheels()[j];
        const double deflection = force_->setStaticEquivalentDeflection(state, j);
        const double approach = w.contactConstant * std::pow(w.staticLoad, 2.0 / 3.0);
        meanDrop += deflection - approach;
    }
    meanDrop /= nw;
    return -meanDrop; // the run loop sinks every body of the train by this much
}

const ContactEvaluation& TrackSubgradeCoupling::evaluationOf(const SimTK::State& state) const {
    // The run loop checks, then samples, the same state: reuse check()'s evaluation.
    if (lastSampleTime_ != state.getTime() || !current_) {
        current_ = &force_->evaluationFor(state, lastSample_);
        lastSampleTime_ = state.getTime();
    }
    return *current_;
}

void TrackSubgradeCoupling::sample(const SimTK::State& state, CouplingSample& out) const {
    const ContactEvaluation& e = evaluationOf(state);
    const auto& rm = *track_->reduced;
    const int nd = track_->dynamicCount;
    const Eigen::VectorXd sigma =
        rm.probeStressZZRows.leftCols(nd) * e.qd + rm.quasiStaticProbeStressZZ * e.railLoads;
    const Eigen::VectorXd uz =
        rm.probeDisplacementZRows.leftCols(nd) * e.qd + rm.quasiStaticProbeDisplacementZ * e.railLoads;
    const Eigen::VectorXd az = rm.probeDisplacementZRows.leftCols(nd) * e.ad;
    out.time = state.getTime();
    const size_t np = rm.probes.size();
    out.probeSigmaZZ.resize(np);
    out.probeUz.resize(np);
    out.probeAz.resize(np);
    for (size_t p = 0; p < np; ++p) {
        out.probeSigmaZZ[p] = -sigma[p]; // compression positive
        out.probeUz[p] = uz[p];
        out.probeAz[p] = az[p];
    }
    // The tensors: now, or with the block they are deferred to (completeProbeTensors).
    out.probeStress.clear();
    out.probeStrain.clear();
    if (tensors_->hasTensors()) {
        tensors_->add(e.qd, e.railLoads);
        if (!deferTensors_) {
            std::vector<CouplingSample> one(1);
            completeProbeTensors(one);
            out.probeStress = std::move(one[0].probeStress);
            out.probeStrain = std::move(one[0].probeStrain);
        }
    }
    out.wheelLoads = e.load;
    std::vector<SimTK::Vec3> forces;
    force_->calcWheelForces(state, e, forces);
    out.wheelLateralForces.resize(forces.size());
    out.wheelVerticalForces.resize(forces.size());
    for (size_t j = 0; j < forces.size(); ++j) {
        out.wheelLateralForces[j] = forces[j][1];
        out.wheelVerticalForces[j] = forces[j][2];
    }
}

void TrackSubgradeCoupling::deferProbeTensors(bool on) const {
    if (!tensors_) throw std::logic_error("TrackSubgradeCoupling::deferProbeTensors before build");
    if (!on && tensors_->pending() > 0)
        throw std::logic_error("TrackSubgradeCoupling::deferProbeTensors(false) with samples waiting");
    deferTensors_ = on;
}

void TrackSubgradeCoupling::completeProbeTensors(std::vector<CouplingSample>& samples) const {
    if (!tensors_) throw std::logic_error("TrackSubgradeCoupling::completeProbeTensors before build");
    if (!tensors_->hasTensors()) {
        for (CouplingSample& s : samples) s.probeStress.clear(), s.probeStrain.clear();
        return;
    }
    if (static_cast<int>(samples.size()) != tensors_->pending())
        throw std::logic_error("TrackSubgradeCoupling::completeProbeTensors: " +
                               std::to_string(samples.size()) + " samples for " +
                               std::to_string(tensors_->pending()) + " taken");
    Eigen::MatrixXd stress, strain;
    tensors_->complete(stress, strain);
    for (size_t k = 0; k < samples.size(); ++k) {
        const auto col = static_cast<Eigen::Index>(k);
        samples[k].probeStress.resize(static_cast<size_t>(stress.rows()));
        samples[k].probeStrain.resize(static_cast<size_t>(strain.rows()));
        for (Eigen::Index i = 0; i < stress.rows(); ++i) {
            samples[k].probeStress[static_cast<size_t>(i)] = -stress(i, col); // compression positive
            samples[k].probeStrain[static_cast<size_t>(i)] = -strain(i, col);
        }
    }
}

std::vector<SecondOrderZBlock> TrackSubgradeCoupling::secondOrderZ(const SimTK::State& state) const {
    if (!force_) throw std::logic_error("TrackSubgradeCoupling::secondOrderZ before build");
    return force_->secondOrderZ(state);
}

void TrackSubgradeCoupling::check(const SimTK::State& state) const {
    const SimTK::Vector& zAll = state.getZ(force_->subsystem());
    assert(zAll.hasContiguousData()); // Simbody's Z is one contiguous block per subsystem
    const double* z = zAll.getContiguousScalarData();
    for (int i = 0; i < zAll.size(); ++i) {
        if (!std::isfinite(z[i])) {
            std::ostringstream msg;
            msg << "track state is not finite at t = " << state.getTime() << " s";
            throw NumericalError(msg.str());
        }
    }
    current_ = &force_->evaluationFor(state, lastSample_);
    lastSampleTime_ = state.getTime();
    const ContactEvaluation& e = *current_;
    std::vector<double>& lostSince = lostContactSince_;
    lostSince.resize(e.load.size(), -1.0);
    for (size_t j = 0; j < e.load.size(); ++j) {
        if (e.load[j] > 0.0) {
            lostSince[j] = -1.0;
        } else if (lostSince[j] < 0.0) {
            lostSince[j] = state.getTime();
        } else if (state.getTime() - lostSince[j] > contact_.maxLossOfContact) {
            std::ostringstream msg;
            msg << "wheel " << j / 2 + 1 << (j % 2 ? " right" : " left") << " lost contact for more than "
                << contact_.maxLossOfContact << " s ([contact] max_loss_of_contact_time) at t = " << state.getTime() << " s, x = " << e.x[j] << " m";
            throw NumericalError(msg.str());
        }
    }
    for (const auto& ws : wheelsets_) {
        const SimTK::Vec3 p = ws.getBodyOriginLocation(state);
        if (std::abs(p[1]) > contact_.derailmentLateral) {
            std::ostringstream msg;
            msg << "a wheelset left the rail head (lateral displacement " << p[1] * 1e3
                << " mm, beyond [contact] derailment_lateral_displacement = "
                << contact_.derailmentLateral * 1e3 << " mm) at t = " << state.getTime() << " s, x = " << p[0] << " m";
            throw NumericalError(msg.str());
        }
    }
}

void TrackSubgradeCoupling::staticProbeResponse(const std::vector<int>& rail,
                                                const std::vector<double>& x,
                                                const std::vector<double>& load,
                                                std::vector<double>& sigmaZZ,
                                                std::vector<double>& uz) const {
    const auto& rm = *track_->reduced;
    const int n = rm.size();
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n), row(n);
    for (size_t j = 0; j < x.size(); ++j) {
        const double s = track_->blendWeight(x[j]);
        if (s <= 0.0) continue; // on the equivalent track: does not load the FE section
        rm.railVerticalRow(rail[j], x[j], row.data());
        g -= (s * load[j]) * row;
    }
    // Static response of every coordinate: q = Λ⁻¹ g (exact statics of the reduced model).
    const Eigen::VectorXd q = g.cwiseQuotient(rm.omegaSquared);
    const Eigen::VectorXd sigma = rm.probeStressZZRows * q;
    const Eigen::VectorXd u = rm.probeDisplacementZRows * q;
    sigmaZZ.resize(sigma.size());
    uz.resize(u.size());
    for (Eigen::Index p = 0; p < sigma.size(); ++p) {
        sigmaZZ[p] = -sigma[p];
        uz[p] = u[p];
    }
}

FieldGeometry TrackSubgradeCoupling::fieldGeometry() const {
    const track::FieldPoints& f = track_->reduced->fieldPoints;
    FieldGeometry g;
    for (const Eigen::Vector3d& p : f.points) g.points.push_back({p.x(), p.y(), p.z()});
    g.quads = f.quads;
    g.quadLayer = f.quadLayer;
    g.layerNames = f.layerNames;
    std::ostringstream d;
    d << "nodes of the centreline and left-rail planes within " << couplingReductionSettings(true).fields.halfLength
      << " m of the section at x = " << f.sectionX << " m, and of that section";
    g.description = d.str();
    return g;
}

void TrackSubgradeCoupling::sampleField(const SimTK::State& state, FieldSample& out) const {
    // As sample()'s probes: rows · q_d + quasi-static part · rail-node loads; the rates from
    // the dynamic coordinates alone, as the probes' az (the quasi-static coordinates carry no
    // inertia).
    const ContactEvaluation& e = evaluationOf(state);
    const auto& rm = *track_->reduced;
    const Eigen::Index nd = track_->dynamicCount;
    Eigen::MatrixXd motion(nd, 3);
    motion << e.qd, e.vd, e.ad;
    const Eigen::MatrixXd u = rm.fieldDisplacementRows.leftCols(nd) * motion;
    const Eigen::VectorXd u0 = u.col(0) + rm.quasiStaticFieldDisplacement * e.railLoads;
    const Eigen::VectorXd s6 = rm.fieldStressRows.leftCols(nd) * e.qd + rm.quasiStaticFieldStress * e.railLoads;
    const Eigen::VectorXd szz = rm.fieldStressZZRows.leftCols(nd) * e.qd + rm.quasiStaticFieldStressZZ * e.railLoads;
    out.time = state.getTime();
    out.displacement.assign(u0.data(), u0.data() + u0.size());
    out.velocity.assign(u.col(1).data(), u.col(1).data() + u.rows());
    out.acceleration.assign(u.col(2).data(), u.col(2).data() + u.rows());
    out.stress.resize(static_cast<size_t>(s6.size()));
    for (Eigen::Index i = 0; i < s6.size(); ++i) out.stress[i] = -s6[i]; // compression positive
    out.sigmaZZ.resize(static_cast<size_t>(szz.size()));
    for (Eigen::Index i = 0; i < szz.size(); ++i) out.sigmaZZ[i] = -szz[i];
}

CouplingSummary TrackSubgradeCoupling::summary() const {
    const auto& rm = *track_->reduced;
    CouplingSummary s;
    s.method = rm.method;
    s.numbers = {
        {"reduced_size", rm.size()},
        {"dynamic_coordinates", rm.dynamicCount},
        {"max_dynamic_frequency_Hz",
         rm.dynamicCount > 0 ? std::sqrt(rm.omegaSquared[rm.dynamicCount - 1]) / (2 * M_PI) : 0.0},
        {"max_frequency_Hz", track_->maxFrequency / (2 * M_PI)},
        {"max_damping_rate_per_s", track_->maxDampingRate},
        {"creep_damping_rate_per_s", creepDampingRate_},
        {"section_start_m", track_->sectionStart},
        {"section_end_m", track_->sectionEnd},
        {"blend_length_m", track_->blendLength},
        {"equivalent_track_oscillators", track_->equivalent.size()},
        {"equivalent_track_quasi_static_compliance_m_N", track_->equivalent.quasiStaticCompliance},
        {"equivalent_track_static_stiffness_N_m", 1.0 / track_->equivalent.staticCompliance()},
        {"equivalent_track_section_static_stiffness_N_m", 1.0 / track_->equivalent.sectionStaticCompliance},
        {"equivalent_track_max_frequency_Hz", track_->equivalent.maxFrequency() / (2 * M_PI)},
        {"equivalent_track_check_low_Hz", track_->equivalent.checkLowHz},
        {"equivalent_track_check_high_Hz", track_->equivalent.checkHighHz},
        {"equivalent_track_max_magnitude_error", track_->equivalent.maxMagnitudeError},
        {"equivalent_track_max_phase_error_deg", track_->equivalent.maxPhaseError * 180.0 / M_PI},
    };
    s.numbers.push_back({"creep_min_speed_kmh", contact_.creepMinSpeed * 3.6});
    s.numbers.push_back({"derailment_lateral_displacement_m", contact_.derailmentLateral});
    s.numbers.push_back({"max_loss_of_contact_s", contact_.maxLossOfContact});
    s.texts = {{"creep", creepOn_ ? "Kalker linear" : "off"},
               {"contact_constant", contact::describeContactConstant(contact_)},
               {"creep_geometry", contact::describeTreadGeometry(contact_)}};
    s.origin = origin_;
    if (force_) {
        s.trackSeconds = force_->trackSeconds();
        s.contactSeconds = force_->calcForceSeconds() - force_->trackSeconds();
        s.forceEvaluations = force_->calcForceCalls();
    }
    return s;
}

} // namespace trackbed::track_subgrade
