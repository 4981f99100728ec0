// Scenario `heavy-haul-study`: the study "Dynamic Characteristics of Railway Subgrade under
// Heavy Haul Train" (see README.md in this folder) — 8-car trains of 23, 25, 27 and 30 t
// axle load at 5–100 km/h over the heavy-haul track, stress and acceleration at the 18 depths
// of the study's Table 3, under the track centreline and under the left rail.
//
// Run:   trackbed run heavy-haul-study                       (the whole study)
//        trackbed run heavy-haul-study --set preset=quick    (30 t at 5, 60, 100 km/h)
//        trackbed run heavy-haul-study --set axle_loads=30 --set speeds=100
//        trackbed run heavy-haul-study --set wagon=my-wagon.urdf --set speeds=100
//        trackbed run heavy-haul-study --set preset=quick --set seeds=1..20   (Monte Carlo)
//        trackbed run heavy-haul-study --set seeds=4 --set seeds_until_ci=0.05 (add seeds until
//        every mean is known to ± 5 %; framework/api/seed_parameters.h)
//        trackbed run heavy-haul-study --set preset=quick --set settlement=traffic.toml
//        (the report adds the settlement over the design life; docs/settlement.md)
//        (axle_loads: those of the wagon-<load>t.urdf files found, wagon_files.h)
//
// 1. parameters() declares what a user may set.
// 2. cases() turns them into one case per (axle load, speed, seed); 5 km/h runs without
//    irregularity and stands for the static response (as in the study).
// 3. report() writes tables, plots and the comparison with the study (study_report.cpp), with
//    two seeds or more the spread over them (seed_spread.cpp), then the framework's sections:
//    running safety, ride, stress state, design-code checks and, with --set settlement=FILE,
//    the settlement over the design life (framework/api/engineering_report.h).
#include "framework/api/data_files.h"
#include "framework/api/engineering_report.h"
#include "framework/api/field_output.h"
#include "framework/api/output_format.h"
#include "framework/api/scenario.h"
#include "framework/api/plugin_api.h"
#include "framework/api/registry.h"
#include "framework/api/seed_parameters.h"
#include "scenarios/heavy-haul-study/study_report.h"
#include "scenarios/heavy-haul-study/wagon_files.h"

#include "common/input_error.h"
#include "contact/irregularity_spectra.h"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace trackbed::heavy_haul_study {

