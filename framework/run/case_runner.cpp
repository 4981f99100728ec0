#include "framework/run/case_runner.h"
#include "framework/run/case_output.h"
#include "framework/run/case_summary_json.h"
#include "framework/run/fixed_step_rk3.h"
#include "framework/run/fixed_step_verlet.h"
#include "framework/run/integrator_stability.h"
#include "framework/run/process_model_store.h"
#include "framework/run/safety_ride_recorder.h"
#include "framework/run/safety_standards.h"
#include "framework/run/single_blas_thread.h"
#include "framework/run/stress_state_recorder.h"
#include "framework/run/vtk_field_series.h"

#include "common/fnv1a.h"
#include "common/input_error.h"
#include "common/zero_phase_low_pass.h"
#include "framework/api/field_output.h"
#include "framework/api/output_format.h"
#include "framework/api/track_coupling.h"
#include "framework/api/registry.h"
#include "vehicles/consist.h"
#include "vehicles/static_loads.h"
#include "vehicles/train_model.h"
#include "vehicles/vehicle_description.h"

#include <Simbody.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>

namespace trackbed {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr double kmhToMs = 1.0 / 3.6;
/// Integrator step when the case does not set one (s): docs/coupling.md, "Time step and
/// integrator".
constexpr double kDefaultTimeStep = 2.5e-4;
/// Output samples per block of probe tensors (BatchedProbeTensors): a dense matrix product
/// over 64 columns runs near its full speed, and only 64 samples' tensors wait in memory.
constexpr size_t kTensorBlock = 64;

// Low-pass cut-offs whose acceleration maxima are reported beside the unfiltered ones:
// 100 Hz, the band in which the reduced model was checked under smooth moving loads
// (docs/reduction.md); 50, 20 and 10 Hz show how the maxima split by frequency
// (docs/results-30t.md, "Acceleration with depth"). What a probe's result is verified to is
// its own resolved band (PreparedTrack::resolvedBandHz), reported beside these.
constexpr double kAccelerationLowPassHz[] = {100.0, 50.0, 20.0, 10.0};

// FNV-1a, 64 bit (Fowler–Noll–Vo, IETF draft-eastlake-fnv): a change detector, not security.
std::string fileFingerprint(const std::string& path) {
    return fileFnv1a64Hex(path).value_or("unreadable");
}

/// Every file a vehicle description was read from (it may include shared parts), with its
/// fingerprint: an edit to any of them changes the results.
nlohmann::json vehicleFingerprints(const vehicles::VehicleDescription& v) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& f : v.sourceFiles) out[f] = fileFingerprint(f);
    if (v.sourceFiles.empty()) out[v.file] = fileFingerprint(v.file);
    return out;
}

// ---- maxima -------------------------------------------------------------------------------

std::vector<ProbeResult> emptyResults(const PreparedTrack& track) {
    const std::vector<ProbeSpec>& probes = track.probes;
    std::vector<ProbeResult> out(probes.size());
    for (size_t p = 0; p < probes.size(); ++p) {
        out[p].probe = probes[p];
        if (p < track.resolvedBandHz.size()) out[p].resolvedBandHz = track.resolvedBandHz[p];
        out[p].maxSigmaZZ = -1e300;
        out[p].maxSettlement = -1e300;
    }
    return out;
}

/// A NaN sample (a quantity the coupling does not model at that probe) makes the maximum NaN
/// for good (NaN compares false) and leaves its time at 0.
void updateMaxima(std::vector<ProbeResult>& m, const std::vector<double>& sigma,
                  const std::vector<double>& az, const std::vector<double>& uz, double t) {
    for (size_t p = 0; p < m.size(); ++p) {
        if (std::isnan(sigma[p])) {
            m[p].maxSigmaZZ = sigma[p];
        } else if (sigma[p] > m[p].maxSigmaZZ) {
            m[p].maxSigmaZZ = sigma[p];
            m[p].timeOfMaxSigmaZZ = t;
        }
        if (!az.empty() && std::isnan(az[p])) {
            m[p].maxAz = az[p];
        } else if (!az.empty() && std::abs(az[p]) > m[p].maxAz) {
            m[p].maxAz = std::abs(az[p]);
            m[p].timeOfMaxAz = t;
        }
        if (-uz[p] > m[p].maxSettlement || std::isnan(uz[p])) m[p].maxSettlement = -uz[p];
    }
}

