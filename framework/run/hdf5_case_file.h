// Hdf5CaseFile: a case's results.h5 (docs/results-format.md, "results.h5"). One group per
// table (histories, wheel_loads), one chunked, shuffled and deflate-compressed dataset per
// quantity, rows appended as the run produces them; units, meanings, the probe layout and the
// CSV column names as attributes. Built only with HDF5 (TRACKBED_HAVE_HDF5).
//
// The HDF5 library keeps global state; every call here holds one process-wide lock, so cases
// running in parallel threads may each write their own file.
#pragma once

#include "framework/run/case_tables.h"

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace trackbed {

/// The lock every HDF5 call of trackbed holds (writer and reader).
std::mutex& hdf5Lock();

class Hdf5CaseFile {
public:
    /// Creates (truncates) `path`; `rootTexts` become string attributes of the root group.
    Hdf5CaseFile(const std::string& path, const std::vector<std::pair<std::string, std::string>>& rootTexts);
    ~Hdf5CaseFile(); ///< closes the file if close() was not reached (errors ignored)
    Hdf5CaseFile(const Hdf5CaseFile&) = delete;
    Hdf5CaseFile& operator=(const Hdf5CaseFile&) = delete;

    /// A group named layout.name, its datasets empty; the sink appends rows. The sink must be
    /// closed before the file.
    std::unique_ptr<TableSink> openTable(const TableLayout& layout);
    /// Flushes and closes; throws std::runtime_error naming the file on failure.
    void close();
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::int64_t file_ = -1; ///< hid_t
};

} // namespace trackbed
