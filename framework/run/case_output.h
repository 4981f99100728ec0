// CaseOutput: writes one case's folder atomically. Everything goes into "<id>.partial/";
// commit() renames it to "<id>/" only when every file is complete, so a killed run never
// leaves a folder that looks finished. A rerun removes stale ".partial" folders.
// The tables (histories, wheel_loads) go to CSV files, to results.h5 or to both, as the case's
// output format says (framework/api/output_format.h).
#pragma once

#include "framework/api/output_files.h"
#include "framework/run/case_tables.h"

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace trackbed {

class Hdf5CaseFile;

class CaseOutput {
public:
    /// `outputFormat`: "csv", "hdf5" or "both" (checked by the caller).
    CaseOutput(const std::string& sweepDir, const std::string& caseId, const std::string& outputFormat = "csv");
    ~CaseOutput(); ///< removes the partial folder if commit() was not reached

    /// True if "<sweepDir>/<id>/summary.json" exists: the case finished in an earlier run.
    static bool isFinished(const std::string& sweepDir, const std::string& caseId);

    /// Path of a file inside the (partial) folder.
    std::string path(const std::string& fileName) const;
    void writeText(const std::string& fileName, const std::string& text) const;
    /// A table of the case in its output format: "<name>.csv", the group "<name>" of
    /// results.h5, or both. Close every table before commit().
    std::unique_ptr<TableSink> openTable(const TableLayout& layout);
    /// Closes results.h5 (if any) and renames the partial folder to its final name. After
    /// this the case counts as finished.
    void commit();
    const std::string& finalDir() const { return finalDir_; }

private:
    std::string partialDir_, finalDir_, caseId_, format_;
    std::unique_ptr<Hdf5CaseFile> hdf5_; ///< opened by the first table
    bool committed_ = false;
};


/// A CSV table streamed row by row.
class CsvWriter : public TableSink {
public:
    CsvWriter(const std::string& path, const std::vector<std::string>& header);
    void row(const std::vector<double>& values) override;
    /// Flushes and closes; throws if anything failed to be written.
    void close() override;

private:
    std::ofstream out_;
    size_t columns_;
    std::string line_; ///< one formatted row (reused)
};

} // namespace trackbed
