#include "scenarios/heavy-haul-study/study_report.h"
#include "scenarios/heavy-haul-study/wagon_files.h"

#include "framework/api/engineering_report.h"
#include "framework/api/output_files.h"
#include "framework/api/result_columns.h"
#include "framework/api/result_tables.h"
#include "framework/api/sample_statistics.h"
#include "scenarios/heavy-haul-study/gnuplot_plot.h"
#include "scenarios/heavy-haul-study/report_numbers.h"
#include "scenarios/heavy-haul-study/seed_spread.h"

#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace trackbed::heavy_haul_study {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Mean over seeds of the maxima of one (axle load, speed) at one probe. Accelerations are
// NaN for quasi-static runs and couplings that do not model az: shown blank, not 0.
struct Cell {
    double sigmaKPa = 0.0;
    double azMs2 = 0.0;          ///< unfiltered
    double az50Ms2 = 0.0;        ///< after the run loop's zero-phase 50 Hz low-pass
    double az100Ms2 = 0.0;       ///< … and 100 Hz low-pass
    double azResolvedMs2 = 0.0;  ///< after the low-pass at the probe's resolved band: the result
    /// Hz, the lowest of the seeds' resolved bands (they share the track model and output
    /// rate, so it is one value); 0 = the coupling states none.
    double bandHz = kInf;
    int count = 0;
    /// Half-widths of the 95 % confidence intervals of the means above over the seeds
    /// (framework/api/sample_statistics.h), same units; NaN with fewer than two seeds.
    double sigmaIntervalKPa = NAN, azIntervalMs2 = NAN, az50IntervalMs2 = NAN, az100IntervalMs2 = NAN,
           azResolvedIntervalMs2 = NAN;
    /// The seeds' values of each mean, in the order of the cases.
    std::vector<double> sigmaSeeds, azSeeds, az50Seeds, az100Seeds, azResolvedSeeds;
};

/// A mean of Cell, its seeds' values and the half-width of its interval.
struct CellQuantity {
    double Cell::*mean;
    std::vector<double> Cell::*seeds;
    double Cell::*interval;
};
const std::array<CellQuantity, 5> kCellQuantities = {{
    {&Cell::sigmaKPa, &Cell::sigmaSeeds, &Cell::sigmaIntervalKPa},
    {&Cell::azMs2, &Cell::azSeeds, &Cell::azIntervalMs2},
    {&Cell::az50Ms2, &Cell::az50Seeds, &Cell::az50IntervalMs2},
    {&Cell::az100Ms2, &Cell::az100Seeds, &Cell::az100IntervalMs2},
    {&Cell::azResolvedMs2, &Cell::azResolvedSeeds, &Cell::azResolvedIntervalMs2},
}};

/// The half-width (same unit) of the interval of the mean `value` of `cell`; NaN without one.
double intervalOf(const Cell* cell, double Cell::*value) {
    if (!cell) return NAN;
    for (const CellQuantity& q : kCellQuantities)
        if (q.mean == value) return cell->*q.interval;
    return NAN;
}
// key: (axle load, speed, lateral, depth)
using Key = std::tuple<double, double, double, double>;

struct Collected {
    std::map<Key, Cell> cells;
    std::set<double> loads, speeds, laterals;
    std::map<std::pair<double, double>, std::string> folderOf; // (load, speed) → a case folder
};

void addProbe(Cell& cell, const ProbeResult& p) {
    cell.sigmaSeeds.push_back(p.maxSigmaZZ / 1e3);
    cell.azSeeds.push_back(p.maxAz);
    cell.az50Seeds.push_back(p.maxAzBelow(50.0));
    cell.az100Seeds.push_back(p.maxAzBelow(100.0));
    cell.azResolvedSeeds.push_back(p.maxAzResolved);
    cell.bandHz = std::min(cell.bandHz, p.resolvedBandHz);
    ++cell.count;
}

// The means (NaN when a seed has no value) and, over two or more seeds, their intervals.
void averageOverSeeds(Cell& cell) {
    for (const CellQuantity& q : kCellQuantities) {
        const std::vector<double>& values = cell.*q.seeds;
        double sum = 0.0;
        for (double v : values) sum += v;
        cell.*q.mean = sum / cell.count;
        if (values.size() >= 2 && std::isfinite(cell.*q.mean)) cell.*q.interval = describeSample(values).ci95HalfWidth;
    }
}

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
            c.laterals.insert(p.probe.lateral);
            addProbe(c.cells[Key{load, speed, p.probe.lateral, p.probe.depth}], p);
        }
    }
    for (auto& kv : c.cells) averageOverSeeds(kv.second);
    return c;
}

