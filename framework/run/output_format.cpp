#include "framework/api/output_format.h"

#include "common/input_error.h"

#include <algorithm>

namespace trackbed {

std::vector<std::string> availableOutputFormats() {
#ifdef TRACKBED_HAVE_HDF5
    return {"csv", "hdf5", "both"};
#else
    return {"csv"};
#endif
}

ParameterSpec outputFormatParameter() {
    // CSV by default: it is what every reader of a case folder (scripts, spreadsheets, the
    // tests' and the documentation's examples) has read so far, and it does not depend on how
    // trackbed was built. A sweep of many cases chooses hdf5: half the bytes, every value to
    // full double precision (docs/results-format.md, "Output formats").
    std::string help =
        "files of a case's time histories: csv (histories.csv, wheel_loads.csv), hdf5 (results.h5, "
        "compressed, probe layout and units as attributes) or both";
#ifndef TRACKBED_HAVE_HDF5
    help += "; this build has no HDF5 (libhdf5-dev), so csv only";
#endif
    return {kOutputFormatKey, ParameterSpec::Type::String, "csv", 0, 0, availableOutputFormats(), help, ""};
}

bool writesCsv(const std::string& format) { return format == "csv" || format == "both"; }
bool writesHdf5(const std::string& format) { return format == "hdf5" || format == "both"; }

void checkOutputFormat(const std::string& format, const std::string& caseId) {
    const std::vector<std::string> known = availableOutputFormats();
    if (std::find(known.begin(), known.end(), format) != known.end()) return;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(InputLocation{"case " + caseId, 0, kOutputFormatKey}, "\"" + format + "\"",
                     "one of " + list + (known.size() == 1 ? " (this build has no HDF5)" : ""));
}

} // namespace trackbed
