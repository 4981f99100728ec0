// heavy-haul-study's report finds the study's tables (reference/*.csv) beside the plugin it is
// in: copied there in the build tree, installed there with the plugin. The plugin is loaded
// from STUDY_PLUGIN_DIR (the build tree) or, when TRACKBED_TEST_STUDY_PLUGIN_DIR is set, from
// that folder. Two made-up finished cases (30 t at 5 and 100 km/h) go in; the comparison
// table must come out with the values of the study's table: the source tree's, or the one
// TRACKBED_TEST_STUDY_REFERENCE names. tests/unit/plugin/out_of_tree_test.cmake sets both to
// an installed tree whose table it has replaced by made-up values, so that only a plugin
// reading its installed tables (not the source tree's) passes.
//
// The resolved band: made-up cases whose every acceleration maximum (resolved, unfiltered,
// 50 Hz, 100 Hz) and band differ, so a swapped or missing column changes what a named column
// holds; the tables must carry the resolved maximum, its band beside it, and flag the
// fixed-band maxima that reach beyond the band.
#include "framework/api/scenario.h"
#include "framework/plugin/plugin_host.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace trackbed;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The first data row of a CSV whose comment lines start with '#', after its header.
std::vector<std::string> firstDataRow(const fs::path& path) {
    std::ifstream in(path);
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header) {
            header = false;
            continue;
        }
        std::vector<std::string> cells;
        std::istringstream ls(line);
        for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
        return cells;
    }
    return {};
}

// A CSV (comment lines start with '#') as its header and rows.
struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    size_t column(const std::string& name) const {
        for (size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return i;
        ADD_FAILURE() << "no column " << name;
        return header.size();
    }
    /// The cell in `name` of the first row whose `keyColumns` hold `keys`; "<missing>" if none.
    std::string cell(const std::vector<std::string>& keyColumns, const std::vector<std::string>& keys,
                     const std::string& name) const {
        const size_t c = column(name);
        for (const auto& r : rows) {
            bool match = true;
            for (size_t k = 0; k < keys.size(); ++k) {
                const size_t kc = column(keyColumns[k]);
                match = match && kc < r.size() && r[kc] == keys[k];
            }
            if (match) return c < r.size() ? r[c] : "<missing>";
        }
        ADD_FAILURE() << "no row with " << keys[0];
        return "<missing>";
    }
};

CsvTable readCsvTable(const fs::path& path) {
    CsvTable t;
    std::ifstream in(path);
    EXPECT_TRUE(in.good()) << path;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells;
        std::istringstream ls(line);
        for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
        if (line.back() == ',') cells.push_back("");
        if (t.header.empty())
            t.header = cells;
        else
            t.rows.push_back(cells);
    }
    return t;
}

double number(const std::string& text) {
    try {
        return std::stod(text);
    } catch (const std::exception&) {
        ADD_FAILURE() << "not a number: '" << text << "'";
        return NAN;
    }
}

// The heavy-haul-study plugin, from the build tree or TRACKBED_TEST_STUDY_PLUGIN_DIR.
std::unique_ptr<Scenario> loadStudy(PluginHost& host) {
    const char* dirOverride = std::getenv("TRACKBED_TEST_STUDY_PLUGIN_DIR");
    const std::string pluginDir = dirOverride != nullptr ? dirOverride : STUDY_PLUGIN_DIR;
    host.loadAll({SearchDir{pluginDir, "test", true}});
    return host.registry().makeScenario("heavy-haul-study");
}

CaseResult finishedCase(double speedKmh, double depth, double sigmaKPa) {
    CaseResult r;
    r.ok = true;
    r.folder = "/nonexistent/case-folder"; // no histories: the report skips their plot
    r.summary.axleLoadT = 30;
    r.summary.speedKmh = speedKmh;
    ProbeResult p;
    p.probe.depth = depth;
    p.probe.lateral = 0.0;
    p.maxSigmaZZ = 1e3 * sigmaKPa;
    p.maxAz = 1.5;
    r.summary.probes.push_back(p);
    return r;
}

// The study's 30 t, 100 km/h depth table: TRACKBED_TEST_STUDY_REFERENCE if set (the installed
// copy, for the out-of-tree run), else the source tree's.
bool studyTableOverridden() { return std::getenv("TRACKBED_TEST_STUDY_REFERENCE") != nullptr; }

