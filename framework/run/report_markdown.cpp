#include "framework/run/report_markdown.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace trackbed::report_markdown {

std::string number(double v, int digits) {
    if (!std::isfinite(v)) return "n/a";
    char b[32];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

std::string passText(bool pass) { return pass ? "pass" : "**fail**"; }

bool beyondBand(double cutoffHz, double bandHz) {
    if (!(bandHz > 0.0) || !std::isfinite(bandHz)) return false;
    return cutoffHz > bandHz * (1.0 + 1e-9);
}

double bandNearRailHz(const CaseSummary& summary) {
    const ProbeResult* top = nullptr;
    for (const ProbeResult& p : summary.probes) {
        const bool centre = p.probe.lateral == 0.0;
        const bool topIsCentre = top && top->probe.lateral == 0.0;
        if (!top || (centre && !topIsCentre) || (centre == topIsCentre && p.probe.depth < top->probe.depth))
            top = &p;
    }
    return top ? top->resolvedBandHz : 0.0;
}

std::string loadSpeedText(const CaseSummary& summary) {
    return "(" + number(summary.axleLoadT) + " t, " + number(summary.speedKmh) + " km/h)";
}

std::string Table::text() const {
    std::ostringstream s;
    auto line = [&](const std::vector<std::string>& cells) {
        s << '|';
        for (const std::string& c : cells) s << ' ' << c << " |";
        s << '\n';
    };
    line(header);
    s << '|';
    for (size_t i = 0; i < header.size(); ++i) s << "---|";
    s << '\n';
    for (const auto& r : rows) line(r);
    return s.str();
}

} // namespace trackbed::report_markdown
