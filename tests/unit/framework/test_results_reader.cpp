// The results format (docs/results-format.md) on real output: the sample sweeps that
// make_results_sample.py writes (CTest fixture results_sample: heavy-haul-study on the small
// test track, one wagon, 5 km/h quasi-static and 100 km/h dynamic, and a sweep with one
// failed case) read back the way a scenario's report reads them.
//  1. Every finished case's summary.json is read by caseSummaryFromJson, and written again
//     it is the same file: the typed reader drops nothing the writer wrote.
//  2. A sweep entry is its case summary with status "ok", without wall_time_s and timing; a
//     failed entry holds id, axle_load_t, speed_kmh, status and error only.
//  3. The columns of histories.csv and wheel_loads.csv are the names historyColumn() and
//     wheelLoadColumn() give, in the order of the summary's probes and of the wheelsets.
//  4. The maxima in the summary are the maxima of the histories, with the documented units
//     and signs: σzz compression positive (kPa), uz up positive (mm) so the settlement is
//     −uz, |az| (m/s²); wheel loads compression positive (kN); rows at the documented times.
// The schema side of the same output is checked by check_results_schema.py.
#include "framework/api/result_columns.h"
#include "framework/run/case_summary_json.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace trackbed;
namespace fs = std::filesystem;

namespace {

const std::string kSample = TRACKBED_RESULTS_SAMPLE;

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

nlohmann::json readJson(const fs::path& path) {
    const std::string text = readText(path);
    if (text.empty()) {
        ADD_FAILURE() << path << " is missing or empty: run `ctest -R results_format_sample` first";
        return nlohmann::json::object();
    }
    return nlohmann::json::parse(text);
}

/// A CSV file's header and its values by column.
struct Table {
    std::vector<std::string> names;
    std::vector<std::vector<double>> columns;
    const std::vector<double>& at(const std::string& name) const {
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) throw std::runtime_error("no column " + name);
        return columns[static_cast<size_t>(it - names.begin())];
    }
};

Table readCsv(const fs::path& path) {
    Table t;
    std::ifstream in(path);
    std::string line, cell;
    std::getline(in, line);
    std::istringstream header(line);
    while (std::getline(header, cell, ',')) t.names.push_back(cell);
    t.columns.resize(t.names.size());
    while (std::getline(in, line)) {
        std::istringstream row(line);
        for (size_t i = 0; i < t.names.size() && std::getline(row, cell, ','); ++i)
            t.columns[i].push_back(std::stod(cell));
    }
    return t;
}

/// Same keys, types and texts; numbers equal to 1e-15 relative. The reader turns kPa into
/// Pa and mm into m (×1e3) and the writer back (/1e3): two roundings of half an ulp each,
/// 2.2e-16 relative at most.
void expectSameJson(const nlohmann::json& a, const nlohmann::json& b, const std::string& where) {
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>(), y = b.get<double>();
        EXPECT_LE(std::abs(x - y), 1e-15 * std::max(std::abs(x), std::abs(y))) << where << ": " << x << " vs " << y;
        EXPECT_EQ(a.is_number_integer(), b.is_number_integer()) << where << ": integer or not";
        return;
    }
    ASSERT_EQ(a.type(), b.type()) << where << ": " << a.dump() << " vs " << b.dump();
    if (a.is_object()) {
        std::set<std::string> ka, kb;
        for (auto it = a.begin(); it != a.end(); ++it) ka.insert(it.key());
        for (auto it = b.begin(); it != b.end(); ++it) kb.insert(it.key());
        EXPECT_EQ(ka, kb) << where;
        for (const auto& k : ka)
            if (kb.count(k)) expectSameJson(a.at(k), b.at(k), where + "/" + k);
    } else if (a.is_array()) {
        ASSERT_EQ(a.size(), b.size()) << where;
        for (size_t i = 0; i < a.size(); ++i) expectSameJson(a[i], b[i], where + "/" + std::to_string(i));
    } else {
        EXPECT_EQ(a, b) << where;
    }
}

/// The finished cases of both sample sweeps: (case folder, entry in the sweep summary).
std::vector<std::pair<fs::path, nlohmann::json>> finishedCases() {
    std::vector<std::pair<fs::path, nlohmann::json>> out;
    for (const char* sweep : {"sweep", "sweep-failed"}) {
        const nlohmann::json s = readJson(fs::path(kSample) / sweep / "summary.json");
        for (const auto& e : s.value("cases", nlohmann::json::array()))
            if (e.at("status") == "ok") out.emplace_back(fs::path(kSample) / sweep / e.at("id").get<std::string>(), e);
    }
    return out;
}

