#include "framework/run/results_folder.h"

#include "common/input_error.h"
#include "framework/run/case_summary_json.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace trackbed {

namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

nlohmann::json readSweepSummary(const fs::path& dir) {
    const fs::path file = dir / "summary.json";
    if (!fs::is_regular_file(file))
        throw InputError(InputLocation{file.string(), 0, ""}, "(missing)",
                         "the sweep summary that `trackbed run` writes after its last case");
    const nlohmann::json j = nlohmann::json::parse(readFile(file), nullptr, false);
    if (j.is_discarded() || !j.is_object())
        throw InputError(InputLocation{file.string(), 0, ""}, "(not a JSON object)",
                         "a sweep summary (docs/results-format.md)");
    if (!j.contains("cases") || !j["cases"].is_array())
        throw InputError(InputLocation{file.string(), 0, "cases"},
                         j.contains("cases") ? j["cases"].dump() : "(missing)", "an array of cases");
    return j;
}

std::string textKey(const nlohmann::json& j, const std::string& key, const std::string& file,
                    size_t index) {
    const std::string where = "cases[" + std::to_string(index) + "]." + key;
    if (!j.contains(key) || !j[key].is_string())
        throw InputError(InputLocation{file, 0, where}, j.contains(key) ? j[key].dump() : "(missing)",
                         "a text");
    return j[key].get<std::string>();
}

void readFinishedCase(const fs::path& dir, ResultsCase& c) {
    const fs::path file = dir / c.id / "summary.json";
    c.summaryFile = file.string();
    if (!fs::is_regular_file(file))
        throw InputError(InputLocation{file.string(), 0, ""}, "(missing)",
                         "the summary of finished case " + c.id + " (listed ok in " +
                             (dir / "summary.json").string() + ")");
    const std::string text = readFile(file);
    try {
        c.summary = caseSummaryFromJson(text, file.string());
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(e.what());
    }
    c.inputs = nlohmann::json::parse(c.summary.inputsJson, nullptr, false);
    if (c.inputs.is_discarded()) c.inputs = nlohmann::json::object();
}

} // namespace

bool ResultsCase::quasiStatic() const {
    return inputs.is_object() && inputs.contains("quasi_static") && inputs["quasi_static"].is_boolean() &&
           inputs["quasi_static"].get<bool>();
}

ResultsFolder readResultsFolder(const std::string& dirText) {
    const fs::path dir(dirText);
    if (!fs::is_directory(dir))
        throw InputError(InputLocation{"command line", 0, "RESULTS_DIR"}, dirText,
                         "an existing folder written by `trackbed run` (holding summary.json)");
    const nlohmann::json sweep = readSweepSummary(dir);
    const std::string sweepFile = (dir / "summary.json").string();
    ResultsFolder out;
    out.dir = dirText;
    out.scenario = sweep.value("scenario", std::string());
    for (size_t i = 0; i < sweep["cases"].size(); ++i) {
        const nlohmann::json& entry = sweep["cases"][i];
        if (!entry.is_object())
            throw InputError(InputLocation{sweepFile, 0, "cases[" + std::to_string(i) + "]"},
                             entry.dump(), "an object");
        ResultsCase c;
        c.id = textKey(entry, "id", sweepFile, i);
        c.status = textKey(entry, "status", sweepFile, i);
        if (c.ok()) readFinishedCase(dir, c);
        else c.error = entry.value("error", std::string());
        out.cases.push_back(std::move(c));
    }
    return out;
}

bool hasDeviatorStress(const CaseSummary& s) {
    if (s.probes.empty()) return false;
    for (const ProbeResult& p : s.probes)
        if (std::isnan(p.maxDeviator)) return false;
    return true;
}

std::vector<ProbeLine> probeLines(const CaseSummary& s, const std::string& file, bool deviator) {
    std::map<double, ProbeLine> byLateral;
    for (const ProbeResult& p : s.probes) {
        const double value = deviator ? p.maxDeviator : p.maxSigmaZZ;
        if (std::isnan(value))
            throw InputError(InputLocation{file, 0, deviator ? "probes.stress_state.max_deviator_kPa"
                                                             : "probes.max_sigma_zz_kPa"},
                             deviator ? "absent" : "null",
                             "a computed stress: the case's coupling (" + s.coupling +
                                 ") does not model " + (deviator ? "the stress tensor" : "soil stress"));
        ProbeLine& line = byLateral[p.probe.lateral];
        line.label = p.probe.label;
        line.lateral = p.probe.lateral;
        line.profile.push_back({p.probe.depth, value});
    }
    std::vector<ProbeLine> lines;
    for (auto& kv : byLateral) {
        auto& prof = kv.second.profile;
        std::sort(prof.begin(), prof.end(),
                  [](const DepthStress& a, const DepthStress& b) { return a.depth < b.depth; });
        for (size_t i = 1; i < prof.size(); ++i)
            if (prof[i].depth == prof[i - 1].depth)
                throw InputError(InputLocation{file, 0, "probes"},
                                 "two probes at depth_m " + formatValue(prof[i].depth) +
                                     ", lateral_m " + formatValue(kv.first),
                                 "one probe per depth and lateral offset (give the probes one x)");
        lines.push_back(kv.second);
    }
    // The centreline first, then by lateral offset.
    std::stable_sort(lines.begin(), lines.end(), [](const ProbeLine& a, const ProbeLine& b) {
        return std::abs(a.lateral) < std::abs(b.lateral);
    });
    return lines;
}

} // namespace trackbed