/// Maxima of |az| after each zero-phase low-pass, and after the low-pass at each probe's
/// resolved band; bands too close to the output Nyquist frequency (the filter needs the
/// cut-off well below it: a quarter of the rate) or too short a record are skipped. A
/// resolved band above a quarter of the rate is reported as that quarter: the output cannot
/// show more.
void lowPassMaxima(const Eigen::MatrixXd& azHistory, double outputRateHz,
                   std::vector<ProbeResult>& m) {
    if (azHistory.rows() <= 8) return;
    for (const double cutoff : kAccelerationLowPassHz) {
        if (outputRateHz < 4 * cutoff) continue;
        const Eigen::MatrixXd filtered = lowPassZeroPhase(azHistory, 1.0 / outputRateHz, cutoff);
        for (size_t p = 0; p < m.size(); ++p)
            m[p].maxAzLowPass.emplace_back(
                cutoff, filtered.col(static_cast<Eigen::Index>(p)).cwiseAbs().maxCoeff<Eigen::PropagateNaN>());
    }
    for (size_t p = 0; p < m.size(); ++p) {
        if (!(m[p].resolvedBandHz > 0)) continue;
        m[p].resolvedBandHz = std::min(m[p].resolvedBandHz, outputRateHz / 4);
        const Eigen::MatrixXd column = azHistory.col(static_cast<Eigen::Index>(p));
        m[p].maxAzResolved =
            lowPassZeroPhase(column, 1.0 / outputRateHz, m[p].resolvedBandHz).cwiseAbs().maxCoeff();
    }
}

// ---- the train ----------------------------------------------------------------------------

vehicles::Consist loadCaseConsist(const CaseSpec& spec) {
    if (!spec.consistFile.empty()) return vehicles::loadConsist(spec.consistFile);
    return vehicles::uniformConsist(vehicles::loadVehicle(spec.vehicleFile), spec.cars);
}

/// Where the train starts and how far it runs (track x, m).
struct TrainPlacement {
    double frontX0 = 0.0;  ///< the front wheelset at t = 0
    double travel = 0.0;   ///< distance the front wheelset covers
    double runStart = 0.0; ///< the track the wheels run over: [runStart, runEnd]
    double runEnd = 0.0;
    double zoneStart = 0.0; ///< running safety and ride count here (the track model's range)
    double zoneEnd = 0.0;
};

TrainPlacement placeTrain(const CaseSpec& spec, const PreparedTrack& track, double trainLength) {
    double probeXMax = track.modelStart;
    for (const auto& p : track.probes) probeXMax = std::max(probeXMax, p.x);
    const RunGeometry& g = spec.geometry;
    const double lead =
        spec.irregularity.enabled && !spec.quasiStatic ? g.leadDistanceIrregular : g.leadDistance;
    TrainPlacement out;
    out.frontX0 = track.modelStart - lead;
    const double lastEnd = probeXMax + g.trailDistance; // the last wheelset at the end
    out.travel = lastEnd + trainLength - out.frontX0;
    out.runStart = out.frontX0 - trainLength - 1.0;
    out.runEnd = lastEnd + trainLength + 1.0;
    out.zoneStart = track.modelStart;
    out.zoneEnd = track.modelEnd;
    return out;
}

CoupledTrain coupledTrain(const vehicles::TrainModel& train) {
    CoupledTrain out;
    out.speed = train.speed;
    out.frontAxleX0 = train.frontAxleX0;
    for (const auto& ws : train.wheelsets) {
        CoupledWheelset w;
        w.body = ws.body;
        w.nominalX = ws.nominalX;
        w.wheelRadius = ws.wheelRadius;
        w.contactHalfSpacing = ws.contactHalfSpacing;
        w.contactStation = {ws.leftContactStation, ws.rightContactStation};
        w.staticLoad = {ws.staticLoadLeft, ws.staticLoadRight};
        w.profile = ws.profile;
        out.wheelsets.push_back(w);
    }
    return out;
}

