// The plain-text and Markdown renderings of `trackbed check`'s result (code_checks.h). The
// numbers are those of the JSON, rounded for reading; the JSON keeps them in full.
#include "framework/run/code_checks.h"
#include "framework/run/report_markdown.h"

#include <cstdarg>
#include <cstdio>
#include <sstream>

namespace trackbed {

namespace {

std::string fmt(const char* f, ...) {
    char buf[512];
    va_list ap;
    va_start(ap, f);
    std::vsnprintf(buf, sizeof buf, f, ap);
    va_end(ap);
    return buf;
}

std::string str(const nlohmann::json& j) { return j.get<std::string>(); }
double num(const nlohmann::json& j) { return j.get<double>(); }
std::string passText(const nlohmann::json& pass) {
    return pass.is_null() ? "undecided" : (pass.get<bool>() ? "pass" : "fail");
}
std::string numOr(const nlohmann::json& j, const char* f, const char* none = "-") {
    return j.is_null() ? none : fmt(f, num(j));
}
bool has(const nlohmann::json& r, const char* code) {
    for (const auto& c : r["codes"])
        if (c == code) return true;
    return false;
}

/// A table: header and rows of cells, written as aligned text or as Markdown.
struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    std::string text() const {
        std::vector<size_t> w(header.size());
        for (size_t i = 0; i < header.size(); ++i) w[i] = header[i].size();
        for (const auto& r : rows)
            for (size_t i = 0; i < r.size(); ++i) w[i] = std::max(w[i], r[i].size());
        std::ostringstream s;
        auto line = [&](const std::vector<std::string>& cells) {
            for (size_t i = 0; i < cells.size(); ++i)
                s << (i ? "  " : "") << cells[i]
                  << std::string(i + 1 < cells.size() ? w[i] - cells[i].size() : 0, ' ');
            s << '\n';
        };
        line(header);
        for (const auto& r : rows) line(r);
        return s.str();
    }
    std::string markdown() const { return report_markdown::Table{header, rows}.text(); }
};

/// One section: a title line, lines of text under it, and tables.
struct Section {
    std::string title;
    std::vector<std::string> notes;
    std::vector<std::pair<std::string, Table>> tables; ///< caption (may be empty), table
};

Section designStressSection(const nlohmann::json& r) {
    Section s{"Design dynamic stress at the formation surface, centreline (TB 10001 form): sigma_d = 0.26 P (1 + " +
                  fmt("%.4g", num(r["alpha_per_kmh"])) + " v)", {}, {}};
    Table t{{"case", "load t", "km/h", "P kN", "design kPa", "computed kPa", "computed/design"}, {}};
    for (const auto& c : r["cases"]) {
        if (c["status"] != "ok") continue;
        const auto& d = c["design_stress"];
        t.rows.push_back({str(c["id"]), fmt("%.4g", num(c["axle_load_t"])), fmt("%.4g", num(c["speed_kmh"])),
                          fmt("%.2f", num(d["static_axle_load_kN"])), fmt("%.2f", num(d["design_sigma_d_kPa"])),
                          fmt("%.2f", num(d["computed_max_sigma_zz_kPa"])),
                          fmt("%.3f", num(d["ratio_computed_to_design"]))});
    }
    s.tables.push_back({"", t});
    return s;
}

Section bedDepthSection(const nlohmann::json& r) {
    Section s{"Subgrade-bed depth: where max sigma_zz falls to k x self-weight stress (" + str(r["self_weight"]) + ")",
              {}, {}};
    Table t{{"case", "line", "k", "depth m", "bed m", "margin m", "result"}, {}};
    for (const auto& c : r["cases"]) {
        if (c["status"] != "ok") continue;
        for (const auto& line : c["lines"])
            for (const auto& k : line["bed_depth"]) {
                const bool below = k["below_deepest_probe"].get<bool>();
                t.rows.push_back({str(c["id"]), str(line["label"]), fmt("%.2g", num(k["ratio"])),
                                  below ? fmt("> %.2f", num(line["deepest_probe_m"])) : fmt("%.3f", num(k["depth_m"])),
                                  fmt("%.2f", num(c["subgrade_bed_thickness_m"])),
                                  below ? "-" : fmt("%+.3f", num(k["margin_m"])),
                                  passText(k["pass"]) + (below ? ": below the deepest probe" : "")});
            }
    }
    s.tables.push_back({"", t});
    return s;
}

Section aremaSection(const nlohmann::json& r) {
    const auto& a = r["arema"];
    Section s{"AREMA: Talbot's pressure on the formation and the computed maximum against the allowable " +
                  fmt("%.4g psi = %.1f kPa", num(a["allowable_psi"]), num(a["allowable_kPa"])),
              {"p_a = 2 DF P (1 + theta) / (L b), theta = " + str(a["impact_factor"]) + ", DF = " +
                   fmt("%.3g", num(a["distribution_factor"])) + "; Talbot " + str(a["talbot"])},
              {}};
    Table t{{"case", "P kN", "theta", "p_a kPa", "h m", "Talbot kPa", "margin kPa", "result", "computed kPa",
             "margin kPa", "result", "Talbot/computed"},
            {}};
    for (const auto& c : r["cases"]) {
        if (c["status"] != "ok") continue;
        const auto& x = c["arema"];
        t.rows.push_back({str(c["id"]), fmt("%.2f", num(x["static_wheel_load_kN"])), fmt("%.3f", num(x["impact_factor"])),
                          fmt("%.1f", num(x["sleeper_ballast_pressure_kPa"])),
                          fmt("%.3g", num(x["ballast_depth_below_sleeper_m"])),
                          fmt("%.1f", num(x["talbot"]["pressure_kPa"])), fmt("%+.1f", num(x["talbot"]["margin_kPa"])),
                          passText(x["talbot"]["pass"]), fmt("%.1f", num(x["computed"]["pressure_kPa"])) + " (" +
                                                             str(x["computed"]["line"]) + ")",
                          fmt("%+.1f", num(x["computed"]["margin_kPa"])), passText(x["computed"]["pass"]),
                          fmt("%.2f", num(x["talbot_to_computed"]))});
    }
    s.tables.push_back({"", t});
    return s;
}

Section eisenmannSection(const nlohmann::json& r) {
    const auto& e = r["eisenmann"];
    Section s{"Eisenmann's dynamic factor phi = 1 + t s eta against the computed dynamic stress coefficient at the formation",
              {"track condition " + str(e["track_condition"]) + fmt(" (s = %.2g)", num(e["track_condition_factor"])) +
               ", confidence " + str(e["confidence_percent"]) + fmt(" %% (t = %.0f)", num(e["t"])) +
               "; coefficient = max sigma_zz at depth 0 / that of the quasi-static case of the same axle load"},
              {}};
    Table t{{"case", "km/h", "eta", "phi", "line", "static kPa", "dynamic kPa", "coefficient", "margin", "result"}, {}};
    for (const auto& c : r["cases"]) {
        if (c["status"] != "ok") continue;
        const auto& x = c["eisenmann"];
        const std::vector<std::string> head{str(c["id"]), fmt("%.4g", num(c["speed_kmh"])),
                                            numOr(x["speed_factor"], "%.4f"), numOr(x["dynamic_factor"], "%.4f")};
        if (x["is_static_reference"].get<bool>()) {
            t.rows.push_back(head);
            t.rows.back().insert(t.rows.back().end(), {"-", "-", "-", "-", "-", "the static reference"});
            continue;
        }
        for (const auto& l : x["lines"]) {
            std::vector<std::string> row = head;
            const bool none = l["coefficient"].is_null();
            row.insert(row.end(), {str(l["label"]), none ? "-" : fmt("%.2f", num(l["static_sigma_zz_kPa"])),
                                   none ? "-" : fmt("%.2f", num(l["dynamic_sigma_zz_kPa"])), numOr(l["coefficient"], "%.4f"),
                                   numOr(l["margin"], "%+.4f"),
                                   none ? "undecided: no static reference" : passText(l["pass"])});
            t.rows.push_back(row);
        }
    }
    s.tables.push_back({"", t});
    return s;
}

Section settlementSection(const nlohmann::json& st) {
    Section s{"Settlement over the design life (" + str(st["model"]) + ")", {}, {}};
    s.notes.push_back("input " + str(st["file"]) + ": " + fmt("%.4g MGT per year x %.4g years", num(st["mgt_per_year"]),
                                                               num(st["years"])) + "; " + str(st["cycles"]));
    for (const auto& m : st["mix"]) {
        std::string ids;
        for (const auto& id : m["cases"]) ids += (ids.empty() ? "" : ", ") + str(id);
        s.notes.push_back(fmt("traffic %.4g t at %.4g km/h, share %.4g: N = %.4g axle passes (cases %s; per depth the largest sigma_d of them)",
                              num(m["axle_load_t"]), num(m["speed_kmh"]), num(m["share"]), num(m["axle_passes"]),
                              ids.c_str()));
    }
    for (const auto& l : st["layers"])
        s.notes.push_back(l["soil"].is_null()
                              ? fmt("layer %s (%.3g-%.3g m): not counted (no soil given)", str(l["name"]).c_str(),
                                    num(l["top_m"]), num(l["bottom_m"]))
                              : fmt("layer %s (%.3g-%.3g m): %s, a = %.3g %%, b = %.3g, m = %.3g, sigma_s = %.4g kPa",
                                    str(l["name"]).c_str(), num(l["top_m"]), num(l["bottom_m"]),
                                    str(l["soil"]).c_str(), num(l["a_percent"]), num(l["b"]), num(l["m"]),
                                    num(l["compressive_strength_kPa"])));
    const auto& lim = st["limits"];
    s.notes.push_back(fmt("limits: cumulative plastic strain %.3g %%, settlement %.3g mm (", num(lim["allowable_strain_percent"]),
                          num(lim["allowable_settlement_mm"])) + str(lim["source"]) + ")");
    s.notes.push_back(str(st["deviator_stress"]));
    Table t{{"line", "settlement mm", "margin mm", "result", "max strain %", "at m", "margin %", "result",
             "counted layers not covered m"},
            {}};
    for (const auto& l : st["lines"])
        t.rows.push_back({str(l["label"]), fmt("%.3f", num(l["settlement_mm"])), fmt("%+.3f", num(l["settlement_margin_mm"])),
                          passText(l["settlement_pass"]), fmt("%.4f", num(l["max_strain_percent"])),
                          fmt("%.3g", num(l["max_strain_depth_m"])), fmt("%+.4f", num(l["strain_margin_percent"])),
                          passText(l["strain_pass"]), fmt("%.3g", num(l["counted_layers_uncovered_m"]))});
    s.tables.push_back({"", t});
    for (const auto& l : st["lines"]) {
        Table p{{"depth m", "layer", "sigma_d kPa (per traffic share)", "plastic strain %"}, {}};
        for (const auto& pt : l["profile"]) {
            std::string d;
            for (const auto& v : pt["sigma_d_kPa"]) d += (d.empty() ? "" : " / ") + fmt("%.2f", num(v));
            p.rows.push_back({fmt("%.3g", num(pt["depth_m"])), str(pt["layer"]), d, fmt("%.5f", num(pt["strain_percent"]))});
        }
        s.tables.push_back({"plastic strain profile after N cycles, " + str(l["label"]), p});
    }
    return s;
}

std::vector<Section> sections(const nlohmann::json& r) {
    std::vector<Section> out;
    if (has(r, "tb10001")) {
        out.push_back(designStressSection(r));
        out.push_back(bedDepthSection(r));
    }
    if (has(r, "arema")) out.push_back(aremaSection(r));
    if (has(r, "eisenmann")) out.push_back(eisenmannSection(r));
    if (r.contains("settlement")) out.push_back(settlementSection(r["settlement"]));
    return out;
}

std::vector<std::string> notChecked(const nlohmann::json& r) {
    std::vector<std::string> out;
    for (const auto& c : r["cases"])
        if (c["status"] != "ok") out.push_back(str(c["id"]) + ": " + str(c["status"]) + ", not checked");
    return out;
}

std::string markdownOf(const Section& sec) {
    std::ostringstream s;
    s << "\n### " << sec.title << "\n";
    for (const std::string& n : sec.notes) s << (&n == &sec.notes.front() ? "\n- " : "- ") << n << '\n';
    for (const auto& [caption, t] : sec.tables) {
        s << '\n';
        if (!caption.empty()) s << caption << ":\n\n";
        s << t.markdown();
    }
    return s.str();
}

} // namespace

std::string codeChecksText(const nlohmann::json& r) {
    std::ostringstream s;
    s << "design-code checks of " << str(r["results_dir"]) << " (docs/code-checks.md)\n";
    for (const std::string& n : notChecked(r)) s << n << '\n';
    for (const Section& sec : sections(r)) {
        s << '\n' << sec.title << '\n';
        for (const std::string& n : sec.notes) s << "  " << n << '\n';
        for (const auto& [caption, t] : sec.tables) {
            if (!caption.empty()) s << '\n' << caption << '\n';
            s << t.text();
        }
    }
    return s.str();
}

std::string codeChecksMarkdown(const nlohmann::json& r) {
    std::ostringstream s;
    for (const std::string& n : notChecked(r)) s << "- " << n << '\n';
    for (const Section& sec : sections(r)) s << markdownOf(sec);
    return s.str();
}

std::string settlementMarkdown(const nlohmann::json& settlement) { return markdownOf(settlementSection(settlement)); }

} // namespace trackbed