fs::path studyDepthTable() {
    const char* tableOverride = std::getenv("TRACKBED_TEST_STUDY_REFERENCE");
    return tableOverride != nullptr
               ? fs::path(tableOverride)
               : fs::path(TRACKBED_SOURCE_DIR) / "scenarios/heavy-haul-study/reference/depth_profile_30t_100kmh.csv";
}

} // namespace

TEST(HeavyHaulStudyReport, FindsTheStudysTablesBesideThePlugin) {
    PluginHost host;
    std::unique_ptr<Scenario> study = loadStudy(host);
    ParameterSet params(study->parameters());

    const fs::path sourceTable = studyDepthTable();
    const std::vector<std::string> studyRow = firstDataRow(sourceTable);
    ASSERT_GE(studyRow.size(), 2u) << sourceTable;
    const double depth = std::stod(studyRow[0]);
    const double studyStress = std::stod(studyRow[1]);

    const fs::path out = fs::path(TRACKBED_BINARY_DIR) / "tests/unit/scenarios" /
                         (studyTableOverridden() ? "study_report_installed" : "study_report_build_tree");
    fs::remove_all(out);
    fs::create_directories(out);
    study->report(params, {finishedCase(5, depth, 20.0), finishedCase(100, depth, 40.0)}, out.string());

    const std::string report = readText(out / "report.md");
    EXPECT_EQ(report.find("were not found"), std::string::npos) << report;
    const fs::path table = out / "tables/compare_study_depth_30t_100kmh.csv";
    ASSERT_TRUE(fs::exists(table)) << "no comparison with the study in " << out << ":\n" << report;
    const std::vector<std::string> row = firstDataRow(table);
    ASSERT_GE(row.size(), 3u) << table;
    EXPECT_EQ(row[0], studyRow[0]);
    // The report prints 4 significant digits: the study's value to half a unit of the 4th.
    EXPECT_NEAR(std::stod(row[1]), studyStress, 5e-4 * std::abs(studyStress));
    EXPECT_NEAR(std::stod(row[2]), 40.0, 1e-9);
}