CaseSummary readSummary(const fs::path& caseDir) {
    const fs::path path = caseDir / "summary.json";
    return caseSummaryFromJson(readText(path), path.string());
}

} // namespace

TEST(ResultsFormat, ReaderReadsEveryFinishedCaseAndLosesNothing) {
    const auto cases = finishedCases();
    ASSERT_EQ(cases.size(), 3u) << "two finished cases in sweep/, one in sweep-failed/";
    for (const auto& [dir, entry] : cases) {
        const std::string text = readText(dir / "summary.json");
        CaseSummary s;
        ASSERT_NO_THROW(s = caseSummaryFromJson(text, (dir / "summary.json").string())) << dir;
        EXPECT_EQ(s.id, entry.at("id").get<std::string>());
        EXPECT_EQ(s.probes.size(), 36u) << "heavy-haul-study: 18 depths on two lines";
        expectSameJson(caseSummaryToJson(s), nlohmann::json::parse(text), dir.string());
    }
}

TEST(ResultsFormat, SweepEntryIsTheCaseSummaryWithoutRunTimes) {
    for (const auto& [dir, entry] : finishedCases()) {
        nlohmann::json c = readJson(dir / "summary.json");
        EXPECT_TRUE(c.contains("wall_time_s")) << dir;
        c.erase("wall_time_s");
        c.erase("timing");
        c["status"] = "ok";
        EXPECT_EQ(entry, c) << dir;
    }
    const nlohmann::json failedSweep = readJson(fs::path(kSample) / "sweep-failed" / "summary.json");
    int failed = 0;
    for (const auto& e : failedSweep.value("cases", nlohmann::json::array())) {
        if (e.at("status") != "failed") continue;
        ++failed;
        std::set<std::string> keys;
        for (auto it = e.begin(); it != e.end(); ++it) keys.insert(it.key());
        EXPECT_EQ(keys, (std::set<std::string>{"axle_load_t", "error", "id", "speed_kmh", "status"}));
        EXPECT_FALSE(e.at("error").get<std::string>().empty());
        EXPECT_FALSE(fs::exists(fs::path(kSample) / "sweep-failed" / e.at("id").get<std::string>()))
            << "a failed case leaves no folder";
    }
    EXPECT_EQ(failed, 1);
}

TEST(ResultsFormat, ColumnsAreTheNamesTheSharedFunctionsGive) {
    for (const auto& [dir, entry] : finishedCases()) {
        const CaseSummary s = readSummary(dir);
        std::vector<std::string> expected{"time_s"};
        for (const ProbeResult& p : s.probes)
            for (const ProbeQuantity q : {ProbeQuantity::SigmaZZ, ProbeQuantity::Az, ProbeQuantity::Uz})
                expected.push_back(historyColumn(p.probe, q));
        EXPECT_EQ(readCsv(dir / "histories.csv").names, expected) << dir;
        EXPECT_EQ(std::set<std::string>(expected.begin(), expected.end()).size(), expected.size())
            << dir << ": two probes share a column name";

        const bool dynamic = s.timing.forceEvaluations > 0;
        ASSERT_EQ(fs::exists(dir / "wheel_loads.csv"), dynamic) << dir << ": wheel_loads.csv for dynamic cases only";
        if (!dynamic) continue;
        expected = {"time_s"};
        for (int w = 0; w < 4 * s.cars; ++w) // four wheelsets per car
            for (int side = 0; side < 2; ++side) expected.push_back(wheelLoadColumn(w, side));
        EXPECT_EQ(readCsv(dir / "wheel_loads.csv").names, expected) << dir;
    }
}

