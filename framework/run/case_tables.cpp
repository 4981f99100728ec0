#include "framework/run/case_tables.h"

#include "framework/api/result_columns.h"

namespace trackbed {

TableLayout historyLayout(const std::vector<ProbeSpec>& probes) {
    TableLayout t;
    t.name = "histories";
    t.header = {"time_s"};
    TableBlock sigma{"sigma_zz_kPa", "kPa", "vertical stress sigma_zz, compression positive", {}};
    TableBlock az{"az_m_s2", "m/s2", "vertical acceleration, up positive", {}};
    TableBlock uz{"uz_mm", "mm", "vertical displacement, up positive", {}};
    std::vector<double> depth, lateral, x;
    std::vector<std::string> label;
    for (const auto& p : probes) {
        sigma.columns.push_back(t.header.size());
        t.header.push_back(historyColumn(p, ProbeQuantity::SigmaZZ));
        az.columns.push_back(t.header.size());
        t.header.push_back(historyColumn(p, ProbeQuantity::Az));
        uz.columns.push_back(t.header.size());
        t.header.push_back(historyColumn(p, ProbeQuantity::Uz));
        depth.push_back(p.depth);
        lateral.push_back(p.lateral);
        x.push_back(p.x);
        label.push_back(p.label);
    }
    t.blocks = {{"time_s", "s", "time since the start of the run", {0}}, sigma, az, uz};
    t.numberAttributes = {{"probe_depth_m", depth}, {"probe_lateral_m", lateral}, {"probe_x_m", x}};
    t.textAttributes = {{"probe_label", label}};
    return t;
}

TableLayout wheelLoadLayout(size_t wheelsets) {
    TableLayout t;
    t.name = "wheel_loads";
    t.header = {"time_s"};
    TableBlock load{"load_kN", "kN", "vertical wheel-rail contact force, compression positive, 0 off the rail", {}};
    std::vector<long> wheelset;
    std::vector<std::string> side;
    for (size_t i = 0; i < wheelsets; ++i)
        for (int s = 0; s < 2; ++s) {
            load.columns.push_back(t.header.size());
            t.header.push_back(wheelLoadColumn(static_cast<int>(i), s));
            wheelset.push_back(static_cast<long>(i + 1));
            side.push_back(s == 0 ? "left" : "right");
        }
    t.blocks = {{"time_s", "s", "time since the start of the run", {0}}, load};
    t.integerAttributes = {{"wheelset", wheelset}};
    t.textAttributes = {{"side", side}};
    return t;
}

} // namespace trackbed
