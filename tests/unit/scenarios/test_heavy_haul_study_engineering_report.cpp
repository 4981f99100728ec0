// The engineering sections of heavy-haul-study's report.md (framework/api/engineering_report.h)
// on real output: the results sample (CTest fixture results_sample, tests/unit/framework:
// 30 t at 5 and 100 km/h, one wagon, tests/data/small-track.toml), whose `trackbed run` wrote
// report.md. Each section must be there and show the numbers of the summary.json they come from:
//  1. running safety: the 100 km/h case's max Y/Q, ΔQ/Q0 and ΣY with their limits and results,
//     the low-pass, and the resolved band of its probe at depth 0 on the centreline;
//  2. ride: the largest peak accelerations and record over the car-body points, n/a where the
//     summary has null (the sample's records are shorter than Sperling's 2 s);
//  3. stress state: σ1, σ1 − σ3, τ_oct, ε_zz, the rainflow range and count at every centreline
//     depth of the only case with a stress state;
//  4. design-code checks: the computed formation stress is the summary's σzz at depth 0, the
//     design stress 0.26 P (1 + 0.004 v) by hand;
//  5. settlement: without an input, the line saying how to get one; run again with
//     --set settlement=FILE (every case reused), the report has the settlement, its largest
//     plastic strain that of Li and Selig's formula for the summary's deviator at 0.7 m; a
//     missing file and a traffic share no case has stop the run with exit 2 before any case.
#include "cli_run.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using trackbed::testing::runCli;

namespace {

const fs::path kSweep = fs::path(RESULTS_SAMPLE_DIR) / "sweep";
const std::string kTrack = std::string(TRACKBED_TEST_DATA_DIR) + "/small-track.toml";

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

nlohmann::json readJson(const fs::path& p) {
    const std::string text = readText(p);
    if (text.empty()) {
        ADD_FAILURE() << p << " missing: run `ctest -R results_format_sample` first";
        return nlohmann::json::object();
    }
    return nlohmann::json::parse(text);
}

/// The text of the section under "## `title`" (to the next "## " heading); "" if there is none.
std::string section(const std::string& report, const std::string& title) {
    const std::string head = "\n## " + title + "\n";
    const size_t at = report.find(head);
    if (at == std::string::npos) return "";
    const size_t end = report.find("\n## ", at + head.size());
    return report.substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1);
}

/// The cells of the first table row in `text` whose first cell is `first`; empty if none.
std::vector<std::string> row(const std::string& text, const std::string& first) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("| ", 0) != 0) continue;
        std::vector<std::string> cells;
        size_t from = 2;
        for (size_t bar; (bar = line.find(" |", from)) != std::string::npos; from = bar + 3)
            cells.push_back(line.substr(from, bar - from));
        if (!cells.empty() && cells[0] == first) return cells;
    }
    return {};
}

/// The header cells of the table whose header row starts with `first`, and the cells of its
/// row whose first cell is `key`: the value under `column`.
std::string cell(const std::string& text, const std::string& first, const std::string& key, const std::string& column) {
    const std::vector<std::string> head = row(text, first), r = row(text, key);
    for (size_t i = 0; i < head.size() && i < r.size(); ++i)
        if (head[i] == column) return r[i];
    ADD_FAILURE() << "no cell " << key << " / " << column << " in\n" << text;
    return "";
}

double number(const std::string& text) {
    try {
        return std::stod(text);
    } catch (const std::exception&) {
        ADD_FAILURE() << "not a number: '" << text << "'";
        return NAN;
    }
}

// Printed with 4 significant digits: within half a unit of the 4th (5e-4 relative).
void near4(const std::string& text, double want) { EXPECT_NEAR(number(text), want, 5e-4 * std::abs(want)) << text; }

const nlohmann::json& probeAt(const nlohmann::json& summary, double depth) {
    for (const auto& p : summary["probes"])
        if (p["lateral_m"].get<double>() == 0.0 && p["depth_m"].get<double>() == depth) return p;
    ADD_FAILURE() << "no centreline probe at " << depth << " m";
    static const nlohmann::json none = nlohmann::json::object();
    return none;
}

