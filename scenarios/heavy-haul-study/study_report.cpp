#include "scenarios/heavy-haul-study/study_report.h"

#include "framework/api/output_files.h"
#include "framework/api/result_columns.h"

#include <dlfcn.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace trackbed::heavy_haul_study {

namespace {

// Mean over seeds of the maxima of one (axle load, speed) at one probe.
struct Cell {
    double sigmaKPa = 0.0, azMs2 = 0.0;
    double azLowPassMs2 = 0.0; ///< after the run loop's zero-phase 100 Hz low-pass
    int count = 0;
};
// key: (axle load, speed, lateral, depth)
using Key = std::tuple<double, double, double, double>;

struct Collected {
    std::map<Key, Cell> cells;
    std::set<double> loads, speeds, laterals;
    std::map<std::pair<double, double>, std::string> folderOf; // (load, speed) → a case folder
};

Collected collect(const std::vector<CaseResult>& results) {
    Collected c;
    for (const auto& r : results) {
        if (!r.ok) continue;
        const CaseSummary& s = r.summary;
        const double load = s.axleLoadT;
        const double speed = s.speedKmh;
        c.loads.insert(load);
        c.speeds.insert(speed);
        c.folderOf.emplace(std::make_pair(load, speed), r.folder);
        for (const ProbeResult& p : s.probes) {
            const double lat = p.probe.lateral;
            c.laterals.insert(lat);
            Cell& cell = c.cells[Key{load, speed, lat, p.probe.depth}];
            cell.sigmaKPa += p.maxSigmaZZ / 1e3;
            cell.azMs2 += p.maxAz;
            // NaN for quasi-static runs and couplings that do not model az: shown blank, not 0.
            cell.azLowPassMs2 += p.maxAzBelow(100.0);
            ++cell.count;
        }
    }
    for (auto& kv : c.cells) {
        kv.second.sigmaKPa /= kv.second.count;
        kv.second.azMs2 /= kv.second.count;
        kv.second.azLowPassMs2 /= kv.second.count;
    }
    return c;
}

std::string num(double v, int digits = 4) {
    if (!std::isfinite(v)) return "";
    char b[32];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

// A table written both as CSV and as Markdown.
struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    void write(const std::string& base, const std::string& title) const {
        std::ostringstream csv;
        for (size_t i = 0; i < header.size(); ++i) csv << (i ? "," : "") << header[i];
        csv << '\n';
        for (const auto& r : rows) {
            for (size_t i = 0; i < r.size(); ++i) csv << (i ? "," : "") << r[i];
            csv << '\n';
        }
        writeFileAtomically(base + ".csv", csv.str());
        writeFileAtomically(base + ".md", markdown(title));
    }
    std::string markdown(const std::string& title) const {
        std::ostringstream md;
        md << "### " << title << "\n\n|";
        for (const auto& h : header) md << ' ' << h << " |";
        md << "\n|";
        for (size_t i = 0; i < header.size(); ++i) md << "---|";
        md << '\n';
        for (const auto& r : rows) {
            md << '|';
            for (const auto& v : r) md << ' ' << v << " |";
            md << '\n';
        }
        return md.str();
    }
};

const Cell* find(const Collected& c, double load, double speed, double lat, double depth) {
    auto it = c.cells.find(Key{load, speed, lat, depth});
    return it == c.cells.end() ? nullptr : &it->second;
}

// Reads the study's CSV (comment lines start with '#').
std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream ls(line);
        while (std::getline(ls, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        rows.push_back(cells);
    }
    return rows;
}

// The study's tables lie beside this plugin, in STUDY_REFERENCE_SUBDIR of its folder, in the
// build tree and in an installed tree alike (CMakeLists.txt of this folder puts them there).
fs::path referenceDir() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&referenceDir), &info) == 0 || info.dli_fname == nullptr) return {};
    return fs::path(info.dli_fname).parent_path() / STUDY_REFERENCE_SUBDIR;
}

bool haveGnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

