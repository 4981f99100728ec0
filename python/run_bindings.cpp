// run_scenario and run_case: a sweep through runSweep (framework/run/sweep_runner.h), the entry
// point `trackbed run` calls, so the case folders, the reuse of finished cases and summary.json
// are the command's. A single case runs as the one case of a scenario made for it.
#include "bindings.h"

#include "common/input_error.h"
#include "common/writable_folder.h"
#include "framework/api/field_output.h"
#include "framework/api/output_format.h"
#include "framework/plugin/plugin_host.h"
#include "framework/run/sweep_runner.h"

#include <pybind11/stl.h>

#include <map>
#include <set>
#include <stdexcept>

namespace py = pybind11;

namespace trackbed::python {

namespace {

/// The scenario of one case given as a dict (run_case); no parameters, no report.
class SingleCase : public Scenario {
public:
    explicit SingleCase(CaseSpec spec) : spec_(std::move(spec)) {}
    std::string description() const override { return "one case given as a dict"; }
    std::vector<ParameterSpec> parameters() const override { return {}; }
    std::vector<CaseSpec> cases(const ParameterSet&) const override { return {spec_}; }
    void report(const ParameterSet&, const std::vector<CaseResult>&, const std::string&) const override {}

private:
    CaseSpec spec_;
};

SweepOptions sweepOptions(const std::string& name, const std::string& out, const std::string& cache, int jobs,
                          bool quiet) {
    if (jobs < 0 || jobs > 256)
        throw InputError(InputLocation{"python", 0, "jobs"}, std::to_string(jobs), "a count in [0, 256]");
    SweepOptions options;
    options.scenarioName = name;
    options.jobs = jobs;
    options.quiet = quiet;
    options.run.outDir = out;
    options.run.cacheDir = cache.empty() ? out + "/cache" : cache;
    prepareWritableFolder("out", options.run.outDir, FolderCreation::Later, "python");
    prepareWritableFolder("cache", options.run.cacheDir, FolderCreation::Later, "python");
    return options;
}

int runScenario(const std::string& name, const std::map<std::string, std::string>& values, const std::string& out,
                const std::string& cache, int jobs, bool quiet) {
    const SweepOptions options = sweepOptions(name, out, cache, jobs, quiet);
    PluginHost& host = PluginHost::instance();
    host.loadAll();
    std::unique_ptr<Scenario> scenario = host.registry().makeScenario(name);
    ParameterSet params(scenario->parameters());
    for (const auto& kv : values) params.set(kv.first, kv.second, "python parameters");
    return runSweep(*scenario, params, options, host.registry());
}

// ---- a case from a dict ------------------------------------------------------------------

/// Reads the keys of a dict once each; the keys left over are errors.
class CaseDict {
public:
    explicit CaseDict(const py::dict& d) {
        for (const auto& kv : d) items_[py::str(kv.first)] = py::reinterpret_borrow<py::object>(kv.second);
    }
    template <typename T>
    void read(const char* key, T& into) {
        auto it = items_.find(key);
        if (it == items_.end()) return;
        try {
            into = it->second.cast<T>();
        } catch (const py::cast_error&) {
            throw InputError(InputLocation{"case", 0, key}, py::str(py::repr(it->second)), kindOf(into));
        }
        items_.erase(it);
    }
    py::object take(const char* key) {
        auto it = items_.find(key);
        if (it == items_.end()) return py::none();
        py::object o = it->second;
        items_.erase(it);
        return o;
    }
    void finish(const std::string& known) const {
        if (!items_.empty())
            throw InputError(InputLocation{"case", 0, items_.begin()->first}, "(unknown key)", "one of " + known);
    }

private:
    static std::string kindOf(const std::string&) { return "a string"; }
    static std::string kindOf(double) { return "a number"; }
    static std::string kindOf(int) { return "an integer"; }
    static std::string kindOf(bool) { return "true or false"; }
    static std::string kindOf(std::uint64_t) { return "a non-negative integer"; }
    std::map<std::string, py::object> items_;
};

const char* const kCaseKeys =
    "id, coupling, vehicle, cars, consist, speed_kmh, axle_load_t, track, probes, output_rate_hz, "
    "output_format, field_output_hz, time_step_s, integrator, modal_track_damping, quasi_static, irregularity, "
    "lead_distance_m, lead_distance_irregular_m, trail_distance_m, quasi_static_step_m";

ProbeSpec probeFrom(const py::handle& item) {
    if (!py::isinstance<py::dict>(item))
        throw InputError(InputLocation{"case", 0, "probes"}, py::str(py::repr(item)),
                         "a list of dicts with depth_m, lateral_m, x_m, label");
    CaseDict d(py::reinterpret_borrow<py::dict>(item));
    ProbeSpec p;
    d.read("depth_m", p.depth);
    d.read("lateral_m", p.lateral);
    d.read("x_m", p.x);
    d.read("label", p.label);
    d.finish("depth_m, lateral_m, x_m (negative: the model's mid-length), label");
    return p;
}

IrregularitySettings irregularityFrom(const py::object& o) {
    IrregularitySettings s;
    if (o.is_none()) return s;
    if (!py::isinstance<py::dict>(o))
        throw InputError(InputLocation{"case", 0, "irregularity"}, py::str(py::repr(o)), "a dict");
    CaseDict d(py::reinterpret_borrow<py::dict>(o));
    s.enabled = true;
    d.read("enabled", s.enabled);
    d.read("fra_class", s.fraClass);
    d.read("sato_A", s.satoA);
    d.read("lambda_min_m", s.lambdaMin);
    d.read("lambda_max_m", s.lambdaMax);
    d.read("lambda_switch_m", s.lambdaSwitch);
    d.read("seed", s.seed);
    d.finish("enabled, fra_class, sato_A, lambda_min_m, lambda_max_m, lambda_switch_m, seed");
    return s;
}

/// The dict's keys are CaseSpec's fields under the names the case summary uses for them.
CaseSpec caseFrom(const py::dict& dict) {
    CaseDict d(dict);
    CaseSpec c;
    c.coupling = "track_subgrade";
    d.read("id", c.id);
    d.read("coupling", c.coupling);
    d.read("vehicle", c.vehicleFile);
    d.read("cars", c.cars);
    d.read("consist", c.consistFile);
    d.read("speed_kmh", c.speedKmh);
    d.read("axle_load_t", c.axleLoadT);
    d.read("track", c.trackFile);
    const py::object probes = d.take("probes");
    if (!probes.is_none())
        for (const auto& item : probes) c.probes.push_back(probeFrom(item));
    d.read("output_rate_hz", c.outputRateHz);
    d.read("output_format", c.outputFormat);
    d.read("field_output_hz", c.fieldOutputHz);
    d.read("time_step_s", c.timeStep);
    d.read("integrator", c.integrator);
    d.read("modal_track_damping", c.modalTrackDamping);
    d.read("quasi_static", c.quasiStatic);
    c.irregularity = irregularityFrom(d.take("irregularity"));
    d.read("lead_distance_m", c.geometry.leadDistance);
    d.read("lead_distance_irregular_m", c.geometry.leadDistanceIrregular);
    d.read("trail_distance_m", c.geometry.trailDistance);
    d.read("quasi_static_step_m", c.geometry.quasiStaticStep);
    d.finish(kCaseKeys);
    if (c.id.empty()) throw InputError(InputLocation{"case", 0, "id"}, "(not given)", "a file-name safe case id");
    if (c.probes.empty())
        throw InputError(InputLocation{"case", 0, "probes"}, "(none)", "at least one probe");
    checkOutputFormat(c.outputFormat, c.id);
    checkFieldOutput(c.fieldOutputHz, c.outputRateHz, c.id);
    return c;
}

int runCase(const py::dict& dict, const std::string& out, const std::string& cache, bool quiet) {
    SingleCase scenario(caseFrom(dict));
    const SweepOptions options = sweepOptions("python case", out, cache, 1, quiet);
    py::gil_scoped_release release;
    PluginHost& host = PluginHost::instance();
    host.loadAll();
    return runSweep(scenario, ParameterSet{}, options, host.registry());
}

} // namespace

void bindRun(py::module_& m) {
    m.def(
        "run_scenario",
        [](const std::string& name, const std::map<std::string, std::string>& params, const std::string& out,
           const std::string& cache, int jobs, bool quiet) {
            py::gil_scoped_release release;
            return runScenario(name, params, out, cache, jobs, quiet);
        },
        py::arg("name"), py::arg("params"), py::arg("out"), py::arg("cache") = "", py::arg("jobs") = 1,
        py::arg("quiet") = true,
        "Runs scenario NAME with PARAMS (key -> text, as --set) into OUT; returns the failed cases' count.");
    m.def("run_case", &runCase, py::arg("case"), py::arg("out"), py::arg("cache") = "", py::arg("quiet") = true,
          "Runs one case given as a dict into OUT/<id>; returns the failed cases' count (0 or 1).");
}

} // namespace trackbed::python