std::string resultOf(const nlohmann::json& extreme) { return extreme["pass"].get<bool>() ? "pass" : "**fail**"; }

class EngineeringReport : public ::testing::Test {
protected:
    void SetUp() override {
        report = readText(kSweep / "report.md");
        dynamic = readJson(kSweep / "30t_100kmh_seed1" / "summary.json");
        ASSERT_FALSE(report.empty()) << kSweep / "report.md";
    }
    std::string report;
    nlohmann::json dynamic;
};

} // namespace

TEST_F(EngineeringReport, RunningSafetyShowsTheSummarysIndicesLimitsAndResults) {
    const std::string s = section(report, "Running safety");
    ASSERT_FALSE(s.empty()) << report;
    const nlohmann::json& safety = dynamic["safety"];
    // The only dynamic case is the worst: its id in bold.
    const std::string id = "**30t_100kmh_seed1**";
    const auto at = [&](const std::string& column) { return cell(s, "case", id, column); };
    near4(at("max Y/Q"), safety["max_Y_over_Q"]["value"].get<double>());
    near4(at("Y/Q limit"), safety["max_Y_over_Q"]["limit"].get<double>());
    EXPECT_EQ(at("Y/Q"), resultOf(safety["max_Y_over_Q"]));
    near4(at("max ΔQ/Q0"), safety["max_wheel_unloading_ratio"]["value"].get<double>());
    near4(at("ΔQ/Q0 limit"), safety["max_wheel_unloading_ratio"]["limit"].get<double>());
    EXPECT_EQ(at("ΔQ/Q0"), resultOf(safety["max_wheel_unloading_ratio"]));
    near4(at("max ΣY (kN)"), safety["max_sum_Y_kN"]["value"].get<double>());
    near4(at("ΣY limit (kN)"), safety["max_sum_Y_kN"]["limit"].get<double>());
    EXPECT_EQ(at("ΣY"), resultOf(safety["max_sum_Y_kN"]));
    near4(at("low-pass (Hz)"), safety["low_pass_Hz"].get<double>());
    near4(at("resolved band (Hz)"), probeAt(dynamic, 0.0)["resolved_band_Hz"].get<double>());
    EXPECT_NE(s.find("`" + safety["standard"].get<std::string>() + "`"), std::string::npos) << s;
    EXPECT_NE(s.find("Closest to its limit: " + id), std::string::npos) << s;
    // The quasi-static reference has no safety: no row.
    EXPECT_TRUE(row(s, "30t_5kmh").empty()) << s;
}

TEST_F(EngineeringReport, RideShowsTheLargestOverTheCarBodyPoints) {
    const std::string s = section(report, "Ride");
    ASSERT_FALSE(s.empty()) << report;
    const nlohmann::json& points = dynamic["ride"]["points"];
    ASSERT_GE(points.size(), 2u);
    double peakZ = 0.0, peakY = 0.0, record = 0.0;
    bool sperling = false;
    for (const auto& p : points) {
        peakZ = std::max(peakZ, p["max_az_m_s2"].get<double>());
        peakY = std::max(peakY, p["max_ay_m_s2"].get<double>());
        record = std::max(record, p["record_s"].get<double>());
        sperling = sperling || !p["sperling_vertical"].is_null();
    }
    const auto at = [&](const std::string& column) { return cell(s, "case", "30t_100kmh_seed1", column); };
    near4(at("peak vertical (m/s²)"), peakZ); // the number before any "(beyond band)"
    near4(at("peak lateral (m/s²)"), peakY);
    near4(at("longest record (s)"), record);
    near4(at("resolved band (Hz)"), probeAt(dynamic, 0.0)["resolved_band_Hz"].get<double>());
    // The peaks are unfiltered: beyond the 20 Hz band the small track states.
    EXPECT_NE(at("peak vertical (m/s²)").find("(beyond band)"), std::string::npos);
    if (!sperling) {
        EXPECT_EQ(at("Wz vertical"), "n/a");
        EXPECT_EQ(at("Cc_z (m/s²)"), "n/a");
        EXPECT_NE(s.find("n/a: every record is shorter"), std::string::npos) << s;
    }
}