TEST(ResultsFormat, MaximaAreThoseOfTheHistoriesWithTheDocumentedSigns) {
    for (const auto& [dir, entry] : finishedCases()) {
        const CaseSummary s = readSummary(dir);
        const Table h = readCsv(dir / "histories.csv");
        const std::vector<double>& t = h.at("time_s");
        ASSERT_GT(t.size(), 10u) << dir;
        const double v = s.speedKmh / 3.6;
        const nlohmann::json inputs = nlohmann::json::parse(s.inputsJson);
        const bool dynamic = s.timing.forceEvaluations > 0;
        // Rows: every output interval from one interval to the end (dynamic), or one per
        // train position from t = 0 (quasi-static). The times carry 9 significant digits.
        const double dt = dynamic ? 1.0 / inputs.at("output_rate_hz").get<double>()
                                  : inputs.at("geometry").at("quasi_static_step_m").get<double>() / v;
        EXPECT_NEAR(t.front(), dynamic ? dt : 0.0, 1e-8) << dir;
        EXPECT_NEAR(t[1] - t[0], dt, 1e-8) << dir;
        EXPECT_NEAR(t.back(), s.simulatedTime, dynamic ? 1e-8 : dt) << dir;

        for (const ProbeResult& p : s.probes) {
            const std::vector<double>& sigma = h.at(historyColumn(p.probe, ProbeQuantity::SigmaZZ));
            const std::vector<double>& az = h.at(historyColumn(p.probe, ProbeQuantity::Az));
            const std::vector<double>& uz = h.at(historyColumn(p.probe, ProbeQuantity::Uz));
            // The CSV holds 9 significant digits: 5e-9 relative; 1e-8 of the largest value.
            const auto near = [](double a, double b, double scale) { return std::abs(a - b) <= 1e-8 * scale; };
            const double sigmaMax = *std::max_element(sigma.begin(), sigma.end());
            EXPECT_TRUE(near(sigmaMax, p.maxSigmaZZ / 1e3, std::abs(sigmaMax)))
                << dir << " " << p.probe.depth << " m: " << sigmaMax << " kPa vs " << p.maxSigmaZZ << " Pa";
            // The row at time_of_max_sigma_s holds that maximum.
            size_t k = 0;
            for (size_t i = 0; i < t.size(); ++i)
                if (std::abs(t[i] - p.timeOfMaxSigmaZZ) < std::abs(t[k] - p.timeOfMaxSigmaZZ)) k = i;
            EXPECT_LT(std::abs(t[k] - p.timeOfMaxSigmaZZ), 1e-6) << dir << ": no row at " << p.timeOfMaxSigmaZZ << " s";
            EXPECT_TRUE(near(sigma[k], sigmaMax, std::abs(sigmaMax))) << dir << " " << p.probe.depth << " m";
            double settlement = -1e300, azMax = 0.0;
            for (size_t i = 0; i < uz.size(); ++i) {
                settlement = std::max(settlement, -uz[i]);
                azMax = std::max(azMax, std::abs(az[i]));
            }
            EXPECT_TRUE(near(settlement, p.maxSettlement * 1e3, std::abs(settlement)))
                << dir << " " << p.probe.depth << " m: " << settlement << " mm vs " << p.maxSettlement << " m";
            EXPECT_TRUE(near(azMax, p.maxAz, azMax)) << dir << " " << p.probe.depth << " m";
            if (!dynamic) {
                EXPECT_EQ(azMax, 0.0) << "no accelerations in a quasi-static case";
                EXPECT_TRUE(p.maxAzLowPass.empty());
            } else {
                // Every cut-off at least 4 times below the 2000 Hz output rate: 100, 50, 20, 10 Hz.
                ASSERT_EQ(p.maxAzLowPass.size(), 4u);
                const double cutoffs[] = {100.0, 50.0, 20.0, 10.0};
                for (size_t b = 0; b < 4; ++b) {
                    EXPECT_EQ(p.maxAzLowPass[b].first, cutoffs[b]);
                    EXPECT_TRUE(std::isfinite(p.maxAzLowPass[b].second) && p.maxAzLowPass[b].second >= 0);
                }
            }
            // Under the train the bedding is compressed and moves down: at the time of the
            // largest compression the probe's uz is negative (up positive).
            if (p.probe.depth == 0.0) {
                EXPECT_GT(p.maxSigmaZZ, 0.0) << dir;
                EXPECT_LT(uz[k], 0.0) << dir << ": uz at the largest stress";
                EXPECT_GT(p.maxSettlement, 0.0) << dir;
            }
        }
        if (!dynamic) continue;
        // Wheel loads (kN), compression positive, 0 when a wheel leaves the rail. The run starts
        // in static equilibrium, so the first row carries the train's weight: 4 axles of
        // axle_load_t. 1 %: the label is the wagon's nominal load (its URDF masses give 0.1 %
        // less) and the first row is one output interval after the start.
        const Table w = readCsv(dir / "wheel_loads.csv");
        double first = 0.0, smallest = 1e300;
        for (size_t c = 1; c < w.columns.size(); ++c) {
            first += w.columns[c].front();
            smallest = std::min(smallest, *std::min_element(w.columns[c].begin(), w.columns[c].end()));
        }
        const double weightKN = 4 * s.cars * s.axleLoadT * 9.81;
        EXPECT_NEAR(first, weightKN, 0.01 * weightKN) << dir;
        EXPECT_GE(smallest, 0.0) << dir;
        EXPECT_EQ(w.at("time_s").size(), t.size()) << "one wheel-load row per history row";
    }
}