/// Moves every body of the train down by `sink` (m). Every body is mobilized from the moving
/// reference frame with q = 0 the design configuration (vehicles/train_model.h), so a common
/// vertical translation keeps every suspension preload unchanged.
void sinkTrain(const vehicles::TrainModel& train, SimTK::State& state, double sink) {
    const SimTK::Vec3 drop(0, 0, -sink);
    for (const auto& car : train.cars) {
        car.carBody.setQToFitTranslation(state, drop);
        for (const auto& bogie : car.bogies) bogie.setQToFitTranslation(state, drop);
    }
    for (const auto& ws : train.wheelsets)
        ws.body.getParentMobilizedBody().setQToFitTranslation(state, drop);
}

// ---- output -------------------------------------------------------------------------------

void writeHistoryRow(TableSink& csv, double t, const std::vector<double>& sigma,
                     const std::vector<double>& az, const std::vector<double>& uz) {
    std::vector<double> row{t};
    for (size_t p = 0; p < sigma.size(); ++p) {
        row.push_back(sigma[p] / 1e3);
        row.push_back(az.empty() ? 0.0 : az[p]);
        row.push_back(uz[p] * 1e3);
    }
    csv.row(row);
}

/// What the integration or the quasi-static walk produced, beside the probe maxima.
struct RunRecord {
    std::string method;
    CouplingSummary model; ///< taken while the coupling's force element still exists
    double simulated = 0.0;
    long steps = 0;
    double takenStep = 0.0, requestedStep = 0.0; ///< dynamic runs only
    double integrationSeconds = 0.0, probeSeconds = 0.0, outputSeconds = 0.0, fieldSeconds = 0.0;
    std::optional<RunningSafetySummary> safety; ///< dynamic runs only
    std::optional<RideSummary> ride;
};

// ---- the two ways to run a case -----------------------------------------------------------

/// The train's static wheel loads moved along the track in steps of geometry.quasiStaticStep.
RunRecord runQuasiStatic(const CaseSpec& spec, const TrackCoupling& coupling,
                         const vehicles::Consist& consist, const TrainPlacement& place,
                         TableSink& histories, std::vector<ProbeResult>& maxima,
                         const ProgressCallback& progress) {
    const QuasiStaticResponse* response = coupling.quasiStatic();
    if (response == nullptr) {
        throw InputError(InputLocation{"case " + spec.id, 0, "coupling"}, "\"" + spec.coupling + "\"",
                         "a coupling with a quasi-static response for a quasi-static case");
    }
    const std::vector<vehicles::StaticWheel> wheels = vehicles::calcStaticWheels(consist);
    const double speed = spec.speedKmh * kmhToMs;
    const double dx = spec.geometry.quasiStaticStep;
    RunRecord rec;
    rec.method = "quasi-static (static wheel loads moved in " + formatValue(dx) + " m steps)";
    const long positions = static_cast<long>(std::ceil(place.travel / dx));
    std::vector<int> rail;
    std::vector<double> x, load, sigma, uz;
    for (long k = 0; k <= positions; ++k) {
        const double front = place.frontX0 + k * dx;
        rail.clear();
        x.clear();
        load.clear();
        for (const auto& w : wheels) {
            rail.push_back(w.rail);
            x.push_back(front - w.distanceBehindLead);
            load.push_back(w.load);
        }
        response->staticProbeResponse(rail, x, load, sigma, uz);
        const double t = speed > 0 ? (front - place.frontX0) / speed : static_cast<double>(k);
        updateMaxima(maxima, sigma, {}, uz, t);
        writeHistoryRow(histories, t, sigma, {}, uz);
        if (progress && k % 200 == 0) progress(double(k) / positions, t);
    }
    rec.simulated = speed > 0 ? place.travel / speed : 0.0;
    rec.steps = positions + 1;
    rec.model = coupling.summary();
    return rec;
}

