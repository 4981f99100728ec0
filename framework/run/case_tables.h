// The two tables of a case folder, histories and wheel_loads (docs/results-format.md): their
// columns, how the HDF5 file groups those columns into datasets, and the sink the run loop
// writes rows into, whatever the output format.
#pragma once

#include "framework/api/case_spec.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace trackbed {

/// A dataset of the HDF5 file: the table's columns `columns` (indices into the header), one
/// row per time. `columns` of size 1 gives a one-dimensional dataset.
struct TableBlock {
    std::string name;  ///< dataset name, unit included: "sigma_zz_kPa"
    std::string unit;  ///< attribute `unit`: "kPa"
    std::string meaning; ///< attribute `meaning`: one line, sign convention included
    std::vector<size_t> columns;
};

/// One table: the CSV header, the HDF5 datasets, and the attributes of its HDF5 group
/// (the probe layout of histories, the wheel of each wheel-load column).
struct TableLayout {
    std::string name; ///< "histories" or "wheel_loads": the CSV file's stem, the HDF5 group
    std::vector<std::string> header;
    std::vector<TableBlock> blocks;
    std::vector<std::pair<std::string, std::vector<double>>> numberAttributes;
    std::vector<std::pair<std::string, std::vector<long>>> integerAttributes;
    std::vector<std::pair<std::string, std::vector<std::string>>> textAttributes;
};

/// time_s, then σzz (kPa), az (m/s²), uz (mm) of every probe; group attributes probe_depth_m,
/// probe_lateral_m, probe_x_m, probe_label.
TableLayout historyLayout(const std::vector<ProbeSpec>& probes);

/// time_s, then the left and right wheel of every wheelset from the front (kN); attributes
/// wheelset (1 = the leading one) and side of every column of `load_kN`.
TableLayout wheelLoadLayout(size_t wheelsets);

/// Where the run loop writes a table's rows (CSV, HDF5 or both).
class TableSink {
public:
    virtual ~TableSink() = default;
    /// One row, as many values as the layout's header.
    virtual void row(const std::vector<double>& values) = 0;
    /// Writes what is buffered and closes; throws std::runtime_error naming the file on failure.
    virtual void close() = 0;
};

} // namespace trackbed