// ---- the resolved band ------------------------------------------------------------------

/// An acceleration maximum taken over a fixed band (Hz; infinite: unfiltered), reported beside
/// the resolved one and marked where its band reaches beyond the probe's resolved band.
struct FixedBand {
    const char* name;  ///< in column and row names
    double cutoffHz;
    double Cell::*value;
};
const std::array<FixedBand, 3> kFixedBands = {{{"unfiltered", kInf, &Cell::azMs2},
                                                {"50Hz", 50.0, &Cell::az50Ms2},
                                                {"100Hz", 100.0, &Cell::az100Ms2}}};

/// The mark a Markdown cell gets when its beyond-band flag is "true", and its note.
const char* const kBeyondMark = " (beyond band)";
const char* const kBeyondMarkNote =
    "\"(beyond band)\": the maximum holds content above the probe's resolved band (Hz, beside "
    "the resolved maximum) and is not a verified result.";
/// What the report says once about accelerations and their bands.
const char* const kBandNote =
    "Acceleration: the headline value is the maximum after a zero-phase low-pass at the probe's "
    "resolved band (the band in Hz beside it), where mesh and model reduction are verified. "
    "Unfiltered, 50 Hz and 100 Hz maxima marked \"(beyond band)\" hold content above that band "
    "and are not verified results.";

/// What "±" means in the Markdown tables.
const char* const kIntervalNote =
    "\"mean ± h\": the mean over the irregularity seeds and the half-width h of its 95 % confidence "
    "interval (Student's t, n − 1 degrees of freedom); the spread itself: tables/seed_spread_<load>t.csv.";

/// The half-width as printed beside a mean; blank without an interval.
std::string intervalText(double halfWidth) { return std::isfinite(halfWidth) ? num(halfWidth, 2) : ""; }

// ---- tables -------------------------------------------------------------------------------

// A table written both as CSV and as Markdown. A column listed in `flagColumns` holds the
// beyond-band flag ("true"/"false"/blank) of the column before it: its own column in the CSV;
// in Markdown folded into that column as kBeyondMark. `plusMinus[r][i]`, where present and not
// blank, is the half-width of the 95 % confidence interval over seeds of the mean in cell i of
// row r: Markdown prints "mean ± half-width"; the CSV keeps the mean (the intervals and the
// rest of the spread: seed_spread.h).
struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::vector<std::vector<std::string>> plusMinus;
    std::set<size_t> flagColumns;
    std::string note; ///< a line under the Markdown table

    void add(std::vector<std::string> row, std::vector<std::string> pm) {
        plusMinus.resize(rows.size());
        rows.push_back(std::move(row));
        plusMinus.push_back(std::move(pm));
    }
    bool hasIntervals() const {
        for (const auto& r : plusMinus)
            for (const auto& c : r)
                if (!c.empty()) return true;
        return false;
    }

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
    std::string markdownRow(const std::vector<std::string>& r, const std::vector<std::string>& pm = {}) const {
        std::ostringstream md;
        md << '|';
        for (size_t i = 0; i < r.size(); ++i) {
            if (flagColumns.count(i)) continue;
            const bool marked = flagColumns.count(i + 1) && i + 1 < r.size() && r[i + 1] == "true";
            const bool interval = i < pm.size() && !pm[i].empty();
            md << ' ' << r[i] << (interval ? " ± " + pm[i] : "") << (marked ? kBeyondMark : "") << " |";
        }
        return md.str() + '\n';
    }
    std::string markdown(const std::string& title) const {
        std::ostringstream md;
        md << "### " << title << "\n\n" << markdownRow(header) << '|';
        for (size_t i = 0; i < header.size(); ++i)
            if (!flagColumns.count(i)) md << "---|";
        md << '\n';
        for (size_t r = 0; r < rows.size(); ++r)
            md << markdownRow(rows[r], r < plusMinus.size() ? plusMinus[r] : std::vector<std::string>{});
        if (!note.empty()) md << '\n' << note << '\n';
        if (hasIntervals()) md << '\n' << kIntervalNote << '\n';
        return md.str();
    }
};

