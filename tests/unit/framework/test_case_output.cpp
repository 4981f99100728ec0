#include "framework/run/case_output.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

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

// Rows are written as printf's %.9g writes them (what the stream wrote with precision 9).
TEST(CsvWriter, RowsAreNineSignificantDigitsAsPrintfWritesThem) {
    const fs::path file = fs::temp_directory_path() / "trackbed_test_csv_writer.csv";
    const std::vector<double> values{0.1, 1e-10, 123456789.123, -2.5e-4, 0.0, 1.0 / 3.0,
                                     6.02214076e23, -7.0};
    {
        trackbed::CsvWriter csv(file.string(), {"a", "b", "c", "d", "e", "f", "g", "h"});
        csv.row(values);
        csv.row({1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0});
        csv.close();
    }
    std::string expected = "a,b,c,d,e,f,g,h\n";
    char buf[64];
    for (size_t i = 0; i < values.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.9g", values[i]);
        expected += (i ? "," : "") + std::string(buf);
    }
    expected += "\n1.5,2,3,4,5,6,7,8\n";
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, expected);
    fs::remove(file);
}