void plot(const std::string& outDir, const std::string& name, const std::string& script) {
    const std::string path = (fs::path(outDir) / (name + ".gp")).string();
    for (const std::string term : {"pngcairo size 900,600", "svg size 900,600"}) {
        const bool png = term.rfind("png", 0) == 0;
        std::ofstream gp(path);
        gp << "set terminal " << (png ? "png size 900,600" : term) << "\n";
        gp << "set output '" << (fs::path(outDir) / (name + (png ? ".png" : ".svg"))).string() << "'\n";
        gp << "set termoption noenhanced\nset grid\nset key outside right\nset datafile separator ','\n" << script;
        gp.close();
        const std::string cmd = "gnuplot '" + path + "' >/dev/null 2>&1";
        if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "warning: gnuplot failed for %s\n", name.c_str());
    }
    fs::remove(path);
}

/// What every table and plot of the report reads.
struct ReportInputs {
    Collected c;
    std::vector<double> depths; ///< every probe depth (m), top down
    fs::path tables, plots;
    double reference = 0.0;     ///< speed of the static reference (km/h): the slowest
    double fastest = 0.0;       ///< km/h
};

constexpr double kCentreline = 0.0; ///< lateral position of the centreline probes (m)

/// The depths (m) of the speed-sweep and coefficient tables: those the study tabulates.
const std::vector<double> kKeyDepths = {0.0, 0.7, 3.0, 6.0, 9.0};

// Table 3-like: depth profile at the fastest speed, one column triple per axle load, one table
// per lateral position; the centreline's also goes into the report.
void writeDepthProfiles(const ReportInputs& in, std::ostringstream& md) {
    const Collected& c = in.c;
    for (double lat : c.laterals) {
        Table t;
        t.header = {"depth_m"};
        for (double load : c.loads) {
            t.header.push_back(num(load) + "t_stress_kPa");
            t.header.push_back(num(load) + "t_acceleration_m_s2");
            t.header.push_back(num(load) + "t_acceleration_100Hz_m_s2");
        }
        for (double d : in.depths) {
            std::vector<std::string> row{num(d, 3)};
            for (double load : c.loads) {
                const Cell* cell = find(c, load, in.fastest, lat, d);
                row.push_back(cell ? num(cell->sigmaKPa) : "");
                row.push_back(cell ? num(cell->azMs2) : "");
                row.push_back(cell ? num(cell->azLowPassMs2) : "");
            }
            t.rows.push_back(row);
        }
        const std::string where = lat == 0 ? "centreline" : "lateral_" + num(lat, 3) + "m";
        t.write((in.tables / ("depth_profile_" + num(in.fastest) + "kmh_" + where)).string(),
                "Maxima versus depth at " + num(in.fastest) + " km/h (" + where + ")");
        if (lat == kCentreline)
            md << t.markdown("Maxima versus depth at " + num(in.fastest) + " km/h (centreline)") << '\n';
    }
}

// Tables 4–7-like: per axle load, quantity × depth × speed (centreline).
void writeSpeedSweeps(const ReportInputs& in, std::ostringstream& md) {
    const Collected& c = in.c;
    for (double load : c.loads) {
        Table t;
        t.header = {"quantity", "depth_m"};
        for (double v : c.speeds) t.header.push_back("v" + num(v));
        for (const char* q : {"acceleration", "stress"}) {
            for (double d : kKeyDepths) {
                std::vector<std::string> row{q, num(d, 2)};
                for (double v : c.speeds) {
                    const Cell* cell = find(c, load, v, kCentreline, d);
                    const bool acc = std::string(q) == "acceleration";
                    row.push_back(!cell || (acc && v == in.reference) ? "" : num(acc ? cell->azMs2 : cell->sigmaKPa));
                }
                t.rows.push_back(row);
            }
        }
        t.write((in.tables / ("speed_sweep_" + num(load) + "t")).string(),
                "Maxima versus speed, " + num(load) + " t (centreline)");
        md << t.markdown("Maxima versus speed, " + num(load) + " t (centreline; stress kPa, acceleration m/s²)") << '\n';
    }
}