/// Columns of an acceleration: the resolved maximum and its band, then every fixed-band
/// maximum with its beyond-band flag; names "<prefix>acceleration_resolved_m_s2",
/// "<prefix>resolved_band_Hz", "<prefix>acceleration_<band>_m_s2", "…_beyond_band".
void addAccelerationHeader(Table& t, const std::string& prefix) {
    t.header.push_back(prefix + "acceleration_resolved_m_s2");
    t.header.push_back(prefix + "resolved_band_Hz");
    for (const FixedBand& b : kFixedBands) {
        t.header.push_back(prefix + "acceleration_" + b.name + "_m_s2");
        t.header.push_back(prefix + "acceleration_" + b.name + "_beyond_band");
        t.flagColumns.insert(t.header.size() - 1);
    }
}

/// The cells of addAccelerationHeader's columns (blank without a cell), and in `pm` the
/// half-widths of their intervals.
void addAccelerationCells(std::vector<std::string>& row, std::vector<std::string>& pm, const Cell* cell) {
    pm.resize(row.size());
    row.push_back(cell ? num(cell->azResolvedMs2) : "");
    pm.push_back(intervalText(intervalOf(cell, &Cell::azResolvedMs2)));
    row.push_back(cell ? bandText(cell->bandHz) : "");
    pm.push_back("");
    for (const FixedBand& b : kFixedBands) {
        row.push_back(cell ? num(cell->*b.value) : "");
        pm.push_back(intervalText(intervalOf(cell, b.value)));
        row.push_back(cell && std::isfinite(cell->*b.value) ? beyondFlag(b.cutoffHz, cell->bandHz) : "");
        pm.push_back("");
    }
}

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

std::string placeName(double lat) { return lat == kCentreline ? "centreline" : "lateral_" + num(lat, 3) + "m"; }
std::string placeText(double lat) { return lat == kCentreline ? "centreline" : "lateral " + num(lat, 3) + " m"; }

/// Lowest and highest resolved band (Hz) of the cells with a resolved acceleration at one
/// probe place, over every axle load and speed; (inf, 0) when none states one.
std::pair<double, double> bandRange(const Collected& c, double lat, double depth) {
    std::pair<double, double> range{kInf, 0.0};
    for (const auto& kv : c.cells) {
        if (std::get<2>(kv.first) != lat || std::get<3>(kv.first) != depth) continue;
        const Cell& cell = kv.second;
        if (!std::isfinite(cell.azResolvedMs2) || !(cell.bandHz > 0)) continue;
        range.first = std::min(range.first, cell.bandHz);
        range.second = std::max(range.second, cell.bandHz);
    }
    return range;
}

/// "50 Hz", "6.6–7 Hz" (cases that differ), "" (none).
std::string bandRangeText(const std::pair<double, double>& r) {
    if (!(r.second > 0)) return "";
    return (r.first == r.second ? num(r.first) : num(r.first) + "–" + num(r.second)) + " Hz";
}

std::string depthRangeText(double from, double to) {
    return num(from, 3) + (from == to ? "" : "–" + num(to, 3)) + " m";
}

// The band at each depth, in words: consecutive depths of one band as one range.
void writeResolvedBands(const ReportInputs& in, std::ostringstream& md) {
    md << "## Resolved band\n\n" << kBandNote
       << " The band is the lower of the mesh's limit and the reduction's verified band "
          "(`resolved_band_Hz` of each probe; docs/track.md \"Resolved band\", docs/reduction.md "
          "\"Verified band\"). Band per depth:\n\n";
    const std::vector<double>& depths = in.depths;
    for (double lat : in.c.laterals) {
        std::vector<std::string> bands, parts;
        for (double d : depths) bands.push_back(bandRangeText(bandRange(in.c, lat, d)));
        for (size_t i = 0, j = 0; i < depths.size(); i = j + 1) {
            for (j = i; j + 1 < depths.size() && bands[j + 1] == bands[i];) ++j;
            if (!bands[i].empty()) parts.push_back(bands[i] + " at " + depthRangeText(depths[i], depths[j]));
        }
        md << "- " << placeText(lat) << ": ";
        for (size_t i = 0; i < parts.size(); ++i) md << (i ? "; " : "") << parts[i];
        md << (parts.empty() ? "no probe states a resolved band; no acceleration here is a verified result" : "")
           << ".\n";
    }
    md << "\nStress values are unfiltered maxima, dominated by the quasi-static response that the "
          "reduction reproduces exactly (docs/reduction.md \"Bounds — status\": the static response to "
          "round-off; peak σzz under a moving load within 2 % on the meshed test track); their "
          "dynamic content above the resolved band is not verified.\n\n";
}

