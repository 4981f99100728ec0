#include "framework/run/case_output.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using trackbed::CaseOutput;

TEST(CaseOutput, FolderAppearsOnlyOnCommit) {
    const fs::path dir = fs::temp_directory_path() / "trackbed_test_case_output";
    fs::remove_all(dir);
    fs::create_directories(dir);
    {
        CaseOutput out(dir.string(), "caseA");
        out.writeText("summary.json", "{}");
        EXPECT_FALSE(CaseOutput::isFinished(dir.string(), "caseA"));
        EXPECT_FALSE(fs::exists(dir / "caseA"));
        out.commit();
    }
    EXPECT_TRUE(CaseOutput::isFinished(dir.string(), "caseA"));
    {
        // Not committed (an exception during the case): nothing remains.
        CaseOutput out(dir.string(), "caseB");
        out.writeText("summary.json", "{}");
    }
    EXPECT_FALSE(fs::exists(dir / "caseB"));
    EXPECT_FALSE(fs::exists(dir / "caseB.partial"));
    fs::remove_all(dir);
}
