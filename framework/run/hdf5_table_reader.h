// Reads a table of a case's results.h5 (written by hdf5_case_file.h) back into the CSV
// column order: the group's `columns` attribute names them, each dataset's `columns` says
// which of them it holds.
#pragma once

#include "framework/api/result_tables.h"

#include <string>

namespace trackbed {

/// True when trackbed was built with HDF5.
bool hdf5Readable();
/// True when the file `path` has a group `name`; in a build without HDF5, whether the file exists.
bool hdf5HasTable(const std::string& path, const std::string& name);
/// Throws std::runtime_error naming the file when it cannot be read (or the build has no HDF5).
ResultTable readHdf5Table(const std::string& path, const std::string& name);

} // namespace trackbed