// Table 3-like: depth profile at the fastest speed, per axle load the stress and the
// acceleration columns; one table per lateral position; the centreline's also goes into the report.
void writeDepthProfiles(const ReportInputs& in, std::ostringstream& md) {
    const Collected& c = in.c;
    for (double lat : c.laterals) {
        Table t;
        t.header = {"depth_m"};
        for (double load : c.loads) {
            t.header.push_back(exactNumberText(load) + "t_stress_kPa");
            addAccelerationHeader(t, exactNumberText(load) + "t_");
        }
        for (double d : in.depths) {
            std::vector<std::string> row{num(d, 3)}, pm{""};
            for (double load : c.loads) {
                const Cell* cell = find(c, load, in.fastest, lat, d);
                row.push_back(cell ? num(cell->sigmaKPa) : "");
                pm.push_back(intervalText(intervalOf(cell, &Cell::sigmaKPa)));
                addAccelerationCells(row, pm, cell);
            }
            t.add(row, pm);
        }
        t.note = kBeyondMarkNote;
        const std::string title = "Maxima versus depth at " + num(in.fastest) + " km/h (" + placeName(lat) + ")";
        t.write((in.tables / ("depth_profile_" + num(in.fastest) + "kmh_" + placeName(lat))).string(), title);
        if (lat == kCentreline) md << t.markdown(title) << '\n';
    }
}

/// One row of the speed sweep: a quantity at one depth over every speed. `cutoffHz` is the
/// band of a fixed-band acceleration, NaN for the resolved one, unused for stress.
void addSpeedSweepRow(Table& t, const ReportInputs& in, double load, const std::string& quantity, double depth,
                      double Cell::*value, double cutoffHz) {
    const Collected& c = in.c;
    const bool acc = quantity != "stress";
    double band = kInf;
    std::vector<std::string> values, pm;
    for (double v : c.speeds) {
        const Cell* cell = find(c, load, v, kCentreline, depth);
        const bool shown = cell && !(acc && v == in.reference); // the static reference has no az
        if (shown && acc && std::isfinite(cell->*value)) band = std::min(band, cell->bandHz);
        values.push_back(shown ? num(cell->*value) : "");
        pm.push_back(shown ? intervalText(intervalOf(cell, value)) : "");
    }
    const std::string flag = !acc ? "" : beyondFlag(std::isnan(cutoffHz) ? band : cutoffHz, band);
    std::vector<std::string> row{quantity, flag, num(depth, 2), acc ? bandText(band) : ""};
    pm.insert(pm.begin(), row.size(), "");
    row.insert(row.end(), values.begin(), values.end());
    t.add(row, pm);
}

// Tables 4–7-like: per axle load, quantity × depth × speed (centreline); the resolved
// acceleration first, then the fixed-band ones flagged where they reach beyond the band.
Table speedSweepTable(const ReportInputs& in, double load) {
    Table t;
    t.header = {"quantity", "beyond_band", "depth_m", "resolved_band_Hz"};
    t.flagColumns = {1};
    for (double v : in.c.speeds) t.header.push_back("v" + num(v));
    for (double d : kKeyDepths) addSpeedSweepRow(t, in, load, "acceleration_resolved", d, &Cell::azResolvedMs2, NAN);
    for (const FixedBand& b : kFixedBands)
        for (double d : kKeyDepths)
            addSpeedSweepRow(t, in, load, std::string("acceleration_") + b.name, d, b.value, b.cutoffHz);
    for (double d : kKeyDepths) addSpeedSweepRow(t, in, load, "stress", d, &Cell::sigmaKPa, NAN);
    t.note = kBeyondMarkNote;
    return t;
}