namespace {

ProbeResult probeAt(double depth, double sigmaKPa, double az, double az50, double az100, double resolved,
                    double bandHz) {
    ProbeResult p;
    p.probe.depth = depth;
    p.probe.lateral = 0.0;
    p.maxSigmaZZ = 1e3 * sigmaKPa;
    p.maxAz = az;
    if (std::isfinite(az50)) p.maxAzLowPass = {{100.0, az100}, {50.0, az50}};
    p.maxAzResolved = resolved;
    p.resolvedBandHz = bandHz;
    return p;
}

CaseResult caseWith(double speedKmh, std::vector<ProbeResult> probes) {
    CaseResult r;
    r.ok = true;
    r.folder = "/nonexistent/case-folder";
    r.summary.axleLoadT = 30;
    r.summary.speedKmh = speedKmh;
    r.summary.probes = std::move(probes);
    return r;
}

std::vector<std::string> markdownLines(const fs::path& path) {
    std::vector<std::string> lines;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

bool hasLine(const std::vector<std::string>& lines, const std::string& line) {
    for (const auto& l : lines)
        if (l == line) return true;
    return false;
}

} // namespace

TEST(HeavyHaulStudyReport, ResolvedMaximumWithItsBandAndBeyondBandMarked) {
    PluginHost host;
    std::unique_ptr<Scenario> study = loadStudy(host);
    ParameterSet params(study->parameters());
    const fs::path studyTable = studyDepthTable();
    const std::string studyDepth = firstDataRow(studyTable).at(0); // the study's first depth, 0.00
    const double d0 = std::stod(studyDepth);
    ASSERT_EQ(d0, 0.0) << studyTable;

    // 0 m: band 50 Hz, so the 50 Hz maximum is inside it and the 100 Hz and unfiltered ones
    // beyond; 3 m: band 6.6 Hz, every fixed band beyond. The 5 km/h reference is quasi-static:
    // a band but no resolved maximum.
    const fs::path out = fs::path(TRACKBED_BINARY_DIR) / "tests/unit/scenarios" /
                         (studyTableOverridden() ? "study_report_band_installed" : "study_report_band");
    fs::remove_all(out);
    fs::create_directories(out);
    study->report(params,
                  {caseWith(5, {probeAt(d0, 20, 0, NAN, NAN, NAN, 50), probeAt(3, 8, 0, NAN, NAN, NAN, 6.6)}),
                   caseWith(100, {probeAt(d0, 40, 4.0, 1.5, 2.0, 1.2, 50), probeAt(3, 15, 1.3, 0.5, 0.9, 0.08, 6.6)})},
                  out.string());
    const fs::path tables = out / "tables";
    // Values are printed with 4 significant digits: within half a unit of the 4th (5e-4
    // relative); ratios with 3 (5e-3 relative).
    const auto near4 = [](const std::string& text, double want) { EXPECT_NEAR(number(text), want, 5e-4 * want) << text; };

    // Depth profile: the resolved maximum, its band in the next column, the flags.
    const CsvTable depth = readCsvTable(tables / "depth_profile_100kmh_centreline.csv");
    EXPECT_EQ(depth.column("30t_resolved_band_Hz"), depth.column("30t_acceleration_resolved_m_s2") + 1);
    const auto at = [&](const std::string& d, const std::string& col) { return depth.cell({"depth_m"}, {d}, col); };
    near4(at("0", "30t_acceleration_resolved_m_s2"), 1.2);
    near4(at("0", "30t_resolved_band_Hz"), 50);
    near4(at("0", "30t_acceleration_unfiltered_m_s2"), 4.0);
    near4(at("0", "30t_acceleration_50Hz_m_s2"), 1.5);
    near4(at("0", "30t_acceleration_100Hz_m_s2"), 2.0);
    EXPECT_EQ(at("0", "30t_acceleration_unfiltered_beyond_band"), "true");
    EXPECT_EQ(at("0", "30t_acceleration_50Hz_beyond_band"), "false");
    EXPECT_EQ(at("0", "30t_acceleration_100Hz_beyond_band"), "true");
    near4(at("3", "30t_acceleration_resolved_m_s2"), 0.08);
    near4(at("3", "30t_resolved_band_Hz"), 6.6);
    EXPECT_EQ(at("3", "30t_acceleration_50Hz_beyond_band"), "true");
    near4(at("3", "30t_stress_kPa"), 15);
    // … and in Markdown the flags as marks on the values they flag.
    const auto md = markdownLines(tables / "depth_profile_100kmh_centreline.md");
    EXPECT_TRUE(hasLine(md, "| 0 | 40 | 1.2 | 50 | 4 (beyond band) | 1.5 | 2 (beyond band) |"));
    EXPECT_TRUE(hasLine(md, "| 3 | 15 | 0.08 | 6.6 | 1.3 (beyond band) | 0.5 (beyond band) | 0.9 (beyond band) |"));

    // Speed sweep: one row per quantity and depth, the band and the flag per row.
    const CsvTable sweep = readCsvTable(tables / "speed_sweep_30t.csv");
    const auto row = [&](const std::string& q, const std::string& d, const std::string& col) {
        return sweep.cell({"quantity", "depth_m"}, {q, d}, col);
    };
    near4(row("acceleration_resolved", "3", "v100"), 0.08);
    near4(row("acceleration_resolved", "3", "resolved_band_Hz"), 6.6);
    EXPECT_EQ(row("acceleration_resolved", "3", "beyond_band"), "false");
    EXPECT_EQ(row("acceleration_resolved", "3", "v5"), ""); // the quasi-static reference
    near4(row("acceleration_unfiltered", "0", "v100"), 4.0);
    EXPECT_EQ(row("acceleration_unfiltered", "0", "beyond_band"), "true");
    EXPECT_EQ(row("acceleration_50Hz", "0", "beyond_band"), "false");
    EXPECT_EQ(row("acceleration_50Hz", "3", "beyond_band"), "true");
    near4(row("acceleration_100Hz", "3", "v100"), 0.9);
    near4(row("stress", "3", "v5"), 8);

    // Beside the study: the resolved maximum, its band, the ratio of the resolved maximum.
    const CsvTable byDepth = readCsvTable(tables / "compare_study_depth_30t_100kmh.csv");
    const auto cmp = [&](const std::string& col) { return byDepth.cell({"depth_m"}, {studyDepth}, col); };
    near4(cmp("acc_trackbed_resolved_m_s2"), 1.2);
    near4(cmp("resolved_band_Hz"), 50);
    const double studyAcc = number(cmp("acc_study_m_s2"));
    EXPECT_NEAR(number(cmp("acc_resolved_ratio")), 1.2 / studyAcc, 5e-3 * 1.2 / studyAcc);
    near4(cmp("acc_trackbed_unfiltered_m_s2"), 4.0);
    EXPECT_EQ(cmp("acc_trackbed_unfiltered_beyond_band"), "true");
    const CsvTable bySpeed = readCsvTable(tables / "compare_study_speed_30t.csv");
    const auto spd = [&](const std::string& col) {
        return bySpeed.cell({"quantity", "depth_m", "speed_kmh"}, {"acceleration", "3", "100"}, col);
    };
    near4(spd("trackbed"), 0.08);
    near4(spd("resolved_band_Hz"), 6.6);
    near4(spd("trackbed_unfiltered"), 1.3);
    EXPECT_EQ(spd("trackbed_unfiltered_beyond_band"), "true");

    // The report says the band at each depth.
    const std::string report = readText(out / "report.md");
    EXPECT_NE(report.find("- centreline: 50 Hz at 0 m; 6.6 Hz at 3 m."), std::string::npos) << report;
}

namespace {

CaseResult seedCase(double speedKmh, double sigma0, double resolved0, double sigma3) {
    return caseWith(speedKmh, {probeAt(0.0, sigma0, 2 * resolved0, NAN, NAN, resolved0, 50),
                               probeAt(3.0, sigma3, 0.3, NAN, NAN, 0.1, 6.6)});
}

} // namespace

TEST(HeavyHaulStudyReport, ThreeSeedsGiveMeanPlusMinusIntervalAndTheSpread) {
    PluginHost host;
    std::unique_ptr<Scenario> study = loadStudy(host);
    ParameterSet params(study->parameters());
    const fs::path out = fs::path(TRACKBED_BINARY_DIR) / "tests/unit/scenarios" /
                         (studyTableOverridden() ? "study_report_seeds_installed" : "study_report_seeds");
    fs::remove_all(out);
    fs::create_directories(out);
    // Three seeds at 100 km/h: stress at 0 m 40, 44, 48 kPa (mean 44, sd 4), resolved
    // acceleration 1.0, 1.2, 1.4 m/s² (mean 1.2, sd 0.2). Half-widths t_{0.975, 2} sd / √3 with
    // t_{0.975, 2} = 4.3027: 9.937 kPa and 0.4968 m/s².
    study->report(params,
                  {caseWith(5, {probeAt(0.0, 20, 0, NAN, NAN, NAN, 50), probeAt(3.0, 8, 0, NAN, NAN, NAN, 6.6)}),
                   seedCase(100, 40, 1.0, 15), seedCase(100, 44, 1.2, 15), seedCase(100, 48, 1.4, 15)},
                  out.string());
    const fs::path tables = out / "tables";
    const auto near4 = [](const std::string& text, double want) { EXPECT_NEAR(number(text), want, 5e-4 * want) << text; };

    // The CSV keeps the mean; Markdown adds the interval (2 significant digits).
    const CsvTable depth = readCsvTable(tables / "depth_profile_100kmh_centreline.csv");
    near4(depth.cell({"depth_m"}, {"0"}, "30t_stress_kPa"), 44);
    near4(depth.cell({"depth_m"}, {"0"}, "30t_acceleration_resolved_m_s2"), 1.2);
    const auto md = markdownLines(tables / "depth_profile_100kmh_centreline.md");
    // Equal values at 3 m: an interval of exactly 0.
    EXPECT_TRUE(hasLine(md, "| 0 | 44 ± 9.9 | 1.2 ± 0.5 | 50 | 2.4 ± 0.99 (beyond band) |  |  |"));
    EXPECT_TRUE(hasLine(md, "| 3 | 15 ± 0 | 0.1 ± 0 | 6.6 | 0.3 ± 0 (beyond band) |  |  |"));

    // The spread: every statistic of the 0 m stress, by hand. Percentiles of 40, 44, 48 with
    // h = 2p: p5 = 40 + 0.1·4, p95 = 44 + 0.9·4, p99.7 = 44 + 0.994·4.
    const CsvTable spread = readCsvTable(tables / "seed_spread_30t.csv");
    const auto cell = [&](const std::string& q, const std::string& d, const std::string& col) {
        return spread.cell({"speed_kmh", "depth_m", "quantity"}, {"100", d, q}, col);
    };
    EXPECT_EQ(cell("stress", "0", "seeds"), "3");
    near4(cell("stress", "0", "mean"), 44);
    near4(cell("stress", "0", "sd"), 4);
    near4(cell("stress", "0", "ci95_low"), 44 - 9.9366);
    near4(cell("stress", "0", "ci95_high"), 44 + 9.9366);
    near4(cell("stress", "0", "p5"), 40.4);
    near4(cell("stress", "0", "p50"), 44);
    near4(cell("stress", "0", "p95"), 47.6);
    near4(cell("stress", "0", "p99_7"), 47.976);
    near4(cell("acceleration_resolved", "0", "ci95_high"), 1.2 + 0.49683);
    EXPECT_EQ(cell("acceleration_resolved", "0", "beyond_band"), "false");
    EXPECT_EQ(cell("acceleration_unfiltered", "0", "beyond_band"), "true");
    EXPECT_EQ(cell("stress", "3", "sd"), "0");
    const std::string report = readText(out / "report.md");
    EXPECT_NE(report.find("## Spread over seeds"), std::string::npos) << report;
    EXPECT_NE(report.find("| 30 | 100 | 3 | 44 ± 9.9 | 4 | 40.4 | 44 | 47.6 | 47.98 | 1.2 ± 0.5 |"), std::string::npos)
        << report;
    // The box plots, from three seeds on (gnuplot draws them when it is installed).
    if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
        for (const char* plot : {"spread_stress_vs_speed_30t", "spread_acceleration_vs_speed_30t",
                                 "spread_stress_vs_depth_30t", "spread_acceleration_vs_depth_30t"}) {
            EXPECT_TRUE(fs::exists(out / "plots" / (std::string(plot) + ".png"))) << plot;
            EXPECT_TRUE(fs::exists(out / "plots" / (std::string(plot) + ".svg"))) << plot;
        }
        // Block 0: x, smallest, 25th, 50th, 75th percentile (h = 2p: 40 + 0.5·4, 44 + 0.5·4), largest,
        // mean; block 1: the seeds.
        EXPECT_EQ(readText(out / "plots/spread_stress_vs_speed_30t.dat"),
                  "100,40,42,44,46,48,44\n\n\n100,40\n100,44\n100,48\n");
    }