TEST_F(EngineeringReport, StressStateByDepthIsTheSummarysAtEveryCentrelineProbe) {
    const std::string s = section(report, "Stress state at the probes");
    ASSERT_FALSE(s.empty()) << report;
    EXPECT_NE(s.find("### Under the centreline by depth: 30t_100kmh_seed1"), std::string::npos) << s;
    const std::string byDepth = s.substr(0, s.find("### At the shallowest"));
    size_t depths = 0;
    for (const auto& p : dynamic["probes"]) {
        if (p["lateral_m"].get<double>() != 0.0) continue;
        const nlohmann::json& st = p["stress_state"];
        char d[32];
        std::snprintf(d, sizeof d, "%.3g", p["depth_m"].get<double>());
        SCOPED_TRACE(d);
        const auto at = [&](const std::string& column) { return cell(byDepth, "depth (m)", d, column); };
        near4(at("max σ1 (kPa)"), st["max_sigma_1_kPa"].get<double>());
        near4(at("max σ1 − σ3 (kPa)"), st["max_deviator_kPa"].get<double>());
        near4(at("max τ_oct (kPa)"), st["max_octahedral_shear_kPa"].get<double>());
        near4(at("max ε_zz (10⁻⁶)"), st["max_strain_zz"].get<double>() * 1e6);
        near4(at("rainflow max range (kPa)"), st["rainflow_max_range_kPa"].get<double>());
        near4(at("rainflow cycles"), st["rainflow_cycles"].get<double>());
        ++depths;
    }
    EXPECT_GT(depths, 3u);
    // The shallowest centreline probe of the case, in the table of every case.
    const std::string surface = s.substr(s.find("### At the shallowest"));
    near4(cell(surface, "case", "30t_100kmh_seed1", "max σ1 − σ3 (kPa)"),
          probeAt(dynamic, 0.0)["stress_state"]["max_deviator_kPa"].get<double>());
}

TEST_F(EngineeringReport, DesignCodeChecksCompareTheSummarysFormationStress) {
    const std::string s = section(report, "Design-code checks");
    ASSERT_FALSE(s.empty()) << report;
    EXPECT_EQ(s.find("were not made"), std::string::npos) << s;
    for (const char* heading : {"### Design dynamic stress", "### Subgrade-bed depth", "### AREMA", "### Eisenmann"})
        EXPECT_NE(s.find(heading), std::string::npos) << heading;
    const double surface = probeAt(dynamic, 0.0)["max_sigma_zz_kPa"].get<double>();
    const double design = 0.26 * 30 * 9.81 * (1 + 0.004 * 100);
    // Two decimals in the checks' tables: half a unit of the second.
    EXPECT_NEAR(number(cell(s, "case", "30t_100kmh_seed1", "computed kPa")), surface, 0.005 + 1e-12);
    EXPECT_NEAR(number(cell(s, "case", "30t_100kmh_seed1", "design kPa")), design, 0.005 + 1e-12);
    EXPECT_EQ(s.find("### Settlement"), std::string::npos) << "the settlement has its own section";
}

TEST_F(EngineeringReport, WithoutASettlementInputTheReportSaysHowToGetOne) {
    const std::string s = section(report, "Settlement over the design life");
    ASSERT_FALSE(s.empty()) << report;
    EXPECT_NE(s.find("This run names no settlement input"), std::string::npos) << s;
    EXPECT_NE(s.find("--settlement FILE"), std::string::npos) << s;
    EXPECT_NE(s.find("--set settlement=FILE"), std::string::npos) << s;
}

namespace {

const char* const kTraffic = R"(
[traffic]
mgt_per_year = 60
years = 20
[[traffic.mix]]
axle_load_t = 30
speed_kmh = 100
share = 1.0
[layers.bedding_underlayer]
soil = "CL"
compressive_strength_kPa = 150
[layers.subgrade_body]
soil = "CH"
compressive_strength_kPa = 90
)";

fs::path scratch() { return fs::path(TRACKBED_SCRATCH_DIR) / "engineering-report"; }

std::string writeScratch(const std::string& name, const std::string& text) {
    fs::create_directories(scratch());
    std::ofstream(scratch() / name) << text;
    return (scratch() / name).string();
}

