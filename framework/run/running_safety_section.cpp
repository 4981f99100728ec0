// The report's running-safety section (engineering_sections.h): the three indices of each
// dynamic case's `safety` (docs/safety-and-ride.md) with their limits, pass or fail, the
// low-pass the forces went through and the resolved band beside it, and the case whose index
// comes closest to (or goes furthest past) its limit.
#include "framework/run/engineering_sections.h"
#include "framework/run/report_markdown.h"

#include <cmath>
#include <set>
#include <sstream>

namespace trackbed {

namespace {

using namespace report_markdown;

/// What each standard's name stands for, with where its criteria are quoted from; the clause
/// numbers of the standards' texts were not checked (docs/reference/running-safety.md §1.4).
std::string standardText(const RunningSafetySummary& s) {
    std::ostringstream t;
    const bool windowed = s.windowLength > 0.0;
    if (s.standard == "en14363")
        t << "`en14363`: EN 14363 / UIC 518, on-track test (docs/reference/running-safety.md §1; ΔQ/Q0 "
             "is the limit of its twisted-track test, applied to the dynamic record as a screening "
             "value, §1.3)";
    else if (s.standard == "gbt5599")
        t << "`gbt5599`: GB/T 5599, the levels the Chinese literature quotes from GB 5599-85 "
             "(docs/reference/running-safety.md §2)";
    else
        t << "`" << s.standard << "`";
    t << ": Q and Y "
      << (s.lowPassHz > 0.0 ? "low-passed at " + number(s.lowPassHz) + " Hz (zero phase)" : "as sampled (no low-pass)")
      << ", " << (windowed ? number(s.windowLength) + " m sliding means every " + number(s.windowStep) + " m of track"
                           : "each output sample alone")
      << "; ΣY against Prud'homme's α (10 kN + P/3), α = " << number(s.prudhommeAlpha)
      << ", P the wheelset's static axle load (§3)";
    return t.str();
}

/// The value of an index (ΣY in kN), marked when the forces' band reaches beyond the case's.
std::string valueCell(const SafetyExtreme& e, double scale, bool beyond) {
    return number(e.value * scale) + (beyond && std::isfinite(e.value) ? kBeyondMark : "");
}

std::string resultCell(const SafetyExtreme& e) { return std::isfinite(e.value) ? passText(e.pass) : "not judged"; }

/// value / limit; NaN when not judged.
double utilisation(const SafetyExtreme& e) { return e.limit > 0.0 ? e.value / e.limit : NAN; }

struct Worst {
    const CaseResult* result = nullptr;
    const SafetyExtreme* extreme = nullptr;
    const char* index = "";
    double utilisation = -1.0;
};

void consider(Worst& w, const CaseResult& r, const SafetyExtreme& e, const char* index) {
    const double u = utilisation(e);
    if (std::isfinite(u) && u > w.utilisation) w = {&r, &e, index, u};
}

std::string whereText(const SafetyExtreme& e) {
    return "wheelset " + std::to_string(e.wheelset) + (e.side.empty() ? "" : " " + e.side) + ", t = " +
           number(e.time) + " s, x = " + number(e.x) + " m";
}

} // namespace

std::string runningSafetySection(const std::vector<CaseResult>& results) {
    std::ostringstream md;
    md << "## Running safety\n\n";
    Table t;
    t.header = {"case",       "axle load (t)", "speed (km/h)", "max Y/Q",        "Y/Q limit",     "Y/Q",
                "max ΔQ/Q0",  "ΔQ/Q0 limit",   "ΔQ/Q0",        "max ΣY (kN)",    "ΣY limit (kN)", "ΣY",
                "low-pass (Hz)", "resolved band (Hz)"};
    Worst worst;
    std::set<std::string> standards, zones, lateral;
    bool anyBeyond = false;
    for (const CaseResult& r : results) {
        if (!r.ok || !r.summary.safety) continue;
        const RunningSafetySummary& s = *r.summary.safety;
        consider(worst, r, s.maxYOverQ, "Y/Q");
        consider(worst, r, s.maxWheelUnloadingRatio, "ΔQ/Q0");
        consider(worst, r, s.maxSumY, "ΣY");
        standards.insert(standardText(s));
        zones.insert(number(s.zoneStart) + "–" + number(s.zoneEnd) + " m");
        lateral.insert(s.lateralForces);
    }
    for (const CaseResult& r : results) {
        if (!r.ok || !r.summary.safety) continue;
        const RunningSafetySummary& s = *r.summary.safety;
        const double band = bandNearRailHz(r.summary);
        const bool beyond = beyondBand(s.lowPassHz > 0.0 ? s.lowPassHz : INFINITY, band);
        anyBeyond = anyBeyond || beyond;
        const bool isWorst = worst.result == &r;
        t.rows.push_back({isWorst ? "**" + r.summary.id + "**" : r.summary.id, number(r.summary.axleLoadT),
                          number(r.summary.speedKmh), valueCell(s.maxYOverQ, 1.0, beyond), number(s.maxYOverQ.limit),
                          resultCell(s.maxYOverQ), valueCell(s.maxWheelUnloadingRatio, 1.0, beyond),
                          number(s.maxWheelUnloadingRatio.limit), resultCell(s.maxWheelUnloadingRatio),
                          valueCell(s.maxSumY, 1e-3, beyond), number(s.maxSumY.limit / 1e3), resultCell(s.maxSumY),
                          s.lowPassHz > 0.0 ? number(s.lowPassHz) : "none", band > 0.0 ? number(band) : ""});
    }
    if (t.rows.empty()) {
        md << "No finished case carries running-safety results (quasi-static cases have none; "
              "docs/safety-and-ride.md).\n\n";
        return md.str();
    }
    md << "Per dynamic case, the largest windowed value over the evaluated zone of each index "
          "(summary.json `safety`; docs/safety-and-ride.md): the derailment quotient Y/Q and the "
          "wheel unloading ratio ΔQ/Q0 of any wheel, and the track-shifting force ΣY of any "
          "wheelset, judged against that wheelset's own limit. Forces of the rail on the wheel; "
          "Y: ";
    for (auto it = lateral.begin(); it != lateral.end(); ++it) md << (it == lateral.begin() ? "" : "; ") << *it;
    md << ". Evaluated zone: track x ";
    for (auto it = zones.begin(); it != zones.end(); ++it) md << (it == zones.begin() ? "" : ", ") << *it;
    md << ". The resolved band is that of the case's shallowest centreline probe, the verified "
          "response nearest the rail.\n\nCriteria:\n\n";
    for (const std::string& s : standards) md << "- " << s << ".\n";
    md << '\n' << t.text() << '\n';
    if (worst.result) {
        const bool force = worst.index == std::string("ΣY");
        const auto shown = [&](double v) { return number(force ? v / 1e3 : v) + (force ? " kN" : ""); };
        md << "Closest to its limit: **" << worst.result->summary.id << "** " << loadSpeedText(worst.result->summary)
           << ", " << worst.index << " " << shown(worst.extreme->value) << " against " << shown(worst.extreme->limit)
           << " (" << number(100.0 * worst.utilisation, 3) << " % of the limit, " << passText(worst.extreme->pass)
           << ") at " << whereText(*worst.extreme) << ".\n\n";
    }
    if (anyBeyond) md << kBeyondNote << "\n\n";
    md << "What Y holds decides what Y/Q and ΣY say (docs/safety-and-ride.md, \"Limits of the evaluation\").\n\n";
    return md.str();
}

} // namespace trackbed