    // One seed: no interval, no spread.
    const fs::path single = out.string() + "_one_seed";
    fs::remove_all(single);
    fs::create_directories(single);
    study->report(params, {caseWith(5, {probeAt(0.0, 20, 0, NAN, NAN, NAN, 50)}), seedCase(100, 40, 1.0, 15)},
                  single.string());
    EXPECT_FALSE(fs::exists(single / "tables/seed_spread_30t.csv"));
    EXPECT_EQ(readText(single / "report.md").find(" ± "), std::string::npos);
}

namespace {

// A dynamic case with running safety, ride and a stress state at 0 and 3 m under the centreline.
// `bandHz` is the resolved band of its probes; Q and Y were low-passed at 20 Hz.
CaseResult engineeringCase(const std::string& id, double speed, double yq, double dq, double sumYkN, double bandHz,
                           std::vector<double> wz, double deviator0, double deviator3) {
    CaseResult r = caseWith(speed, {probeAt(0.0, 40, 3, 1, 2, 1, bandHz), probeAt(3.0, 15, 1, 0.5, 0.8, 0.2, bandHz)});
    r.summary.id = id;
    for (ProbeResult& p : r.summary.probes) {
        const bool top = p.probe.depth == 0.0;
        p.maxDeviator = 1e3 * (top ? deviator0 : deviator3);
        p.maxMajorPrincipal = 0.9 * p.maxDeviator;
        p.maxOctahedralShear = 0.4 * p.maxDeviator;
        p.maxStrainZZ = top ? 2.5e-4 : 1e-4;
        p.rainflowMaxRange = p.maxDeviator;
        p.rainflowCycles = top ? 12.5 : 8;
    }
    RunningSafetySummary s;
    s.standard = "en14363";
    s.lateralForces = "made-up creep forces";
    s.zoneEnd = 12.0;
    s.lowPassHz = 20.0;
    s.windowLength = 2.0;
    s.windowStep = 0.5;
    s.prudhommeAlpha = 0.85;
    s.maxYOverQ = {yq, 0.8, yq <= 0.8, 1, "left", 1.0, 6.0};
    s.maxWheelUnloadingRatio = {dq, 0.6, dq <= 0.6, 2, "right", 1.1, 7.0};
    s.maxSumY = {1e3 * sumYkN, 91885.0, 1e3 * sumYkN <= 91885.0, 3, "", 1.2, 8.0};
    r.summary.safety = s;
    RideSummary ride;
    ride.sperlingLowHz = 0.5;
    ride.sperlingHighHz = 30.0;
    for (double w : wz) {
        RidePoint p;
        p.recordLength = 2.5;
        p.maxAbsVertical = 1.2;
        p.maxAbsLateral = 0.4;
        p.sperlingVertical = w;
        p.sperlingLateral = w / 2;
        ride.points.push_back(p);
    }
    r.summary.ride = ride;
    return r;
}

} // namespace

