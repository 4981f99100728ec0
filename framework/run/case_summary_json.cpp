#include "framework/run/case_summary_json.h"

#include "common/input_error.h"

#include <cmath>
#include <algorithm>
#include <limits>
#include <stdexcept>

namespace trackbed {

double ProbeResult::maxAzBelow(double cutoffHz) const {
    for (const auto& band : maxAzLowPass)
        if (band.first == cutoffHz) return band.second;
    return std::numeric_limits<double>::quiet_NaN();
}

namespace {

/// "max_az_<cut-off>Hz_m_s2": the key of a low-passed acceleration maximum.
std::string lowPassKey(double cutoffHz) { return "max_az_" + formatValue(cutoffHz) + "Hz_m_s2"; }

nlohmann::json irregularityJson(const IrregularitySettings& irr) {
    nlohmann::json j = irr.enabled ? irregularityParametersJson(irr) : nlohmann::json::object();
    j["enabled"] = irr.enabled;
    return j;
}

nlohmann::json probeJson(const ProbeResult& r) {
    nlohmann::json e;
    e["depth_m"] = r.probe.depth;
    e["lateral_m"] = r.probe.lateral;
    e["x_m"] = r.probe.x;
    e["label"] = r.probe.label;
    e["max_sigma_zz_kPa"] = r.maxSigmaZZ / 1e3;
    e["time_of_max_sigma_s"] = r.timeOfMaxSigmaZZ;
    e["max_az_m_s2"] = r.maxAz;
    for (const auto& band : r.maxAzLowPass) e[lowPassKey(band.first)] = band.second;
    e["time_of_max_az_s"] = r.timeOfMaxAz;
    e["max_settlement_mm"] = r.maxSettlement * 1e3;
    if (r.resolvedBandHz > 0) e["resolved_band_Hz"] = r.resolvedBandHz;
    if (!std::isnan(r.maxAzResolved)) e["max_az_resolved_m_s2"] = r.maxAzResolved;
    if (!std::isnan(r.maxDeviator)) {
        nlohmann::json s;
        s["max_sigma_1_kPa"] = r.maxMajorPrincipal / 1e3;
        s["max_deviator_kPa"] = r.maxDeviator / 1e3;
        s["time_of_max_deviator_s"] = r.timeOfMaxDeviator;
        s["max_octahedral_shear_kPa"] = r.maxOctahedralShear / 1e3;
        s["max_strain_zz"] = r.maxStrainZZ;
        s["max_shear_strain"] = r.maxShearStrain;
        s["rainflow_cycles"] = r.rainflowCycles;
        s["rainflow_max_range_kPa"] = r.rainflowMaxRange / 1e3;
        e["stress_state"] = s;
    }
    return e;
}

// ---- running safety and ride (docs/results-format.md, "safety" and "ride") -----------------

/// A number, or null for NaN (an index that could not be evaluated).
nlohmann::json numberOrNull(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

/// `scale` turns the typed value into the file's unit (N → kN: 1e-3).
nlohmann::json extremeJson(const SafetyExtreme& e, double scale) {
    nlohmann::json j;
    j["value"] = numberOrNull(e.value * scale);
    j["limit"] = e.limit * scale;
    // Not judged (no window, or forces the coupling does not model): null, not false.
    j["pass"] = std::isnan(e.value) ? nlohmann::json(nullptr) : nlohmann::json(e.pass);
    j["wheelset"] = e.wheelset;
    if (!e.side.empty()) j["side"] = e.side;
    j["time_s"] = e.time;
    j["x_m"] = e.x;
    return j;
}

nlohmann::json safetyJson(const RunningSafetySummary& s) {
    nlohmann::json j;
    j["standard"] = s.standard;
    j["lateral_forces"] = s.lateralForces;
    j["zone_start_m"] = s.zoneStart;
    j["zone_end_m"] = s.zoneEnd;
    j["low_pass_Hz"] = s.lowPassHz;
    j["window_m"] = s.windowLength;
    j["window_step_m"] = s.windowStep;
    j["prudhomme_alpha"] = s.prudhommeAlpha;
    j["max_Y_over_Q"] = extremeJson(s.maxYOverQ, 1.0);
    j["max_wheel_unloading_ratio"] = extremeJson(s.maxWheelUnloadingRatio, 1.0);
    j["max_sum_Y_kN"] = extremeJson(s.maxSumY, 1e-3);
    j["wheels"] = nlohmann::json::array();
    for (const WheelSafety& w : s.wheels) {
        nlohmann::json e;
        e["wheelset"] = w.wheelset;
        e["side"] = w.side;
        e["static_Q_kN"] = w.staticLoad / 1e3;
        e["mean_Q_kN"] = numberOrNull(w.meanVerticalForce / 1e3);
        e["min_Q_kN"] = numberOrNull(w.minVerticalForce / 1e3);
        e["max_Q_kN"] = numberOrNull(w.maxVerticalForce / 1e3);
        e["max_abs_Y_kN"] = numberOrNull(w.maxAbsLateralForce / 1e3);
        e["mean_Y_kN"] = numberOrNull(w.meanLateralForce / 1e3);
        e["max_Y_over_Q"] = numberOrNull(w.maxYOverQ);
        e["max_wheel_unloading_ratio"] = numberOrNull(w.maxWheelUnloadingRatio);
        j["wheels"].push_back(e);
    }
    j["axles"] = nlohmann::json::array();
    for (const AxleSafety& a : s.axles) {
        nlohmann::json e;
        e["wheelset"] = a.wheelset;
        e["axle_load_kN"] = a.axleLoad / 1e3;
        e["limit_sum_Y_kN"] = a.limitSumY / 1e3;
        e["max_sum_Y_kN"] = numberOrNull(a.maxSumY / 1e3);
        j["axles"].push_back(e);
    }
    return j;
}

nlohmann::json rideJson(const RideSummary& r) {
    nlohmann::json j;
    j["floor_height_m"] = r.floorHeight;
    j["sperling_band_Hz"] = {r.sperlingLowHz, r.sperlingHighHz};
    j["points"] = nlohmann::json::array();
    for (const RidePoint& p : r.points) {
        nlohmann::json e;
        e["car"] = p.car;
        e["bogie"] = p.bogie;
        e["x_m"] = p.x;
        e["z_m"] = p.z;
        e["record_start_s"] = p.recordStart;
        e["record_s"] = p.recordLength;
        e["max_az_m_s2"] = p.maxAbsVertical;
        e["max_ay_m_s2"] = p.maxAbsLateral;
        e["rms_az_m_s2"] = p.rmsVertical;
        e["rms_ay_m_s2"] = p.rmsLateral;
        e["sperling_vertical"] = numberOrNull(p.sperlingVertical);
        e["sperling_lateral"] = numberOrNull(p.sperlingLateral);
        e["cc_z_m_s2"] = numberOrNull(p.comfortVertical);
        e["cc_y_m_s2"] = numberOrNull(p.comfortLateral);
        j["points"].push_back(e);
    }
    return j;
}

// Reading: every access names the key that is missing or mistyped.
struct Reader {
    std::string source;
    const nlohmann::json& at(const nlohmann::json& j, const char* key) const {
        if (!j.is_object() || !j.contains(key))
            throw std::runtime_error(source + ": summary has no \"" + key + "\"");
        return j.at(key);
    }
    double number(const nlohmann::json& j, const char* key) const {
        const auto& v = at(j, key);
        if (!v.is_number()) throw std::runtime_error(source + ": \"" + key + "\" is not a number");
        return v.get<double>();
    }
    /// A probe maximum: null (written for NaN) where the coupling does not model the quantity.
    double maximum(const nlohmann::json& j, const char* key) const {
        return at(j, key).is_null() ? std::numeric_limits<double>::quiet_NaN() : number(j, key);
    }
    std::string text(const nlohmann::json& j, const char* key) const {
        const auto& v = at(j, key);
        if (!v.is_string()) throw std::runtime_error(source + ": \"" + key + "\" is not a string");
        return v.get<std::string>();
    }
};

// The steps of caseSummaryFromJson, in the order of the file's sections.

void readCaseIdentity(const Reader& r, const nlohmann::json& j, CaseSummary& s) {
    s.id = r.text(j, "id");
    s.coupling = j.value("coupling", "");
    s.axleLoadT = r.number(j, "axle_load_t");
    s.speedKmh = r.number(j, "speed_kmh");
    s.cars = static_cast<int>(r.number(j, "cars"));
    s.vehicle = r.text(j, "vehicle");
    s.consist = j.value("consist", "");
    s.track = r.text(j, "track");
    s.method = r.text(j, "method");
    s.trackDamping = r.text(j, "track_damping");
}

IrregularitySettings readIrregularity(const Reader& r, const nlohmann::json& irr) {
    IrregularitySettings out;
    out.enabled = r.at(irr, "enabled").get<bool>();
    if (out.enabled) {
        out.fraClass = static_cast<int>(r.number(irr, "fra_class"));
        out.satoA = r.number(irr, "sato_A");
        out.lambdaMin = r.number(irr, "lambda_min_m");
        out.lambdaMax = r.number(irr, "lambda_max_m");
        out.lambdaSwitch = r.number(irr, "lambda_switch_m");
        out.seed = r.at(irr, "seed").get<std::uint64_t>();
    }
    return out;
}

/// The low-passed acceleration maxima of a probe: every key lowPassKey() writes.
std::vector<std::pair<double, double>> readLowPassMaxima(const nlohmann::json& p) {
    std::vector<std::pair<double, double>> maxima;
    const std::string prefix = "max_az_", suffix = "Hz_m_s2";
    for (auto it = p.begin(); it != p.end(); ++it) {
        const std::string& k = it.key();
        if (k.size() > prefix.size() + suffix.size() && k.compare(0, prefix.size(), prefix) == 0 &&
            k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0) {
            const double cutoff =
                std::stod(k.substr(prefix.size(), k.size() - prefix.size() - suffix.size()));
            maxima.emplace_back(cutoff, it.value().is_null() ? std::numeric_limits<double>::quiet_NaN()
                                                             : it.value().get<double>());
        }
    }
    // JSON objects are read back in key order; the run loop writes the highest cut-off first.
    std::sort(maxima.begin(), maxima.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    return maxima;
}

ProbeResult readProbe(const Reader& r, const nlohmann::json& p) {
    ProbeResult pr;
    pr.probe.depth = r.number(p, "depth_m");
    pr.probe.lateral = r.number(p, "lateral_m");
    pr.probe.x = r.number(p, "x_m");
    pr.probe.label = r.text(p, "label");
    pr.maxSigmaZZ = r.maximum(p, "max_sigma_zz_kPa") * 1e3;
    pr.timeOfMaxSigmaZZ = r.number(p, "time_of_max_sigma_s");
    pr.maxAz = r.maximum(p, "max_az_m_s2");
    pr.timeOfMaxAz = r.number(p, "time_of_max_az_s");
    pr.maxSettlement = r.maximum(p, "max_settlement_mm") / 1e3;
    pr.resolvedBandHz = p.value("resolved_band_Hz", 0.0);
    if (p.contains("max_az_resolved_m_s2")) pr.maxAzResolved = r.maximum(p, "max_az_resolved_m_s2");
    pr.maxAzLowPass = readLowPassMaxima(p);
    if (p.contains("stress_state")) {
        const nlohmann::json& s = p.at("stress_state");
        pr.maxMajorPrincipal = r.number(s, "max_sigma_1_kPa") * 1e3;
        pr.maxDeviator = r.maximum(s, "max_deviator_kPa") * 1e3;
        pr.timeOfMaxDeviator = r.number(s, "time_of_max_deviator_s");
        pr.maxOctahedralShear = r.maximum(s, "max_octahedral_shear_kPa") * 1e3;
        pr.maxStrainZZ = r.number(s, "max_strain_zz");
        pr.maxShearStrain = r.maximum(s, "max_shear_strain");
        pr.rainflowCycles = r.maximum(s, "rainflow_cycles");
        pr.rainflowMaxRange = r.maximum(s, "rainflow_max_range_kPa") * 1e3;
    }
    return pr;
}

void readTrackModel(const nlohmann::json& model, CaseSummary& s) {
    for (auto it = model.begin(); it != model.end(); ++it) {
        if (it.key() == "method") s.trackModelMethod = it.value().get<std::string>();
        else if (it.value().is_number()) s.trackModelNumbers.emplace_back(it.key(), it.value().get<double>());
        else if (it.value().is_string()) s.trackModelTexts.emplace_back(it.key(), it.value().get<std::string>());
    }
}

/// Where the train started, how long and in what steps it ran, and what that cost.
void readRunFigures(const Reader& r, const nlohmann::json& j, CaseSummary& s) {
    s.frontAxleX0 = r.number(j, "front_axle_x0_m");
    s.simulatedTime = r.number(j, "simulated_time_s");
    s.steps = static_cast<long>(r.number(j, "steps"));
    s.timeStep = j.value("time_step_s", 0.0);
    s.timeStepRequested = j.value("time_step_requested_s", 0.0);
    s.timing.wall = j.value("wall_time_s", 0.0);
    if (j.contains("timing")) {
        const auto& t = j["timing"];
        s.timing.vehicle = t.value("vehicle_s", 0.0);
        s.timing.track = t.value("track_s", 0.0);
        s.timing.contact = t.value("contact_s", 0.0);
        s.timing.probes = t.value("probes_s", 0.0);
        s.timing.output = t.value("output_s", 0.0);
        s.timing.fields = t.value("fields_s", 0.0);
        s.timing.forceEvaluations = t.value("force_evaluations", 0L);
    }
}

SafetyExtreme readExtreme(const Reader& r, const nlohmann::json& j, double scale) {
    SafetyExtreme e;
    e.value = r.maximum(j, "value") / scale;
    e.limit = r.number(j, "limit") / scale;
    e.pass = r.at(j, "pass").is_boolean() && r.at(j, "pass").get<bool>();
    e.wheelset = static_cast<int>(r.number(j, "wheelset"));
    e.side = j.value("side", "");
    e.time = r.number(j, "time_s");
    e.x = r.number(j, "x_m");
    return e;
}

RunningSafetySummary readSafety(const Reader& r, const nlohmann::json& j) {
    RunningSafetySummary s;
    s.standard = r.text(j, "standard");
    s.lateralForces = r.text(j, "lateral_forces");
    s.zoneStart = r.number(j, "zone_start_m");
    s.zoneEnd = r.number(j, "zone_end_m");
    s.lowPassHz = r.number(j, "low_pass_Hz");
    s.windowLength = r.number(j, "window_m");
    s.windowStep = r.number(j, "window_step_m");
    s.prudhommeAlpha = r.number(j, "prudhomme_alpha");
    s.maxYOverQ = readExtreme(r, r.at(j, "max_Y_over_Q"), 1.0);
    s.maxWheelUnloadingRatio = readExtreme(r, r.at(j, "max_wheel_unloading_ratio"), 1.0);
    s.maxSumY = readExtreme(r, r.at(j, "max_sum_Y_kN"), 1e-3);
    for (const auto& e : r.at(j, "wheels")) {
        WheelSafety w;
        w.wheelset = static_cast<int>(r.number(e, "wheelset"));
        w.side = r.text(e, "side");
        w.staticLoad = r.number(e, "static_Q_kN") * 1e3;
        w.meanVerticalForce = r.maximum(e, "mean_Q_kN") * 1e3;
        w.minVerticalForce = r.maximum(e, "min_Q_kN") * 1e3;
        w.maxVerticalForce = r.maximum(e, "max_Q_kN") * 1e3;
        w.maxAbsLateralForce = r.maximum(e, "max_abs_Y_kN") * 1e3;
        w.meanLateralForce = r.maximum(e, "mean_Y_kN") * 1e3;
        w.maxYOverQ = r.maximum(e, "max_Y_over_Q");
        w.maxWheelUnloadingRatio = r.maximum(e, "max_wheel_unloading_ratio");
        s.wheels.push_back(w);
    }
    for (const auto& e : r.at(j, "axles")) {
        AxleSafety a;
        a.wheelset = static_cast<int>(r.number(e, "wheelset"));
        a.axleLoad = r.number(e, "axle_load_kN") * 1e3;
        a.limitSumY = r.number(e, "limit_sum_Y_kN") * 1e3;
        a.maxSumY = r.maximum(e, "max_sum_Y_kN") * 1e3;
        s.axles.push_back(a);
    }
    return s;
}

RideSummary readRide(const Reader& r, const nlohmann::json& j) {
    RideSummary out;
    out.floorHeight = r.number(j, "floor_height_m");
    const auto& band = r.at(j, "sperling_band_Hz");
    if (!band.is_array() || band.size() != 2 || !band[0].is_number() || !band[1].is_number())
        throw std::runtime_error(r.source + ": \"sperling_band_Hz\" is not two numbers");
    out.sperlingLowHz = band[0].get<double>();
    out.sperlingHighHz = band[1].get<double>();
    for (const auto& e : r.at(j, "points")) {
        RidePoint p;
        p.car = static_cast<int>(r.number(e, "car"));
        p.bogie = r.text(e, "bogie");
        p.x = r.number(e, "x_m");
        p.z = r.number(e, "z_m");
        p.recordStart = r.number(e, "record_start_s");
        p.recordLength = r.number(e, "record_s");
        p.maxAbsVertical = r.number(e, "max_az_m_s2");
        p.maxAbsLateral = r.number(e, "max_ay_m_s2");
        p.rmsVertical = r.number(e, "rms_az_m_s2");
        p.rmsLateral = r.number(e, "rms_ay_m_s2");
        p.sperlingVertical = r.maximum(e, "sperling_vertical");
        p.sperlingLateral = r.maximum(e, "sperling_lateral");
        p.comfortVertical = r.maximum(e, "cc_z_m_s2");
        p.comfortLateral = r.maximum(e, "cc_y_m_s2");
        out.points.push_back(p);
    }
    return out;
}

} // namespace

nlohmann::json irregularityParametersJson(const IrregularitySettings& irr) {
    nlohmann::json j;
    j["fra_class"] = irr.fraClass;
    j["sato_A"] = irr.satoA;
    j["lambda_min_m"] = irr.lambdaMin;
    j["lambda_max_m"] = irr.lambdaMax;
    j["lambda_switch_m"] = irr.lambdaSwitch;
    j["seed"] = irr.seed;
    return j;
}

nlohmann::json caseSummaryToJson(const CaseSummary& s) {
    nlohmann::json j;
    j["id"] = s.id;
    j["coupling"] = s.coupling;
    j["axle_load_t"] = s.axleLoadT;
    j["speed_kmh"] = s.speedKmh;
    j["cars"] = s.cars;
    j["vehicle"] = s.vehicle;
    if (!s.consist.empty()) j["consist"] = s.consist;
    j["track"] = s.track;
    j["method"] = s.method;
    j["track_damping"] = s.trackDamping;
    j["irregularity"] = irregularityJson(s.irregularity);
    for (const auto& t : s.tags) j["tags"][t.first] = t.second;
    j["probes"] = nlohmann::json::array();
    for (const auto& p : s.probes) j["probes"].push_back(probeJson(p));
    nlohmann::json model;
    model["method"] = s.trackModelMethod;
    for (const auto& kv : s.trackModelNumbers) model[kv.first] = kv.second;
    for (const auto& kv : s.trackModelTexts) model[kv.first] = kv.second;
    j["track_model"] = model;
    j["track_model_hash"] = s.trackModelHash;
    j["front_axle_x0_m"] = s.frontAxleX0;
    j["simulated_time_s"] = s.simulatedTime;
    j["steps"] = s.steps;
    if (s.timeStep > 0) j["time_step_s"] = s.timeStep;
    if (s.timeStepRequested > 0) j["time_step_requested_s"] = s.timeStepRequested;
    j["wall_time_s"] = s.timing.wall;
    if (s.timing.forceEvaluations > 0) {
        nlohmann::json t;
        t["vehicle_s"] = s.timing.vehicle;
        t["track_s"] = s.timing.track;
        t["contact_s"] = s.timing.contact;
        t["track_contact_s"] = s.timing.track + s.timing.contact;
        t["probes_s"] = s.timing.probes;
        t["output_s"] = s.timing.output;
        if (s.timing.fields > 0) t["fields_s"] = s.timing.fields;
        t["force_evaluations"] = s.timing.forceEvaluations;
        j["timing"] = t;
    }
    if (s.safety) j["safety"] = safetyJson(*s.safety);
    if (s.ride) j["ride"] = rideJson(*s.ride);
    j["version"] = s.version;
    j["inputs"] = nlohmann::json::parse(s.inputsJson.empty() ? "{}" : s.inputsJson);
    return j;
}

CaseSummary caseSummaryFromJson(const std::string& text, const std::string& source) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw std::runtime_error(source + ": not a JSON object");
    const Reader r{source};
    CaseSummary s;
    readCaseIdentity(r, j, s);
    s.irregularity = readIrregularity(r, r.at(j, "irregularity"));
    if (j.contains("tags"))
        for (auto it = j["tags"].begin(); it != j["tags"].end(); ++it)
            s.tags.emplace_back(it.key(), it.value().get<std::string>());
    for (const auto& p : r.at(j, "probes")) s.probes.push_back(readProbe(r, p));
    readTrackModel(r.at(j, "track_model"), s);
    s.trackModelHash = r.text(j, "track_model_hash");
    readRunFigures(r, j, s);
    if (j.contains("safety")) s.safety = readSafety(r, j["safety"]);
    if (j.contains("ride")) s.ride = readRide(r, j["ride"]);
    s.version = r.text(j, "version");
    s.inputsJson = r.at(j, "inputs").dump();
    return s;
}

} // namespace trackbed
