// Which files hold a case's time histories (docs/results-format.md, "Output formats"):
// `csv` (histories.csv, wheel_loads.csv), `hdf5` (results.h5: one compressed file with the
// probe layout and units as attributes) or `both`. A scenario appends outputFormatParameter()
// to its parameters() and copies the value into CaseSpec::outputFormat.
#pragma once

#include "framework/api/parameters.h"

#include <string>
#include <vector>

namespace trackbed {

inline const char* const kOutputFormatKey = "output_format";

/// The formats this build writes: csv always; hdf5 and both when trackbed was built with HDF5.
std::vector<std::string> availableOutputFormats();

/// The `output_format` parameter: default csv, choices availableOutputFormats().
ParameterSpec outputFormatParameter();

/// True when `format` ("csv", "hdf5", "both") writes the CSV tables, or the HDF5 file.
bool writesCsv(const std::string& format);
bool writesHdf5(const std::string& format);

/// Throws InputError naming the case, key output_format, the value and the formats this
/// build writes, when `format` is not one of them.
void checkOutputFormat(const std::string& format, const std::string& caseId);

} // namespace trackbed