namespace {

// The 18 depths of the study's Table 3, m below the top of the bedding surface layer.
const std::vector<double> kStudyDepths = {0.0, 0.35, 0.7, 1.0, 1.4, 1.8, 2.2, 2.6, 3.0,
                                          3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 7.0, 8.0, 9.0};

std::string numberText(double v);

// preset=quick: the 30 t wagon (the study's heaviest) at three speeds; with `wagon` set, that wagon.
constexpr double kQuickAxleLoad = 30.0;

void requireDistinct(const std::vector<double>& values, const std::string& key) {
    for (size_t i = 0; i < values.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (values[i] == values[j])
                throw InputError(InputLocation{"scenario parameters", 0, key},
                                 numberText(values[i]) + " (twice)", "distinct values");
}

std::string numberText(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

/// The whole of `text` read as a number; false if it is not one (trailing text included).
bool readWholeNumber(const std::string& text, double& value) {
    size_t used = 0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        return false;
    }
    return used != 0 && used == text.size();
}

/// sato_A: "continuous" (contact::satoCoefficientContinuousAt for the case's FRA class and
/// switch wavelength) or a number in [0, 1e-5].
double satoCoefficient(const std::string& text, int fraClass, double lambdaSwitch) {
    if (text == "continuous") return contact::satoCoefficientContinuousAt(fraClass, lambdaSwitch);
    double value = 0.0;
    if (!readWholeNumber(text, value) || !(value >= 0.0 && value <= 1e-5))
        throw InputError(InputLocation{"scenario parameters", 0, "sato_A"}, "\"" + text + "\"",
                         "\"continuous\" or a number in [0, 1e-5] (m²·(rad/m)²)");
    return value;
}

/// A running-safety limit: "standard" (0: the standard's own) or a number in (0, max].
double safetyLimit(const std::string& text, const char* key, double max, const std::string& what) {
    if (text == "standard") return 0.0;
    double value = 0.0;
    if (!readWholeNumber(text, value) || !(value > 0.0 && value <= max))
        throw InputError(InputLocation{"scenario parameters", 0, key}, "\"" + text + "\"",
                         "\"standard\" (the safety_standard's limit) or " + what + " in (0, " +
                             numberText(max) + "]");
    return value;
}

/// "23, 25, 27, 30 t": the axle loads of the wagon files found, for the parameter table.
std::string foundLoadsText() {
    std::string text;
    for (const WagonFile& f : findWagonFiles()) text += (text.empty() ? "" : ", ") + exactNumberText(f.load);
    return text.empty() ? "none" : text + " t";
}

// The steps of HeavyHaulStudy::cases, in order.

/// The values the sweep runs through.
struct SweepValues {
    std::vector<double> loads;  ///< axle loads (t)
    std::vector<double> speeds; ///< km/h, as given (the reference speed may be among them)
    std::vector<std::uint64_t> seeds;
};

SweepValues readSweepValues(const ParameterSet& p) {
    SweepValues sweep;
    sweep.loads = p.numbers("axle_loads");
    sweep.speeds = p.numbers("speeds");
    if (p.string("preset") == "quick") {
        sweep.loads = {kQuickAxleLoad};
        sweep.speeds = {5, 60, 100};
    }
    sweep.seeds = p.seeds(kSeedsKey); // distinct whole numbers, checked by the seed list's syntax
    requireDistinct(sweep.loads, "axle_loads");
    requireDistinct(sweep.speeds, "speeds");
    return sweep;
}

/// The consist file's path, "" for trains of one wagon type; a consist's tables carry one
/// axle load as their label. A consist names its own vehicles: `wagon` is refused with it.
std::string consistFile(const ParameterSet& p, const std::vector<double>& loads) {
    if (!p.string("consist").empty() && !p.string("wagon").empty())
        throw InputError(InputLocation{"scenario parameters", 0, "wagon"}, "\"" + p.string("wagon") + "\"",
                         "either wagon or consist, not both (a consist names its own vehicles)");
    const std::string consist =
        p.string("consist").empty()
            ? ""
            : requireDataFile(DataKind::Consist, p.string("consist"), "scenario parameters", "consist");
    if (!consist.empty() && loads.size() != 1)
        throw InputError(InputLocation{"scenario parameters", 0, "axle_loads"},
                         std::to_string(loads.size()) + " values",
                         "one axle load (the label of a consist's tables) when consist is set");
    return consist;
}

/// The static reference (the study's 5 km/h run) first, then the dynamic speeds.
std::vector<double> caseSpeedsFrom(const std::vector<double>& speeds, double referenceSpeed) {
    std::vector<double> caseSpeeds{referenceSpeed};
    for (double v : speeds) {
        if (v == referenceSpeed) continue;
        if (v < referenceSpeed)
            throw InputError(InputLocation{"scenario parameters", 0, "speeds"}, numberText(v),
                             "speeds above reference_speed (" + numberText(referenceSpeed) +
                                 " km/h, the static reference)");
        caseSpeeds.push_back(v);
    }
    return caseSpeeds;
}

/// Every study depth under the centreline, then every one under the left rail.
std::vector<ProbeSpec> studyProbes() {
    std::vector<ProbeSpec> probes;
    for (double d : kStudyDepths) probes.push_back({d, 0.0, -1.0, "centreline"});
    for (double d : kStudyDepths) probes.push_back({d, 0.75, -1.0, "under left rail"});
    return probes;
}

/// The wagons the sweep runs: one wagon file per axle load (vehicles/wagon-<load>t.urdf, as
/// found by wagon_files.h), or the user's own file (`wagon`) with the load of its rail:vehicle
/// tag; none (an empty path) when a consist is run, whose tables carry `axle_loads` as label.
struct SweepWagon {
    double load = 0.0;   ///< t
    std::string file;    ///< "" with a consist
};

std::vector<SweepWagon> sweepWagons(const ParameterSet& p, const std::vector<double>& loads,
                                    const std::string& consist) {
    const std::string own = p.string("wagon");
    if (own.empty()) {
        std::vector<SweepWagon> out;
        if (!consist.empty()) {
            for (double load : loads) out.push_back({load, ""});
            return out;
        }
        const std::vector<WagonFile> found = findWagonFiles();
        for (double load : loads) out.push_back({load, requireWagonFile(found, load)});
        return out;
    }
    const std::string file = requireDataFile(DataKind::Vehicle, own, "scenario parameters", "wagon");
    const double load = readAxleLoad(file);
    // With wagon the axle load is the file's: axle_loads may only repeat it.
    if (p.isSet("axle_loads") && !(loads.size() == 1 && sameLoad(loads[0], load))) {
        throw InputError(InputLocation{"scenario parameters", 0, "axle_loads"}, p.string("axle_loads"),
                         "no axle_loads when wagon is set (or only the wagon's own): its axle load, " +
                             exactNumberText(load) + " t, is read from its rail:vehicle tag");
    }
    return {{load, file}};
}

/// The files a case runs with: one wagon type (vehicle) or a consist, and the track.
struct CaseFiles {
    std::string vehicle, consist, track;
};

/// One case: the static reference (smooth rails, quasi-static unless asked otherwise) or a
/// dynamic run with the irregularity of `seed`.
CaseSpec makeCase(const ParameterSet& p, const CaseFiles& files, const std::vector<ProbeSpec>& probes,
                  double satoA, double load, double v, std::uint64_t seed, bool reference) {
    CaseSpec c;
    std::ostringstream id;
    id << exactNumberText(load) << "t_" << numberText(v) << "kmh";
    if (!reference) id << "_seed" << seed;
    c.id = id.str();
    c.coupling = p.string("coupling");
    c.vehicleFile = files.vehicle;
    c.consistFile = files.consist;
    c.cars = static_cast<int>(p.integer("cars"));
    c.speedKmh = v;
    c.axleLoadT = load;
    c.trackFile = files.track;
    c.probes = probes;
    c.timeStep = p.number("time_step");
    c.integrator = p.string("integrator");
    c.modalTrackDamping = p.string("track_damping") == "modal";
    c.outputRateHz = p.number("output_rate_hz");
    c.outputFormat = p.string(kOutputFormatKey);
    // Every case asks for the model with field rows, so that one model serves the sweep; the
    // quasi-static reference writes no fields (docs/fields.md).
    c.fieldOutputHz = p.number(kFieldOutputKey);
    c.irregularity.enabled = !reference && p.boolean("irregularity");
    c.irregularity.fraClass = static_cast<int>(p.integer("fra_class"));
    c.irregularity.satoA = satoA;
    c.irregularity.seed = seed;
    c.quasiStatic = reference && p.string("static_method") == "quasi-static";
    c.geometry.leadDistance = p.number("lead_distance");
    c.geometry.leadDistanceIrregular = p.number("lead_distance_irregular");
    c.geometry.trailDistance = p.number("trail_distance");
    c.geometry.quasiStaticStep = p.number("quasi_static_step");
    c.safetyRide.standard = p.string("safety_standard");
    c.safetyRide.limitYOverQ = safetyLimit(p.string("limit_Y_over_Q"), "limit_Y_over_Q", 5.0, "a derailment quotient");
    c.safetyRide.limitWheelUnloading =
        safetyLimit(p.string("limit_wheel_unloading"), "limit_wheel_unloading", 1.0, "a wheel unloading ratio");
    c.safetyRide.prudhommeAlpha = p.number("prudhomme_alpha");
    c.safetyRide.floorHeight = p.number("ride_floor_height");
    c.tags = {{"reference", reference ? "static" : "dynamic"}};
    return c;
}

class HeavyHaulStudy : public Scenario {
public:
    std::string description() const override {
        return "The heavy-haul subgrade study: 23–30 t, 5–100 km/h, stress and acceleration vs depth";
    }

    std::vector<ParameterSpec> parameters() const override {
        using T = ParameterSpec::Type;
        std::vector<ParameterSpec> all = {
            {"preset", T::String, "full", 0, 0, {"full", "quick"},
             "full: the study's sweep; quick: 30 t (or the wagon of `wagon`) at 5, 60, 100 km/h "
             "(minutes on 2 cores)", ""},
            // Any number: the loads a run accepts are those of the wagon files found (wagon_files.h),
            // checked by cases() with the list of them in the message.
            {"axle_loads", T::NumberList, "23,25,27,30", -1e308, 1e308, {},
             "axle loads (t); each selects the wagon file wagon-<load>t.urdf on the vehicle search "
             "path; found: " + foundLoadsText(), "t"},
            {"wagon", T::String, "", 0, 0, {},
             "a wagon file (path, or name on the vehicle search path) instead of axle_loads: one "
             "wagon type, its axle load read from its rail:vehicle tag; not with consist", ""},
            {"speeds", T::NumberList, "5,50,55,60,65,70,75,80,85,90,95,100", 1, 120, {},
             "speeds (km/h) of the dynamic runs; reference_speed among them is the static reference",
             "km/h"},
            {"reference_speed", T::Number, "5", 0.5, 30, {},
             "speed (km/h) of the static reference run (no irregularity), run for every axle load "
             "whether or not `speeds` lists it; the other speeds must be faster", "km/h"},
        };
        // The seeds and the stopping rule over them, as every scenario with seeds declares them.
        for (ParameterSpec& seeds : seedParameters("irregularity seeds (one dynamic case per seed, axle load and speed)"))
            all.push_back(std::move(seeds));
        const std::vector<ParameterSpec> model = {
            {"cars", T::Integer, "8", 1, 20, {}, "cars per train", ""},
            {"consist", T::String, "", 0, 0, {},
             "a consist file (name in vehicles/consists/ or path) for a mixed train, e.g. a "
             "locomotive and wagons; replaces wagon-<load>t × cars; axle_loads must then list "
             "one value, the label of its tables", ""},
            {"track", T::String, "heavy-haul", 0, 0, {}, "track description (name or path)", ""},
            {"coupling", T::String, "track_subgrade", 0, 0, {},
             "the track model the train runs on: a registered coupling (trackbed list); "
             "track_subgrade: the reduced 3D FE model", ""},
            {"irregularity", T::Boolean, "true", 0, 0, {},
             "false: every run on a smooth track (checks and studies of the track alone)", ""},
            {"fra_class", T::Integer, "6", 1, 6, {}, "FRA class of the long-wave irregularity", ""},
            // The study names the Sato spectrum but not its A (published range 4.15e-8 … 5e-7,
            // docs/contact.md). Default: the A that makes the rail-top PSD continuous at the
            // FRA/Sato switch wavelength (contact/irregularity_spectra.h), chosen by that
            // physical criterion and not against the study's results; 1.80e-7 for class 6.
            {"sato_A", T::String, "continuous", 0, 0, {},
             "Sato short-wave coefficient (m²·(rad/m)²), a number in [0, 1e-5], or \"continuous\": "
             "the value that makes the rail-top PSD continuous with the FRA class's at the 1 m switch",
             "m²·(rad/m)²"},
            {"static_method", T::String, "quasi-static", 0, 0, {"quasi-static", "dynamic"},
             "how the static-reference run is computed", ""},
            {"track_damping", T::String, "full", 0, 0, {"full", "modal"},
             "full: reduced damping matrix as projected; modal: its diagonal only (faster)", ""},
            // 2.5e-4 s with velocity Verlet: on the default track (30 t, 100 km/h, 8 cars) the
            // maxima are within 0.1 % (stress) and 1.9 % (acceleration; 0.4 % below 100 Hz) of
            // RK3 at 6.25e-5 s, at a third of RK3's cost at 2.5e-4 s (docs/coupling.md, "Time
            // step and integrator"); the dynamic band ends at 300 Hz, ω·dt = 0.47.
            {"time_step", T::Number, "2.5e-4", 1e-6, 1e-2, {}, "integration step (s)", "s"},
            {"integrator", T::String, "auto", 0, 0, {"auto", "verlet", "rk3"},
             "verlet: velocity Verlet, one evaluation per step; rk3: Kutta's RK3, three; auto: "
             "Verlet where it is stable at the step for the track model, else RK3", ""},
            {"output_rate_hz", T::Number, "2000", 10, 1e5, {}, "probe output rate (Hz)", "Hz"},
            outputFormatParameter(),
            fieldOutputParameter(),
            // Where the run loop places the train (framework/api/case_spec.h RunGeometry); the
            // defaults are the run loop's own.
            {"lead_distance", T::Number, exactNumberText(RunGeometry{}.leadDistance), 0, 1000, {},
             "distance (m) from the front wheelset to the track model at the start, smooth track", "m"},
            // The irregularity fades in from 0.5 m behind the front wheelset's start to 1 m
            // before the track model: below 2 m that is a step, not a fade.
            {"lead_distance_irregular", T::Number, exactNumberText(RunGeometry{}.leadDistanceIrregular), 2,
             1000, {},
             "the same with an irregularity: room for it to fade in over lead - 1.5 m before the "
             "track model", "m"},
            {"trail_distance", T::Number, exactNumberText(RunGeometry{}.trailDistance), 0, 1000, {},
             "distance (m) the last wheelset runs past the farthest probe before the run ends", "m"},
            // Fine against the 0.6 m sleeper bay and the probes' depths; coarser steps can miss
            // the peak between two positions.
            {"quasi_static_step", T::Number, exactNumberText(RunGeometry{}.quasiStaticStep), 1e-3, 1, {},
             "step (m) between train positions of the quasi-static reference", "m"},
            // Running safety and ride of the dynamic cases (docs/safety-and-ride.md).
            {"safety_standard", T::String, SafetyRideSettings{}.standard, 0, 0, {"en14363", "gbt5599"},
             "the standard whose filters, windows and limits judge Y/Q, ΔQ/Q and ΣY", ""},
            {"limit_Y_over_Q", T::String, "standard", 0, 0, {},
             "derailment quotient limit: \"standard\" (en14363 0.8, gbt5599 1.0) or a number in (0, 5]", ""},
            {"limit_wheel_unloading", T::String, "standard", 0, 0, {},
             "wheel unloading ratio limit: \"standard\" (en14363 0.6, gbt5599 0.65) or a number in (0, 1]", ""},
            {"prudhomme_alpha", T::Number, exactNumberText(SafetyRideSettings{}.prudhommeAlpha), 0.1, 2, {},
             "α of the track-shifting limit α (10 kN + P/3): 0.85 for freight wagons", ""},
            // No vehicle file states a floor height; 1.1 m is a typical freight-wagon floor
            // above the rail top, a choice (docs/safety-and-ride.md, "Ride points").
            {"ride_floor_height", T::Number, exactNumberText(SafetyRideSettings{}.floorHeight), 0.1, 5, {},
             "height (m) above the rail top of the car-body floor points the ride is evaluated at", "m"},
        };
        all.insert(all.end(), model.begin(), model.end());
        all.push_back(settlementInputParameter());
        return all;
    }

    std::vector<CaseSpec> cases(const ParameterSet& p) const override {
        const SweepValues sweep = readSweepValues(p);
        CaseFiles files;
        files.track = requireDataFile(DataKind::Track, p.string("track"), "scenario parameters", "track");
        files.consist = consistFile(p, sweep.loads);
        const double referenceSpeed = p.number("reference_speed");
        const std::vector<double> caseSpeeds = caseSpeedsFrom(sweep.speeds, referenceSpeed);
        const double satoA = satoCoefficient(p.string("sato_A"), static_cast<int>(p.integer("fra_class")),
                                             IrregularitySettings{}.lambdaSwitch);
        const std::vector<ProbeSpec> probes = studyProbes();

        std::vector<CaseSpec> out;
        for (const SweepWagon& wagon : sweepWagons(p, sweep.loads, files.consist)) {
            files.vehicle = wagon.file;
            const double load = wagon.load;
            for (double v : caseSpeeds) {
                const bool reference = v == referenceSpeed;
                const std::vector<std::uint64_t> caseSeeds = reference ? std::vector<std::uint64_t>{0} : sweep.seeds;
                for (std::uint64_t seed : caseSeeds)
                    out.push_back(makeCase(p, files, probes, satoA, load, v, seed, reference));
            }
        }
        // A settlement input is checked against these cases now, not after they have run.
        checkSettlementInput(p.string(kSettlementInputKey), out);
        return out;
    }

    void report(const ParameterSet& p, const std::vector<CaseResult>& results,
                const std::string& outDir) const override {
        writeStudyReport(p, results, outDir, kStudyDepths);
    }
};

void registerHeavyHaulStudy(Registry& registry) {
    registry.addScenario<HeavyHaulStudy>(
        "heavy-haul-study", "The heavy-haul subgrade study (23–30 t, 5–100 km/h, 18 depths)");
}

} // namespace
} // namespace trackbed::heavy_haul_study

TRACKBED_REGISTER_PLUGIN("heavy-haul-study", trackbed::heavy_haul_study::registerHeavyHaulStudy)
