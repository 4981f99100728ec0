// The `field_output` run parameter (docs/fields.md): the rate (Hz) at which a dynamic case
// writes snapshots of the coupling's fields as a VTK time series (fields.pvd and
// fields/field_NNNNN.vtu in the case folder); 0, the default, writes none. A scenario appends
// fieldOutputParameter() to its parameters() and copies the value into CaseSpec::fieldOutputHz.
#pragma once

#include "framework/api/parameters.h"

#include <string>

namespace trackbed {

inline const char* const kFieldOutputKey = "field_output";

/// The `field_output` parameter: Hz, default 0 (none).
ParameterSpec fieldOutputParameter();

/// Throws InputError naming the case, key field_output, the value and what was expected unless
/// `rateHz` is 0, or positive, at most `outputRateHz` and a whole fraction of it (a snapshot
/// every k-th output sample).
void checkFieldOutput(double rateHz, double outputRateHz, const std::string& caseId);

/// Output samples per snapshot: outputRateHz / rateHz (after checkFieldOutput); 0 for no fields.
long fieldOutputStride(double rateHz, double outputRateHz);

} // namespace trackbed
