// Reading a finished case's tables back, whatever format wrote them: results.h5 when the folder
// has one, else <name>.csv (docs/results-format.md). Column names are those of the CSV files
// (framework/api/result_columns.h) in the same order, in both formats.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace trackbed {

struct ResultTable {
    std::vector<std::string> names;          ///< time_s first
    std::vector<std::vector<double>> columns; ///< columns[i] holds names[i], one value per row
    std::string source;                      ///< the file read

    size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
    /// The column `name`, or nullptr when the table has none.
    const std::vector<double>* column(const std::string& name) const;
};

/// Table `name` ("histories" or "wheel_loads") of the case folder `caseDir`. Throws
/// std::runtime_error naming the folder when it holds neither file (a quasi-static case has
/// no wheel_loads) or a file cannot be read.
ResultTable readResultTable(const std::string& caseDir, const std::string& name);

/// True when `caseDir` holds table `name` in either format.
bool hasResultTable(const std::string& caseDir, const std::string& name);

} // namespace trackbed