// The framework's engineering sections in the study's report.md (framework/api/engineering_report.h):
// each case's values, the worst case in bold, a failed limit marked, values whose band reaches
// beyond the resolved band marked; the checks that need a sweep summary say why they were not made.
TEST(HeavyHaulStudyReport, EngineeringSectionsShowEachCaseTheWorstAndTheBands) {
    PluginHost host;
    std::unique_ptr<Scenario> study = loadStudy(host);
    ParameterSet params(study->parameters());
    const fs::path out = fs::path(TRACKBED_BINARY_DIR) / "tests/unit/scenarios" /
                         (studyTableOverridden() ? "study_report_engineering_installed" : "study_report_engineering");
    fs::remove_all(out);
    fs::create_directories(out);
    // 60 km/h: ΔQ/Q0 0.7 against 0.6 (117 % of the limit: the worst), band 20 Hz (the 20 Hz
    // low-pass is inside it); 100 km/h: band 10 Hz, so its forces' 20 Hz band is beyond it.
    study->report(params,
                  {caseWith(5, {probeAt(0.0, 20, 0, NAN, NAN, NAN, 20), probeAt(3.0, 8, 0, NAN, NAN, NAN, 20)}),
                   engineeringCase("30t_60kmh_seed1", 60, 0.1, 0.7, 20, 20, {2.5, 2.8}, 30, 10),
                   engineeringCase("30t_100kmh_seed1", 100, 0.3, 0.2, 50, 10, {NAN, NAN}, 45, 12)},
                  out.string());
    const auto lines = markdownLines(out / "report.md");
    const std::string report = readText(out / "report.md");
    // case, load, speed, Y/Q, limit, result, ΔQ/Q0, limit, result, ΣY, limit, result, low-pass, band
    EXPECT_TRUE(hasLine(lines, "| **30t_60kmh_seed1** | 30 | 60 | 0.1 | 0.8 | pass | 0.7 | 0.6 | **fail** | 20 | "
                               "91.89 | pass | 20 | 20 |"))
        << report;
    EXPECT_TRUE(hasLine(lines, "| 30t_100kmh_seed1 | 30 | 100 | 0.3 (beyond band) | 0.8 | pass | 0.2 (beyond band) | "
                               "0.6 | pass | 50 (beyond band) | 91.89 | pass | 20 | 10 |"))
        << report;
    EXPECT_NE(report.find("Closest to its limit: **30t_60kmh_seed1** (30 t, 60 km/h), ΔQ/Q0 0.7 against 0.6 (117 % "
                          "of the limit, **fail**) at wheelset 2 right"),
              std::string::npos)
        << report;
    // Ride: the largest Wz over the points; Sperling's 30 Hz beyond either band; n/a for none.
    EXPECT_TRUE(hasLine(lines, "| 30t_60kmh_seed1 | 30 | 60 | 2.5 | 1.2 (beyond band) | 0.4 (beyond band) | "
                               "2.8 (beyond band) | 1.4 (beyond band) | n/a | n/a | 20 |"))
        << report;
    EXPECT_TRUE(hasLine(lines, "| 30t_100kmh_seed1 | 30 | 100 | 2.5 | 1.2 (beyond band) | 0.4 (beyond band) | n/a | "
                               "n/a | n/a | n/a | 10 |"))
        << report;
    // Stress state: by depth for the case with the largest deviator (45 kPa at 100 km/h).
    EXPECT_NE(report.find("### Under the centreline by depth: 30t_100kmh_seed1 (30 t, 100 km/h)"), std::string::npos)
        << report;
    EXPECT_TRUE(hasLine(lines, "| 3 | 10.8 | 12 | 4.8 | 100 | 12 | 8 |")) << report;
    EXPECT_TRUE(hasLine(lines, "| 30t_60kmh_seed1 | 30 | 60 | 0 | 27 | 30 | 12 | 250 | 30 | 12.5 |")) << report;
    // No sweep summary in this folder: the checks say why they were not made.
    const size_t checks = report.find("## Design-code checks");
    ASSERT_NE(checks, std::string::npos) << report;
    EXPECT_NE(report.find("were not made: " + (out / "summary.json").string(), checks), std::string::npos) << report;
    EXPECT_NE(report.find("## Settlement over the design life\n\nThis run names no settlement input"), std::string::npos)
        << report;
}
