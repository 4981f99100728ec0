// heavy-haul-study's report finds the study's tables (reference/*.csv) beside the plugin it is
// in: copied there in the build tree, installed there with the plugin. The plugin is loaded
// from STUDY_PLUGIN_DIR (the build tree) or, when TRACKBED_TEST_STUDY_PLUGIN_DIR is set, from
// that folder. Two made-up finished cases (30 t at 5 and 100 km/h) go in; the comparison
// table must come out with the values of the study's table: the source tree's, or the one
// TRACKBED_TEST_STUDY_REFERENCE names. tests/unit/plugin/out_of_tree_test.cmake sets both to
// an installed tree whose table it has replaced by made-up values, so that only a plugin
// reading its installed tables (not the source tree's) passes.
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

} // namespace

TEST(HeavyHaulStudyReport, FindsTheStudysTablesBesideThePlugin) {
    const char* dirOverride = std::getenv("TRACKBED_TEST_STUDY_PLUGIN_DIR");
    const std::string pluginDir = dirOverride != nullptr ? dirOverride : STUDY_PLUGIN_DIR;
    PluginHost host;
    host.loadAll({SearchDir{pluginDir, "test", true}});
    std::unique_ptr<Scenario> study = host.registry().makeScenario("heavy-haul-study");
    ParameterSet params(study->parameters());

    const char* tableOverride = std::getenv("TRACKBED_TEST_STUDY_REFERENCE");
    const fs::path sourceTable =
        tableOverride != nullptr
            ? fs::path(tableOverride)
            : fs::path(TRACKBED_SOURCE_DIR) / "scenarios/heavy-haul-study/reference/depth_profile_30t_100kmh.csv";
    const std::vector<std::string> studyRow = firstDataRow(sourceTable);
    ASSERT_GE(studyRow.size(), 2u) << sourceTable;
    const double depth = std::stod(studyRow[0]);
    const double studyStress = std::stod(studyRow[1]);

    const fs::path out = fs::path(TRACKBED_BINARY_DIR) / "tests/unit/scenarios" /
                         (tableOverride != nullptr ? "study_report_installed" : "study_report_build_tree");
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