/// The integrator for the case's step, the coupling's linear block and the vehicles' friction
/// (its stick-band damping rate, vehicles/friction_wedge_stability.h), or an error naming the
/// key when the requested method is not stable there.
std::unique_ptr<FixedStepIntegrator> chooseIntegrator(const CaseSpec& spec, SimTK::MultibodySystem& system,
                                                      const TrackCoupling& coupling,
                                                      const SimTK::State& state, double dt,
                                                      double frictionDampingRate, std::string& method) {
    std::string why;
    LinearBlockBounds bounds = coupling.linearBlockBounds();
    bounds.maxDampingRate = std::max(bounds.maxDampingRate, frictionDampingRate);
    const bool frictionDecides = frictionDampingRate > coupling.linearBlockBounds().maxDampingRate;
    StepMethod stepMethod;
    try {
        stepMethod = chooseStepMethod(spec.id, spec.integrator, dt, bounds, why);
    } catch (const InputError& e) {
        // The refusal speaks of the track model; say when the rate is the vehicles'.
        if (!frictionDecides || !e.hasParts()) throw;
        throw InputError(e.where(), e.value(),
                         e.expected() + "; that damping rate is the vehicles' friction wedges' "
                                        "stick band (vehicles/friction_wedge_stability.h)");
    }
    if (!why.empty() && frictionDecides) why += "; that damping rate is the vehicles' friction";
    const SecondOrderStates* pairs = coupling.secondOrderStates();
    std::unique_ptr<FixedStepIntegrator> integ;
    if (stepMethod == StepMethod::Rk3 || (pairs == nullptr && spec.integrator == "auto")) {
        integ = std::make_unique<FixedStepRk3>(system, dt);
        method = "coupled dynamics, Runge-Kutta 3 (Kutta) fixed step " + formatValue(dt) + " s";
        if (stepMethod != StepMethod::Rk3) why = "the coupling's states are not position/velocity pairs";
    } else {
        integ = std::make_unique<FixedStepVerlet>(
            system, dt, pairs ? pairs->secondOrderZ(state) : std::vector<SecondOrderZBlock>{});
        method = "coupled dynamics, velocity Verlet fixed step " + formatValue(dt) + " s";
    }
    if (!why.empty()) method += " (" + why + ")";
    return integ;
}