void writeSpeedSweeps(const ReportInputs& in, std::ostringstream& md) {
    for (double load : in.c.loads) {
        const Table t = speedSweepTable(in, load);
        t.write((in.tables / ("speed_sweep_" + exactNumberText(load) + "t")).string(),
                "Maxima versus speed, " + exactNumberText(load) + " t (centreline)");
        md << t.markdown("Maxima versus speed, " + exactNumberText(load) + " t (centreline; stress kPa, acceleration m/s²)") << '\n';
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
            std::vector<std::string> row{exactNumberText(load), num(d, 2)}, pm{"", ""};
            const Cell* ref = find(c, load, in.reference, kCentreline, d);
            for (double v : c.speeds) {
                if (v == in.reference) continue;
                const Cell* cell = find(c, load, v, kCentreline, d);
                const bool shown = cell && ref && ref->sigmaKPa > 0;
                row.push_back(shown ? num(cell->sigmaKPa / ref->sigmaKPa) : "");
                // The reference is one case without an irregularity: the coefficient's interval
                // is the dynamic stress's, scaled.
                pm.push_back(shown ? intervalText(cell->sigmaIntervalKPa / ref->sigmaKPa) : "");
            }
            k.add(row, pm);
        }
    k.write((in.tables / "dynamic_stress_coefficient").string(), "Dynamic stress coefficient (centreline)");
    md << k.markdown("Dynamic stress coefficient (dynamic / " + num(in.reference) + " km/h stress, centreline)") << '\n';
}

/// The comparison's cells of one depth of the study's Table 3 (depth, stress, acceleration).
std::vector<std::string> compareDepthRow(const ReportInputs& in, const std::vector<std::string>& study) {
    const double d = std::atof(study[0].c_str());
    const double s = std::atof(study[1].c_str());
    const double a = std::atof(study[2].c_str());
    const Cell* cell = find(in.c, 30.0, 100.0, kCentreline, d);
    if (!cell) return {study[0], num(s), "", "", num(a), "", "", "", "", ""};
    return {study[0], num(s), num(cell->sigmaKPa), num(cell->sigmaKPa / s, 3), num(a),
            num(cell->azResolvedMs2), bandText(cell->bandHz), num(cell->azResolvedMs2 / a, 3),
            num(cell->azMs2), std::isfinite(cell->azMs2) ? beyondFlag(kInf, cell->bandHz) : ""};
}

/// The intervals of compareDepthRow's trackbed means.
std::vector<std::string> compareDepthIntervals(const ReportInputs& in, const std::vector<std::string>& study) {
    const Cell* cell = find(in.c, 30.0, 100.0, kCentreline, std::atof(study[0].c_str()));
    if (!cell) return {};
    return {"", "", intervalText(cell->sigmaIntervalKPa), "", "", intervalText(cell->azResolvedIntervalMs2),
            "", "", intervalText(cell->azIntervalMs2), ""};
}

// 30 t, 100 km/h versus depth beside the study's Table 3 (rows: depth, stress, acceleration);
// the acceleration ratio is that of the resolved maximum.
void compareDepthProfile(const ReportInputs& in, const std::vector<std::vector<std::string>>& depthRows,
                         std::ostringstream& md) {
    Table t;
    t.header = {"depth_m", "stress_study_kPa", "stress_trackbed_kPa", "stress_ratio", "acc_study_m_s2",
                "acc_trackbed_resolved_m_s2", "resolved_band_Hz", "acc_resolved_ratio",
                "acc_trackbed_unfiltered_m_s2", "acc_trackbed_unfiltered_beyond_band"};
    t.flagColumns = {9};
    for (size_t i = 1; i < depthRows.size(); ++i)
        t.add(compareDepthRow(in, depthRows[i]), compareDepthIntervals(in, depthRows[i]));
    t.note = kBeyondMarkNote;
    t.write((in.tables / "compare_study_depth_30t_100kmh").string(), "30 t, 100 km/h versus depth");
    md << t.markdown("30 t, 100 km/h versus depth (study Table 3)") << '\n';
}

