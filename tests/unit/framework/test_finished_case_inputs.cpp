// A rerun reuses a finished case only when its recorded inputs equal the case as specified now
// (framework/run/sweep_runner.h changedInput, framework/run/case_runner.h caseInputsJson).
#include "framework/run/case_runner.h"
#include "framework/run/sweep_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using trackbed::CaseSpec;

namespace {

const std::string kHash = "0123456789abcdef"; // a track model hash

CaseSpec exampleCase(const std::string& vehicleFile) {
    CaseSpec c;
    c.id = "30t_100kmh_seed1";
    c.vehicleFile = vehicleFile;
    c.trackFile = vehicleFile + ".track"; // only the bytes of the files are fingerprinted
    std::ofstream(c.trackFile) << "track";
    c.speedKmh = 100;
    c.irregularity.enabled = true;
    c.irregularity.satoA = 4.15e-8;
    c.irregularity.seed = 1;
    c.probes.push_back({0.0, 0.0, -1.0, "centreline"});
    return c;
}

std::string summaryWith(const std::string& inputs) {
    nlohmann::json s;
    s["id"] = "30t_100kmh_seed1";
    s["inputs"] = nlohmann::json::parse(inputs);
    return s.dump(2);
}

} // namespace

TEST(FinishedCaseInputs, SameInputsAreReused) {
    const fs::path file = fs::temp_directory_path() / "trackbed_inputs_same.txt";
    std::ofstream(file) << "wagon";
    const CaseSpec c = exampleCase(file.string());
    EXPECT_EQ(trackbed::changedInput(summaryWith(trackbed::caseInputsJson(c, kHash)),
                                     trackbed::caseInputsJson(c, kHash)), "");
}

TEST(FinishedCaseInputs, ChangedParameterIsNamed) {
    const fs::path file = fs::temp_directory_path() / "trackbed_inputs_param.txt";
    std::ofstream(file) << "wagon";
    CaseSpec c = exampleCase(file.string());
    const std::string before = summaryWith(trackbed::caseInputsJson(c, kHash));
    c.irregularity.satoA = 5e-7;
    const std::string why = trackbed::changedInput(before, trackbed::caseInputsJson(c, kHash));
    EXPECT_NE(why.find("irregularity"), std::string::npos) << why;
    c = exampleCase(file.string());
    c.timeStep = 5e-4;
    EXPECT_NE(trackbed::changedInput(before, trackbed::caseInputsJson(c, kHash)).find("time_step_s"),
              std::string::npos);
}

TEST(FinishedCaseInputs, EditedInputFileIsDetected) {
    const fs::path file = fs::temp_directory_path() / "trackbed_inputs_edit.txt";
    std::ofstream(file) << "wagon mass 1000";
    const CaseSpec c = exampleCase(file.string());
    const std::string before = summaryWith(trackbed::caseInputsJson(c, kHash));
    std::ofstream(file) << "wagon mass 1001"; // same path, other content
    EXPECT_NE(trackbed::changedInput(before, trackbed::caseInputsJson(c, kHash)).find("vehicle_fnv"),
              std::string::npos);
}

TEST(FinishedCaseInputs, OtherTrackModelIsDetected) {
    const fs::path file = fs::temp_directory_path() / "trackbed_inputs_model.txt";
    std::ofstream(file) << "wagon";
    const CaseSpec c = exampleCase(file.string());
    const std::string before = summaryWith(trackbed::caseInputsJson(c, kHash));
    // Same files and settings, another model definition (e.g. a changed probe recovery).
    EXPECT_NE(trackbed::changedInput(before, trackbed::caseInputsJson(c, "fedcba9876543210"))
                  .find("track_model_hash"),
              std::string::npos);
}

TEST(FinishedCaseInputs, SummaryWithoutInputsOrUnreadableIsRerun) {
    const fs::path file = fs::temp_directory_path() / "trackbed_inputs_old.txt";
    std::ofstream(file) << "wagon";
    const std::string now = trackbed::caseInputsJson(exampleCase(file.string()), kHash);
    EXPECT_EQ(trackbed::changedInput("{\"id\": \"x\"}", now), "no inputs recorded");
    EXPECT_EQ(trackbed::changedInput("{\"id\": ", now), "summary.json unreadable");
}