/// The coupled train–track dynamics, integrated by Simbody with a fixed step.
RunRecord runDynamic(const CaseSpec& spec, TrackCoupling& coupling, const vehicles::Consist& consist,
                     const TrainPlacement& place, CaseOutput& output, TableSink& histories,
                     std::vector<ProbeResult>& maxima, const ProgressCallback& progress) {
    const SingleBlasThread blasOnThisThread; // parallel cases, serial BLAS: single_blas_thread.h
    const double speed = spec.speedKmh * kmhToMs;
    if (!(speed > 0)) {
        throw InputError(InputLocation{"case " + spec.id, 0, "speed_kmh"}, formatValue(spec.speedKmh),
                         "a positive speed for a dynamic run");
    }
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    // buildTrain adds gravity (−z, vehicles::kStandardGravity).
    vehicles::TrainOptions options;
    options.speed = speed;
    options.frontAxleX0 = place.frontX0;
    options.standInSupport = false;
    const vehicles::TrainModel train = vehicles::buildTrain(system, matter, forces, consist, options);
    coupling.build(system, forces, coupledTrain(train), place.runStart, place.runEnd);
    system.realizeTopology();
    SimTK::State state = system.getDefaultState();
    sinkTrain(train, state, coupling.initialize(state));

    RunRecord rec;
    const double duration = place.travel / speed;
    const double outDt = 1.0 / spec.outputRateHz;
    rec.requestedStep = spec.timeStep > 0 ? spec.timeStep : kDefaultTimeStep;
    rec.takenStep = stepFittingOutput(rec.requestedStep, outDt);
    std::unique_ptr<FixedStepIntegrator> integ =
        chooseIntegrator(spec, system, coupling, state, rec.takenStep, train.frictionDampingRate, rec.method);
    integ->initialize(state);

    std::unique_ptr<TableSink> wheelLoads = output.openTable(wheelLoadLayout(train.wheelsets.size()));
    SafetyRideRecorder safetyRide(train, spec, place.zoneStart, place.zoneEnd);
    StressStateRecorder stressState;
    // The probe tensors come in blocks where the coupling offers them so (one matrix product
    // per block); the stress-state record takes them in time order either way.
    const BatchedProbeTensors* batched = coupling.batchedProbeTensors();
    std::vector<CouplingSample> waiting; // time and tensors only
    auto recordWaiting = [&] {
        if (waiting.empty()) return;
        batched->completeProbeTensors(waiting);
        for (const CouplingSample& w : waiting) stressState.record(w.time, w);
        waiting.clear();
    };
    if (batched != nullptr) batched->deferProbeTensors(true);
    // Field snapshots every fieldStride-th output sample (docs/fields.md).
    const long fieldStride = fieldOutputStride(spec.fieldOutputHz, spec.outputRateHz);
    const FieldSnapshots* fieldSource = fieldStride > 0 ? coupling.fieldSnapshots() : nullptr;
    if (fieldStride > 0 && fieldSource == nullptr)
        throw InputError(InputLocation{"case " + spec.id, 0, kFieldOutputKey}, formatValue(spec.fieldOutputHz),
                         "0 (none): coupling " + spec.coupling + " reconstructs no fields");
    std::optional<VtkFieldSeries> fieldSeries;
    if (fieldSource) fieldSeries.emplace(output.path(""), fieldSource->fieldGeometry());
    FieldSample fieldSample;
    const long samples = static_cast<long>(std::ceil(duration / outDt));
    CouplingSample sample;
    Eigen::MatrixXd azHistory(samples, static_cast<Eigen::Index>(maxima.size()));
    for (long k = 1; k <= samples; ++k) {
        const double t = std::min(k * outDt, duration);
        const auto tStep = Clock::now();
        integ->stepTo(t);
        rec.integrationSeconds += secondsSince(tStep);
        const auto tProbes = Clock::now();
        const SimTK::State& s = integ->getState();
        coupling.check(s);
        coupling.sample(s, sample);
        updateMaxima(maxima, sample.probeSigmaZZ, sample.probeAz, sample.probeUz, t);
        for (size_t p = 0; p < maxima.size(); ++p) azHistory(k - 1, static_cast<Eigen::Index>(p)) = sample.probeAz[p];
        safetyRide.record(t, s, sample);
        if (batched != nullptr) {
            waiting.emplace_back().time = t;
            if (waiting.size() == kTensorBlock) recordWaiting();
        } else {
            stressState.record(t, sample);
        }
        rec.probeSeconds += secondsSince(tProbes);
        const auto tOutput = Clock::now();
        writeHistoryRow(histories, t, sample.probeSigmaZZ, sample.probeAz, sample.probeUz);
        std::vector<double> wrow{t};
        for (double f : sample.wheelLoads) wrow.push_back(f / 1e3);
        wheelLoads->row(wrow);
        rec.outputSeconds += secondsSince(tOutput);
        if (fieldSeries && k % fieldStride == 0) {
            const auto tFields = Clock::now();
            fieldSource->sampleField(s, fieldSample);
            fieldSample.time = t;
            fieldSeries->write(fieldSample);
            rec.fieldSeconds += secondsSince(tFields);
        }
        if (progress && k % 50 == 0) progress(double(k) / samples, t);
    }
    const auto tLast = Clock::now();
    recordWaiting();
    if (batched != nullptr) batched->deferProbeTensors(false);
    rec.probeSeconds += secondsSince(tLast);
    if (fieldSeries) fieldSeries->finish();
    rec.simulated = duration;
    rec.steps = integ->getNumStepsTaken();
    rec.model = coupling.summary(); // before `system`, which owns the force element, goes
    lowPassMaxima(azHistory, spec.outputRateHz, maxima);
    rec.safety = safetyRide.safety();
    stressState.finish(maxima);
    if (!stressState.empty()) writeRainflowCsv(output.path("rainflow.csv"), stressState, maxima);
    rec.ride = safetyRide.ride();
    wheelLoads->close();
    return rec;
}