/// One cell of the study's Table 7 beside ours: stress as computed; acceleration the resolved
/// maximum with its band, the unfiltered one beside it.
std::vector<std::string> compareSpeedRow(const Cell* cell, const std::string& q, double d, double v, double study) {
    const bool stress = q == "stress";
    const double ours = !cell ? NAN : (stress ? cell->sigmaKPa : cell->azResolvedMs2);
    std::vector<std::string> row{q, num(d, 2), num(v), num(study), num(ours)};
    row.push_back(cell && !stress ? bandText(cell->bandHz) : "");
    row.push_back(std::isfinite(ours) ? num(ours / study, 3) : "");
    row.push_back(cell && !stress ? num(cell->azMs2) : "");
    row.push_back(cell && !stress && std::isfinite(cell->azMs2) ? beyondFlag(kInf, cell->bandHz) : "");
    return row;
}

// 30 t versus speed beside the study's Table 7 (rows: quantity, depth, one column per speed
// headed "v<km/h>"), at the speeds this run has.
void compareSpeedSweep(const ReportInputs& in, const std::vector<std::vector<std::string>>& speedRows,
                       std::ostringstream& md) {
    Table t;
    t.header = {"quantity", "depth_m", "speed_kmh", "study", "trackbed", "resolved_band_Hz", "ratio",
                "trackbed_unfiltered", "trackbed_unfiltered_beyond_band"};
    t.flagColumns = {8};
    const auto& head = speedRows[0];
    for (size_t i = 1; i < speedRows.size(); ++i) {
        const std::string q = speedRows[i][0];
        const double d = std::atof(speedRows[i][1].c_str());
        for (size_t col = 2; col < head.size() && col < speedRows[i].size(); ++col) {
            if (speedRows[i][col].empty()) continue;
            const double v = std::atof(head[col].c_str() + 1);
            if (!in.c.speeds.count(v)) continue;
            // The static reference run has no acceleration to compare.
            if (q == "acceleration" && v == in.reference) continue;
            const double study = std::atof(speedRows[i][col].c_str());
            const Cell* cell = find(in.c, 30.0, v, kCentreline, d);
            const bool stress = q == "stress";
            t.add(compareSpeedRow(cell, q, d, v, study),
                  {"", "", "", "", intervalText(intervalOf(cell, stress ? &Cell::sigmaKPa : &Cell::azResolvedMs2)), "",
                   "", stress ? "" : intervalText(intervalOf(cell, &Cell::azMs2)), ""});
        }
    }
    t.note = "trackbed: stress as computed (kPa); acceleration the maximum in the resolved band (m/s²). " +
             std::string(kBeyondMarkNote);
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
           << "Ratio = trackbed / study. The study's values: `reference/` (its Tables 3 and 7). "
           << "Accelerations are compared by their maximum in each probe's resolved band (the band "
              "beside it); the study does not say in which band its maxima are taken.\n\n";
        auto depthRows = readCsv((refDir / "depth_profile_30t_100kmh.csv").string());
        if (!depthRows.empty() && in.c.speeds.count(100.0)) compareDepthProfile(in, depthRows, md);
        auto speedRows = readCsv((refDir / "speed_sweep_30t.csv").string());
        if (!speedRows.empty()) compareSpeedSweep(in, speedRows, md);
    }
}

// The study's 30 t values the spread over seeds is drawn beside: Table 7 at the bedding surface
// by speed, Table 3 at 100 km/h by depth; none when its tables are not found.
StudyValues studyValues() {
    StudyValues v;
    const fs::path refDir = referenceDir();
    const auto depthRows = readCsv((refDir / "depth_profile_30t_100kmh.csv").string());
    for (size_t i = 1; i < depthRows.size(); ++i) {
        if (depthRows[i].size() < 3) continue;
        const double d = std::atof(depthRows[i][0].c_str());
        v.stressByDepth.push_back({d, std::atof(depthRows[i][1].c_str())});
        v.accelerationByDepth.push_back({d, std::atof(depthRows[i][2].c_str())});
    }
    const auto speedRows = readCsv((refDir / "speed_sweep_30t.csv").string());
    for (size_t i = 1; i < speedRows.size(); ++i) {
        if (speedRows[i].size() < 2 || std::atof(speedRows[i][1].c_str()) != 0.0) continue;
        auto& points = speedRows[i][0] == "stress" ? v.stressBySpeed : v.accelerationBySpeed;
        for (size_t col = 2; col < speedRows[0].size() && col < speedRows[i].size(); ++col)
            if (!speedRows[i][col].empty())
                points.push_back({std::atof(speedRows[0][col].c_str() + 1), std::atof(speedRows[i][col].c_str())});
    }
    return v;
}