/// The results sample's sweep as make_results_sample.py runs it, into `out`, with `extra`.
std::string sampleRun(const fs::path& out, const std::string& extra) {
    return "run heavy-haul-study --quiet --jobs 1 --set cars=1 --set axle_loads=30 --set speeds=100 --set track='" +
           kTrack + "' --cache '" + (fs::path(RESULTS_SAMPLE_DIR) / "cache").string() + "' --out '" + out.string() +
           "' " + extra;
}

} // namespace

TEST(EngineeringReportSettlement, ASettlementInputOfTheRunPutsTheSettlementInTheReport) {
    const fs::path out = scratch() / "sweep";
    fs::remove_all(out);
    fs::create_directories(scratch());
    fs::copy(kSweep, out, fs::copy_options::recursive);
    const std::string input = writeScratch("traffic.toml", kTraffic);
    const std::string caseSummary = readText(out / "30t_100kmh_seed1" / "summary.json");
    const auto run = runCli(TRACKBED_CLI, sampleRun(out, "--set settlement='" + input + "'"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    // The cases were reused: only the report is new.
    EXPECT_EQ(readText(out / "30t_100kmh_seed1" / "summary.json"), caseSummary);

    const std::string s = section(readText(out / "report.md"), "Settlement over the design life");
    ASSERT_FALSE(s.empty());
    EXPECT_EQ(s.find("not computed"), std::string::npos) << s;
    EXPECT_NE(s.find(input), std::string::npos) << s;
    // The largest plastic strain on the centreline is at the top of the underlayer (0.7 m, CL,
    // σ_s 150 kPa; docs/settlement.md worked example): 1.1 (σ_d / 150)² N^0.16 with σ_d the
    // summary's deviator and N = 60 · 20 · 10⁶ / 30 = 4·10⁷ axle passes.
    const nlohmann::json dynamic = readJson(out / "30t_100kmh_seed1" / "summary.json");
    const double sigma = probeAt(dynamic, 0.7)["stress_state"]["max_deviator_kPa"].get<double>();
    const double strain = 1.1 * std::pow(sigma / 150.0, 2.0) * std::pow(4e7, 0.16);
    const std::vector<std::string> centre = row(s, "centreline");
    ASSERT_GE(centre.size(), 6u) << s;
    // Four decimals of percent in the table: half a unit of the fourth.
    EXPECT_NEAR(number(centre[4]), strain, 5e-5 + 1e-12) << s;
    EXPECT_EQ(number(centre[5]), 0.7) << s;
    // The settlement, as `trackbed check --settlement` gives it (three decimals, mm).
    const auto check = runCli(TRACKBED_CLI, "check '" + out.string() + "' --json --code tb10001 --settlement '" + input + "'");
    ASSERT_EQ(check.exitCode, 0) << check.output;
    const nlohmann::json lines = nlohmann::json::parse(check.output)["settlement"]["lines"];
    EXPECT_NEAR(number(centre[1]), lines[0]["settlement_mm"].get<double>(), 5e-4 + 1e-12) << s;
    EXPECT_EQ(centre[3], lines[0]["settlement_pass"].get<bool>() ? "pass" : "fail");
}

TEST(EngineeringReportSettlement, ABadSettlementInputStopsTheRunBeforeAnyCase) {
    const fs::path out = scratch() / "refused";
    fs::remove_all(out);
    auto run = runCli(TRACKBED_CLI, sampleRun(out, "--set settlement=/nonexistent/traffic.toml"));
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("scenario parameters: settlement = \"/nonexistent/traffic.toml\": expected an existing "
                              "settlement input file"),
              std::string::npos)
        << run.output;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written";

    std::string text = kTraffic;
    text.replace(text.find("speed_kmh = 100"), 15, "speed_kmh = 60");
    const std::string noCase = writeScratch("no-case.toml", text);
    run = runCli(TRACKBED_CLI, sampleRun(out, "--set settlement='" + noCase + "'"));
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find(noCase), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("axle_load_t = 30 t at 60 km/h: expected the axle load and speed of a case the run "
                              "makes: 30 t at 5 km/h, 30 t at 100 km/h"),
              std::string::npos)
        << run.output;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written";
}