CaseSummary makeSummary(const CaseSpec& spec, const PreparedTrack& track,
                        std::vector<ProbeResult> maxima, const RunRecord& rec,
                        const TrainPlacement& place, double wall) {
    const CouplingSummary& model = rec.model;
    CaseSummary s;
    s.id = spec.id;
    s.coupling = spec.coupling;
    s.axleLoadT = spec.axleLoadT;
    s.speedKmh = spec.speedKmh;
    s.cars = spec.cars;
    s.vehicle = spec.vehicleFile;
    s.consist = spec.consistFile;
    s.track = spec.trackFile;
    s.method = rec.method;
    s.trackDamping = spec.modalTrackDamping ? "modal" : "full";
    s.irregularity = spec.irregularity;
    s.tags = spec.tags;
    s.probes = std::move(maxima);
    s.trackModelMethod = model.method;
    s.trackModelNumbers = model.numbers;
    s.trackModelTexts = model.texts;
    if (!track.resolvedBandBasis.empty())
        s.trackModelTexts.emplace_back("resolved_band_basis", track.resolvedBandBasis);
    s.trackModelHash = track.modelHash;
    s.frontAxleX0 = place.frontX0;
    s.simulatedTime = rec.simulated;
    s.steps = rec.steps;
    s.timeStep = rec.takenStep;
    if (rec.takenStep > 0 && rec.takenStep < rec.requestedStep) s.timeStepRequested = rec.requestedStep;
    s.timing.wall = wall;
    if (model.forceEvaluations > 0) {
        s.timing.track = model.trackSeconds;
        s.timing.contact = model.contactSeconds;
        s.timing.probes = rec.probeSeconds;
        s.timing.output = rec.outputSeconds;
        s.timing.fields = rec.fieldSeconds;
        // Integration minus the force element: Simbody's multibody work, the suspension,
        // the integrator itself.
        s.timing.vehicle = rec.integrationSeconds - model.trackSeconds - model.contactSeconds;
        s.timing.forceEvaluations = model.forceEvaluations;
    }
    s.safety = rec.safety;
    s.ride = rec.ride;
    s.version = TRACKBED_VERSION;
    s.inputsJson = caseInputsJson(spec, track.modelHash);
    return s;
}

void checkCaseSpec(const CaseSpec& spec) {
    auto at = [&](const char* key) { return InputLocation{"case " + spec.id, 0, key}; };
    if (spec.coupling.empty())
        throw InputError(at("coupling"), "\"\"", "the name of a registered coupling (trackbed list)");
    if (spec.irregularity.enabled && !(spec.irregularity.satoA > 0))
        throw InputError(at("sato_A"), formatValue(spec.irregularity.satoA),
                         "a positive Sato coefficient (m²·rad/m) when the irregularity is on");
    const RunGeometry& g = spec.geometry;
    if (!(g.quasiStaticStep > 0))
        throw InputError(at("quasi_static_step"), formatValue(g.quasiStaticStep), "a positive step (m)");
    if (!(g.leadDistance >= 0) || !(g.leadDistanceIrregular >= 0) || !(g.trailDistance >= 0))
        throw InputError(at("lead/trail distance"),
                         formatValue(std::min({g.leadDistance, g.leadDistanceIrregular, g.trailDistance})),
                         "non-negative distances (m)");
    checkSafetyRideSettings(spec.safetyRide, spec.id);
    checkOutputFormat(spec.outputFormat, spec.id);
    checkFieldOutput(spec.fieldOutputHz, spec.outputRateHz, spec.id);
}

} // namespace

std::string caseInputsJson(const CaseSpec& spec, const std::string& trackModelHash) {
    nlohmann::json j;
    j["coupling"] = spec.coupling;
    j["vehicle"] = spec.vehicleFile;
    if (!spec.vehicleFile.empty()) {
        try {
            j["vehicle_fnv"] = vehicleFingerprints(vehicles::loadVehicle(spec.vehicleFile));
        } catch (const std::exception&) {
            j["vehicle_fnv"] = fileFingerprint(spec.vehicleFile); // the run itself says why
        }
    }
    if (!spec.consistFile.empty()) {
        j["consist"] = spec.consistFile;
        j["consist_fnv"] = fileFingerprint(spec.consistFile);
        // The consist names vehicle files: their contents define the results as well.
        nlohmann::json cars = nlohmann::json::object();
        try {
            for (const auto& car : vehicles::loadConsist(spec.consistFile).cars)
                cars.update(vehicleFingerprints(*car.vehicle));
        } catch (const std::exception&) {
            cars = "unreadable"; // the run itself reports why
        }
        j["consist_vehicles_fnv"] = cars;
    }
    j["track"] = spec.trackFile;
    j["track_fnv"] = fileFingerprint(spec.trackFile);
    j["track_model_hash"] = trackModelHash;
    j["cars"] = spec.cars;
    j["speed_kmh"] = spec.speedKmh;
    j["irregularity"] = spec.irregularity.enabled ? irregularityParametersJson(spec.irregularity)
                                                  : nlohmann::json("none");
    nlohmann::json probes = nlohmann::json::array();
    for (const auto& p : spec.probes) probes.push_back({p.depth, p.lateral, p.x, p.label});
    j["probes"] = probes;
    j["output_rate_hz"] = spec.outputRateHz;
    j["output_format"] = spec.outputFormat; // the folder's files differ with it
    // Only when asked for: cases finished before fields existed keep their inputs.
    if (spec.fieldOutputHz > 0) j["field_output_hz"] = spec.fieldOutputHz;
    j["time_step_s"] = spec.timeStep;
    j["integrator"] = spec.integrator;
    j["modal_track_damping"] = spec.modalTrackDamping;
    j["quasi_static"] = spec.quasiStatic;
    const RunGeometry& g = spec.geometry;
    j["geometry"] = {{"lead_m", g.leadDistance}, {"lead_irregular_m", g.leadDistanceIrregular},
                     {"trail_m", g.trailDistance}, {"quasi_static_step_m", g.quasiStaticStep}};
    const SafetyRideSettings& sr = spec.safetyRide;
    j["safety_ride"] = {{"standard", sr.standard}, {"limit_Y_over_Q", sr.limitYOverQ},
                        {"limit_wheel_unloading", sr.limitWheelUnloading},
                        {"prudhomme_alpha", sr.prudhommeAlpha}, {"floor_height_m", sr.floorHeight}};
    j["version"] = TRACKBED_VERSION;
    return j.dump();
}