// Dynamic stress coefficient = dynamic stress / static-reference stress, same depth.
void writeStressCoefficients(const ReportInputs& in, std::ostringstream& md) {
    const Collected& c = in.c;
    Table k;
    k.header = {"axle_load_t", "depth_m"};
    for (double v : c.speeds)
        if (v != in.reference) k.header.push_back("v" + num(v));
    for (double load : c.loads)
        for (double d : kKeyDepths) {
            std::vector<std::string> row{num(load), num(d, 2)};
            const Cell* ref = find(c, load, in.reference, kCentreline, d);
            for (double v : c.speeds) {
                if (v == in.reference) continue;
                const Cell* cell = find(c, load, v, kCentreline, d);
                row.push_back(cell && ref && ref->sigmaKPa > 0 ? num(cell->sigmaKPa / ref->sigmaKPa) : "");
            }
            k.rows.push_back(row);
        }
    k.write((in.tables / "dynamic_stress_coefficient").string(), "Dynamic stress coefficient (centreline)");
    md << k.markdown("Dynamic stress coefficient (dynamic / " + num(in.reference) + " km/h stress, centreline)") << '\n';
}

// 30 t, 100 km/h versus depth beside the study's Table 3 (rows: depth, stress, acceleration).
void compareDepthProfile(const ReportInputs& in, const std::vector<std::vector<std::string>>& depthRows,
                         std::ostringstream& md) {
    Table t;
    t.header = {"depth_m", "stress_study_kPa", "stress_trackbed_kPa", "ratio",
                "acc_study_m_s2", "acc_trackbed_m_s2", "ratio"};
    for (size_t i = 1; i < depthRows.size(); ++i) {
        const double d = std::atof(depthRows[i][0].c_str());
        const double s = std::atof(depthRows[i][1].c_str());
        const double a = std::atof(depthRows[i][2].c_str());
        const Cell* cell = find(in.c, 30.0, 100.0, kCentreline, d);
        t.rows.push_back({depthRows[i][0], num(s), cell ? num(cell->sigmaKPa) : "",
                          cell ? num(cell->sigmaKPa / s, 3) : "", num(a),
                          cell ? num(cell->azMs2) : "", cell ? num(cell->azMs2 / a, 3) : ""});
    }
    t.write((in.tables / "compare_study_depth_30t_100kmh").string(), "30 t, 100 km/h versus depth");
    md << t.markdown("30 t, 100 km/h versus depth (study Table 3)") << '\n';
}

// 30 t versus speed beside the study's Table 7 (rows: quantity, depth, one column per speed
// headed "v<km/h>"), at the speeds this run has.
void compareSpeedSweep(const ReportInputs& in, const std::vector<std::vector<std::string>>& speedRows,
                       std::ostringstream& md) {
    const Collected& c = in.c;
    Table t;
    t.header = {"quantity", "depth_m", "speed_kmh", "study", "trackbed", "ratio"};
    const auto& head = speedRows[0];
    for (size_t i = 1; i < speedRows.size(); ++i) {
        const std::string q = speedRows[i][0];
        const double d = std::atof(speedRows[i][1].c_str());
        for (size_t col = 2; col < head.size() && col < speedRows[i].size(); ++col) {
            if (speedRows[i][col].empty()) continue;
            const double v = std::atof(head[col].c_str() + 1);
            if (!c.speeds.count(v)) continue;
            // The static reference run has no acceleration to compare.
            if (q == "acceleration" && v == in.reference) continue;
            const double study = std::atof(speedRows[i][col].c_str());
            const Cell* cell = find(c, 30.0, v, kCentreline, d);
            const double ours = !cell ? NAN : (q == "stress" ? cell->sigmaKPa : cell->azMs2);
            t.rows.push_back({q, num(d, 2), num(v), num(study), num(ours),
                              std::isfinite(ours) ? num(ours / study, 3) : ""});
        }
    }
    t.write((in.tables / "compare_study_speed_30t").string(), "30 t versus speed");
    md << t.markdown("30 t versus speed (study Table 7)") << '\n';
}

// Comparison with the study at 30 t, when this run has 30 t.
void writeStudyComparison(const ReportInputs& in, std::ostringstream& md) {
    const fs::path refDir = referenceDir();
    if (in.c.loads.count(30.0) && !fs::is_directory(refDir)) {
        md << "## 30 t: trackbed beside the study\n\nThe study's tables were not found in `"
           << refDir.string() << "`.\n\n";
    } else if (in.c.loads.count(30.0)) {
        md << "## 30 t: trackbed beside the study\n\n"
           << "Ratio = trackbed / study. The study's values: `reference/` (its Tables 3 and 7).\n\n";
        auto depthRows = readCsv((refDir / "depth_profile_30t_100kmh.csv").string());
        if (!depthRows.empty() && in.c.speeds.count(100.0)) compareDepthProfile(in, depthRows, md);
        auto speedRows = readCsv((refDir / "speed_sweep_30t.csv").string());
        if (!speedRows.empty()) compareSpeedSweep(in, speedRows, md);
    }
}