// Data files for gnuplot, per axle load (centreline): versus depth at the fastest speed
// (depth, stress, resolved acceleration, resolved band); versus speed (speed, stress at 0 m,
// resolved acceleration at 0 m, stress coefficient at 0 m, resolved acceleration at 3 m).
void writePlotData(const ReportInputs& in) {
    const Collected& c = in.c;
    for (double load : c.loads) {
        std::ostringstream dp, sp;
        for (double d : in.depths) {
            const Cell* cell = find(c, load, in.fastest, kCentreline, d);
            if (cell) dp << d << ',' << cell->sigmaKPa << ',' << cell->azResolvedMs2 << ',' << cell->bandHz << '\n';
        }
        const Cell* ref0 = find(c, load, in.reference, kCentreline, 0.0);
        for (double v : c.speeds) {
            const Cell* cell = find(c, load, v, kCentreline, 0.0);
            const Cell* cell3 = find(c, load, v, kCentreline, 3.0);
            if (cell)
                sp << v << ',' << cell->sigmaKPa << ',' << cell->azResolvedMs2 << ','
                   << (ref0 && ref0->sigmaKPa > 0 ? cell->sigmaKPa / ref0->sigmaKPa : NAN) << ','
                   << (cell3 ? cell3->azResolvedMs2 : NAN) << '\n';
        }
        writeFileAtomically((in.plots / ("depth_" + exactNumberText(load) + "t.dat")).string(), dp.str());
        writeFileAtomically((in.plots / ("speed_" + exactNumberText(load) + "t.dat")).string(), sp.str());
    }
}

// A gnuplot `plot` command (no line end) with one line per axle load from <prefix><load>t.dat.
std::string plotLinesPerLoad(const ReportInputs& in, const std::string& prefix, int col,
                             const std::string& extra = "") {
    std::ostringstream s;
    bool first = true;
    for (double load : in.c.loads) {
        s << (first ? "plot " : ", ") << "'" << (in.plots / (prefix + exactNumberText(load) + "t.dat")).string()
          << "' using " << extra << col << " with linespoints title '" << exactNumberText(load) << " t'";
        first = false;
    }
    return s.str();
}

// Resolved accelerations versus depth, the band (top axis) beside them.
std::string accelerationVersusDepthScript(const ReportInputs& in) {
    const std::string bands = (in.plots / ("depth_" + exactNumberText(*in.c.loads.rbegin()) + "t.dat")).string();
    return "set xlabel 'max vertical acceleration, low-passed at the resolved band (m/s^2)'\n"
           "set x2label 'resolved band (Hz)'\nset x2tics\nset xtics nomirror\n"
           "set ylabel 'depth (m)'\nset yrange [*:*] reverse\n" +
           plotLinesPerLoad(in, "depth_", 1, "3:") + ", '" + bands +
           "' using 4:1 axes x2y1 with linespoints dt 2 lc rgb 'gray' title 'resolved band (top axis)'\n";
}

void plotMaxima(const ReportInputs& in) {
    const std::string plots = in.plots.string();
    plotWithGnuplot(plots, "stress_vs_depth",
         "set xlabel 'max vertical stress (kPa)'\nset ylabel 'depth below bedding surface (m)'\n"
         "set yrange [*:*] reverse\n" + plotLinesPerLoad(in, "depth_", 1, "2:") + "\n");
    plotWithGnuplot(plots, "acceleration_vs_depth", accelerationVersusDepthScript(in));
    plotWithGnuplot(plots, "stress_vs_speed",
         "set xlabel 'speed (km/h)'\nset ylabel 'max stress at bedding surface (kPa)'\n" +
             plotLinesPerLoad(in, "speed_", 2, "1:") + "\n");
    const std::string band0 = bandRangeText(bandRange(in.c, kCentreline, 0.0));
    plotWithGnuplot(plots, "acceleration_vs_speed",
         "set xlabel 'speed (km/h)'\nset ylabel 'max acceleration at bedding surface (m/s^2)'\n"
         "set title 'low-passed at the resolved band" + (band0.empty() ? "" : " (" + band0 + ")") + "'\n" +
             plotLinesPerLoad(in, "speed_", 3, "1:") + "\n");
    plotWithGnuplot(plots, "coefficient_vs_speed",
         "set xlabel 'speed (km/h)'\nset ylabel 'dynamic stress coefficient (0 m)'\n" +
             plotLinesPerLoad(in, "speed_", 4, "1:") + "\n");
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
    cds << "set xlabel 'dynamic stress coefficient (" << exactNumberText(heaviest) << " t)'\nset ylabel 'depth (m)'\n"
        << "set yrange [*:*] reverse\n";
    int col = 2;
    bool first = true;
    for (double v : c.speeds) {
        if (v == in.reference) continue;
        cds << (first ? "plot " : ", ") << "'" << (in.plots / "coefficient_depth.dat").string() << "' using "
            << col++ << ":1 with linespoints title '" << num(v) << " km/h'";
        first = false;
    }
    if (!first) plotWithGnuplot(in.plots.string(), "coefficient_vs_depth", cds.str() + "\n");
}

