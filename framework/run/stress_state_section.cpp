// The report's stress-state section (engineering_sections.h): the probes' `stress_state`
// (docs/results-format.md, "Stress state") under the centreline, by depth for the case with the
// largest deviator stress, and at the shallowest centreline probe for every case that has it.
// Stresses in kPa, compression positive, the train-induced part only (no self-weight).
#include "framework/run/engineering_sections.h"
#include "framework/run/report_markdown.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace trackbed {

namespace {

using namespace report_markdown;

/// The centreline probes of a case that carry a stress state, top down.
std::vector<const ProbeResult*> centrelineStates(const CaseSummary& s) {
    std::vector<const ProbeResult*> out;
    for (const ProbeResult& p : s.probes)
        if (p.probe.lateral == 0.0 && std::isfinite(p.maxDeviator)) out.push_back(&p);
    std::stable_sort(out.begin(), out.end(),
                     [](const ProbeResult* a, const ProbeResult* b) { return a->probe.depth < b->probe.depth; });
    return out;
}

double largestDeviator(const std::vector<const ProbeResult*>& probes) {
    double m = -INFINITY;
    for (const ProbeResult* p : probes) m = std::max(m, p->maxDeviator);
    return m;
}

/// σ1, σ1 − σ3, τ_oct (kPa), ε_zz (10⁻⁶), rainflow range (kPa) and cycles of one probe.
std::vector<std::string> stateCells(const ProbeResult& p) {
    return {number(p.maxMajorPrincipal / 1e3), number(p.maxDeviator / 1e3), number(p.maxOctahedralShear / 1e3),
            number(p.maxStrainZZ * 1e6), number(p.rainflowMaxRange / 1e3), number(p.rainflowCycles)};
}

const std::vector<std::string> kStateHeader = {"max σ1 (kPa)", "max σ1 − σ3 (kPa)", "max τ_oct (kPa)",
                                               "max ε_zz (10⁻⁶)", "rainflow max range (kPa)", "rainflow cycles"};

} // namespace

std::string stressStateSection(const std::vector<CaseResult>& results) {
    std::ostringstream md;
    md << "## Stress state at the probes\n\n";
    const CaseResult* worst = nullptr;
    double worstDeviator = -INFINITY;
    Table surface;
    surface.header = {"case", "axle load (t)", "speed (km/h)", "depth (m)"};
    surface.header.insert(surface.header.end(), kStateHeader.begin(), kStateHeader.end());
    for (const CaseResult& r : results) {
        if (!r.ok) continue;
        const std::vector<const ProbeResult*> probes = centrelineStates(r.summary);
        if (probes.empty()) continue;
        std::vector<std::string> row{r.summary.id, number(r.summary.axleLoadT), number(r.summary.speedKmh),
                                     number(probes.front()->probe.depth, 3)};
        const std::vector<std::string> cells = stateCells(*probes.front());
        row.insert(row.end(), cells.begin(), cells.end());
        surface.rows.push_back(row);
        if (largestDeviator(probes) > worstDeviator) {
            worstDeviator = largestDeviator(probes);
            worst = &r;
        }
    }
    if (!worst) {
        md << "No finished case carries the stress state under the centreline (it needs a dynamic "
              "case on a coupling that recovers the stress and strain tensors at its probes).\n\n";
        return md.str();
    }
    Table byDepth;
    byDepth.header = {"depth (m)"};
    byDepth.header.insert(byDepth.header.end(), kStateHeader.begin(), kStateHeader.end());
    for (const ProbeResult* p : centrelineStates(worst->summary)) {
        std::vector<std::string> row{number(p->probe.depth, 3)};
        const std::vector<std::string> cells = stateCells(*p);
        row.insert(row.end(), cells.begin(), cells.end());
        byDepth.rows.push_back(row);
    }
    md << "The train-induced stress tensor at each probe (no self-weight; compression positive; "
          "summary.json `probes[].stress_state`): the largest major principal stress σ1, deviator "
          "σ1 − σ3, octahedral shear stress τ_oct and vertical compressive strain ε_zz, and the "
          "rainflow count of the tensor's σzz (ASTM E1049-85; ranges below 5 % of the largest left "
          "out of the count; every cycle: the case's rainflow.csv). Like σzz these are unfiltered "
          "maxima, dominated by the quasi-static response.\n\n"
       << "### Under the centreline by depth: " << worst->summary.id << " " << loadSpeedText(worst->summary)
       << ", the case with the largest σ1 − σ3\n\n"
       << byDepth.text() << "\n### At the shallowest centreline probe, every case with a stress state\n\n"
       << surface.text() << '\n';
    return md.str();
}

} // namespace trackbed