double stepFittingOutput(double requested, double outputInterval) {
    // 1e-9 relative absorbs the rounding of 1/rate; no user step is that close to a divisor.
    const double perOutput = std::ceil(outputInterval / requested * (1 - 1e-9));
    return perOutput * requested <= outputInterval * (1 + 1e-9) ? requested
                                                                : outputInterval / perOutput;
}

CaseResult runCase(const CaseSpec& spec, const RunSettings& settings, Registry& registry,
                   const ProgressCallback& progress) {
    CaseResult result;
    result.spec = spec;
    const auto wallStart = Clock::now();
    try {
        checkCaseSpec(spec);
        CaseOutput output(settings.outDir, spec.id, spec.outputFormat);
        result.folder = output.finalDir();

        // 1. The train.
        const vehicles::Consist consist = loadCaseConsist(spec);

        // 2. The track model (its range decides where the train starts).
        ProcessModelStore ownStore; // used when the host gave none
        std::unique_ptr<TrackCoupling> coupling = registry.makeTrackCoupling(spec.coupling);
        CouplingSetup setup;
        setup.trackFile = spec.trackFile;
        setup.cacheDir = settings.cacheDir;
        setup.models = settings.models ? settings.models : &ownStore;
        setup.irregularity = spec.irregularity;
        setup.probes = spec.probes;
        setup.speed = spec.speedKmh * kmhToMs;
        setup.modalDamping = spec.modalTrackDamping;
        setup.fields = spec.fieldOutputHz > 0;
        const PreparedTrack track = coupling->prepare(setup);

        // 3. Where the train starts and ends.
        const double trainLength = [&] {
            double span = 0.0;
            for (const auto& w : vehicles::calcStaticWheels(consist))
                span = std::max(span, w.distanceBehindLead);
            return span;
        }();
        const TrainPlacement place = placeTrain(spec, track, trainLength);

        // 4. The run: quasi-static walk or coupled dynamics.
        std::vector<ProbeResult> maxima = emptyResults(track);
        std::unique_ptr<TableSink> histories = output.openTable(historyLayout(track.probes));
        const RunRecord rec =
            spec.quasiStatic
                ? runQuasiStatic(spec, *coupling, consist, place, *histories, maxima, progress)
                : runDynamic(spec, *coupling, consist, place, output, *histories, maxima, progress);
        histories->close();

        // 5. The summary.
        result.summary =
            makeSummary(spec, track, std::move(maxima), rec, place, secondsSince(wallStart));
        output.writeText("summary.json", caseSummaryToJson(result.summary).dump(2) + "\n");
        output.commit();
        result.ok = true;
        if (progress) progress(1.0, rec.simulated);
    } catch (const std::exception& e) {
        result.ok = false;
        result.error = e.what();
    }
    return result;
}

} // namespace trackbed