// Data files for gnuplot, per axle load (centreline): maxima versus depth at the fastest
// speed; and versus speed: stress and acceleration at 0 m, the stress coefficient at 0 m,
// the acceleration at 3 m.
void writePlotData(const ReportInputs& in) {
    const Collected& c = in.c;
    for (double load : c.loads) {
        std::ostringstream dp, sp;
        for (double d : in.depths) {
            const Cell* cell = find(c, load, in.fastest, kCentreline, d);
            if (cell) dp << d << ',' << cell->sigmaKPa << ',' << cell->azMs2 << '\n';
        }
        const Cell* ref0 = find(c, load, in.reference, kCentreline, 0.0);
        for (double v : c.speeds) {
            const Cell* cell = find(c, load, v, kCentreline, 0.0);
            const Cell* cell3 = find(c, load, v, kCentreline, 3.0);
            if (cell)
                sp << v << ',' << cell->sigmaKPa << ',' << cell->azMs2 << ','
                   << (ref0 && ref0->sigmaKPa > 0 ? cell->sigmaKPa / ref0->sigmaKPa : NAN) << ','
                   << (cell3 ? cell3->azMs2 : NAN) << '\n';
        }
        writeFileAtomically((in.plots / ("depth_" + num(load) + "t.dat")).string(), dp.str());
        writeFileAtomically((in.plots / ("speed_" + num(load) + "t.dat")).string(), sp.str());
    }
}

// A gnuplot `plot` command with one line per axle load from the files <prefix><load>t.dat.
std::string plotLinesPerLoad(const ReportInputs& in, const std::string& prefix, int col,
                             const std::string& extra = "") {
    std::ostringstream s;
    bool first = true;
    for (double load : in.c.loads) {
        s << (first ? "plot " : ", ") << "'" << (in.plots / (prefix + num(load) + "t.dat")).string()
          << "' using " << extra << col << " with linespoints title '" << num(load) << " t'";
        first = false;
    }
    return s.str() + "\n";
}

void plotMaxima(const ReportInputs& in) {
    const std::string plots = in.plots.string();
    plot(plots, "stress_vs_depth",
         "set xlabel 'max vertical stress (kPa)'\nset ylabel 'depth below bedding surface (m)'\n"
         "set yrange [*:*] reverse\n" + plotLinesPerLoad(in, "depth_", 1, "2:"));
    plot(plots, "acceleration_vs_depth",
         "set xlabel 'max vertical acceleration (m/s^2)'\nset ylabel 'depth (m)'\nset yrange [*:*] reverse\n" +
             plotLinesPerLoad(in, "depth_", 1, "3:"));
    plot(plots, "stress_vs_speed",
         "set xlabel 'speed (km/h)'\nset ylabel 'max stress at bedding surface (kPa)'\n" +
             plotLinesPerLoad(in, "speed_", 2, "1:"));
    plot(plots, "acceleration_vs_speed",
         "set xlabel 'speed (km/h)'\nset ylabel 'max acceleration at bedding surface (m/s^2)'\n" +
             plotLinesPerLoad(in, "speed_", 3, "1:"));
    plot(plots, "coefficient_vs_speed",
         "set xlabel 'speed (km/h)'\nset ylabel 'dynamic stress coefficient (0 m)'\n" +
             plotLinesPerLoad(in, "speed_", 4, "1:"));
}