// Time histories at 0, 0.7, 3.0, 9.0 m for the heaviest load at the fastest speed, read from
// that case's tables (CSV or HDF5, framework/api/result_tables.h) by the column names
// historyColumn() gives, and written beside the plots as plots/history_<quantity>.dat.
void plotHistories(const ReportInputs& in) {
    const double heaviest = *in.c.loads.rbegin();
    auto it = in.c.folderOf.find({heaviest, in.fastest});
    if (it == in.c.folderOf.end() || !hasResultTable(it->second, "histories")) return;
    const ResultTable table = readResultTable(it->second, "histories");
    const std::vector<double>& time = table.columns.front();
    for (const ProbeQuantity q : {ProbeQuantity::SigmaZZ, ProbeQuantity::Az}) {
        const bool stress = q == ProbeQuantity::SigmaZZ;
        const std::string name = stress ? "history_sigma_zz_kPa" : "history_az_m_s2";
        const std::string data = (in.plots / (name + ".dat")).string();
        std::ostringstream s;
        s << "set xlabel 'time (s)'\nset ylabel '"
          << (stress ? "vertical stress, compression positive (kPa)" : "vertical acceleration (m/s^2)")
          << "'\nset title '" << exactNumberText(heaviest) << " t, " << num(in.fastest) << " km/h, centreline"
          << (stress ? "" : "; unfiltered, beyond the resolved band") << "'\n";
        std::vector<const std::vector<double>*> columns;
        for (double d : {0.0, 0.7, 3.0, 9.0}) {
            const std::vector<double>* column = table.column(historyColumn(ProbeSpec{d, 0.0, -1.0, ""}, q));
            if (column == nullptr) continue;
            s << (columns.empty() ? "plot " : ", ") << "'" << data << "' using 1:" << columns.size() + 2
              << " with lines title '" << d << " m'";
            columns.push_back(column);
        }
        if (columns.empty()) continue;
        std::ostringstream rows;
        rows.precision(9);
        for (size_t r = 0; r < time.size(); ++r) {
            rows << time[r];
            for (const auto* column : columns) rows << ',' << (*column)[r];
            rows << '\n';
        }
        writeFileAtomically(data, rows.str());
        plotWithGnuplot(in.plots.string(), name, s.str() + "\n");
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
       << "Maxima under the track centreline (lateral 0 m) unless stated; mean over seeds (± the half-width "
          "of its 95 % confidence interval where there are two or more). "
       << "Static reference: " << num(in.reference) << " km/h (no irregularity).\n\n";
    writeResolvedBands(in, md);
    writeDepthProfiles(in, md);
    writeSpeedSweeps(in, md);
    writeStressCoefficients(in, md);
    writeStudyComparison(in, md);
    SpreadInputs spread;
    spread.referenceSpeed = in.reference;
    spread.fastest = in.fastest;
    spread.tables = in.tables;
    spread.plots = in.plots;
    spread.drawPlots = haveGnuplot();
    writeSeedSpread(results, spread, studyValues(), md);
    // Running safety, ride, stress state, the design-code checks and the settlement: the
    // framework's sections (framework/api/engineering_report.h), after the study's own.
    EngineeringReportOptions engineering;
    engineering.settlementFile = params.string(kSettlementInputKey);
    md << engineeringSections(results, outDir, engineering).markdown();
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