// Coefficient versus depth, heaviest load, every dynamic speed.
void plotCoefficientVersusDepth(const ReportInputs& in) {
    const Collected& c = in.c;
    const double heaviest = *c.loads.rbegin();
    std::ostringstream cd;
    for (double d : in.depths) {
        const Cell* ref = find(c, heaviest, in.reference, kCentreline, d);
        cd << d;
        for (double v : c.speeds) {
            if (v == in.reference) continue;
            const Cell* cell = find(c, heaviest, v, kCentreline, d);
            cd << ',' << (cell && ref && ref->sigmaKPa > 0 ? cell->sigmaKPa / ref->sigmaKPa : NAN);
        }
        cd << '\n';
    }
    writeFileAtomically((in.plots / "coefficient_depth.dat").string(), cd.str());
    std::ostringstream cds;
    cds << "set xlabel 'dynamic stress coefficient (" << num(heaviest) << " t)'\nset ylabel 'depth (m)'\n"
        << "set yrange [*:*] reverse\n";
    int col = 2;
    bool first = true;
    for (double v : c.speeds) {
        if (v == in.reference) continue;
        cds << (first ? "plot " : ", ") << "'" << (in.plots / "coefficient_depth.dat").string() << "' using "
            << col++ << ":1 with linespoints title '" << num(v) << " km/h'";
        first = false;
    }
    if (!first) plot(in.plots.string(), "coefficient_vs_depth", cds.str() + "\n");
}

// Time histories at 0, 0.7, 3.0, 9.0 m for the heaviest load at the fastest speed, read from
// that case's histories.csv by the column names historyColumn() gives.
void plotHistories(const ReportInputs& in) {
    const double heaviest = *in.c.loads.rbegin();
    auto it = in.c.folderOf.find({heaviest, in.fastest});
    if (it == in.c.folderOf.end()) return;
    const std::string csv = it->second + "/histories.csv";
    std::ifstream file(csv);
    std::string header;
    std::getline(file, header);
    std::vector<std::string> names;
    std::istringstream hs(header);
    std::string h;
    while (std::getline(hs, h, ',')) names.push_back(h);
    for (const ProbeQuantity q : {ProbeQuantity::SigmaZZ, ProbeQuantity::Az}) {
        const bool stress = q == ProbeQuantity::SigmaZZ;
        std::ostringstream s;
        s << "set xlabel 'time (s)'\nset ylabel '"
          << (stress ? "vertical stress, compression positive (kPa)" : "vertical acceleration (m/s^2)")
          << "'\nset title '" << num(heaviest) << " t, " << num(in.fastest) << " km/h, centreline'\n";
        bool any = false;
        for (double d : {0.0, 0.7, 3.0, 9.0}) {
            const std::string want = historyColumn(ProbeSpec{d, 0.0, -1.0, ""}, q);
            for (size_t i = 0; i < names.size(); ++i)
                if (names[i] == want) {
                    s << (any ? ", " : "plot ") << "'" << csv << "' using 1:" << i + 1
                      << " with lines title '" << d << " m'";
                    any = true;
                }
        }
        if (any)
            plot(in.plots.string(), stress ? "history_sigma_zz_kPa" : "history_az_m_s2", s.str() + "\n");
    }
}

} // namespace

void writeStudyReport(const ParameterSet& params, const std::vector<CaseResult>& results,
                      const std::string& outDir, const std::vector<double>& depths) {
    ReportInputs in;
    in.c = collect(results);
    if (in.c.loads.empty()) return;
    in.depths = depths;
    in.tables = fs::path(outDir) / "tables";
    in.plots = fs::path(outDir) / "plots";
    fs::create_directories(in.tables);
    fs::create_directories(in.plots);
    in.reference = *in.c.speeds.begin();
    in.fastest = *in.c.speeds.rbegin();
    std::ostringstream md;
    md << "# Heavy-haul subgrade study — trackbed results\n\n"
       << "Maxima under the track centreline (lateral 0 m) unless stated; mean over seeds. "
       << "Static reference: " << num(in.reference) << " km/h (no irregularity).\n\n";
    writeDepthProfiles(in, md);
    writeSpeedSweeps(in, md);
    writeStressCoefficients(in, md);
    writeStudyComparison(in, md);
    if (haveGnuplot()) {
        writePlotData(in);
        plotMaxima(in);
        plotCoefficientVersusDepth(in);
        plotHistories(in);
    }
    md << "\nParameters:";
    for (const auto& kv : params.values()) md << " `" << kv.first << "=" << kv.second << "`";
    md << "\n";
    writeFileAtomically((fs::path(outDir) / "report.md").string(), md.str());
}

} // namespace trackbed::heavy_haul_study
