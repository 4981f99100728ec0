// CaseSummary ⇄ summary.json (schema: docs/results-format.md,
// docs/schema/case-summary.schema.json). The JSON states stresses in kPa and settlements in
// mm, as its keys say; the typed summary is SI.
#pragma once

#include "framework/api/case_summary.h"

#include <nlohmann/json.hpp>

#include <string>

namespace trackbed {

nlohmann::json caseSummaryToJson(const CaseSummary& summary);

/// The parameters of an enabled irregularity (FRA class, Sato A, wavelength bounds, seed) as
/// one JSON object: summary.json's "irregularity" adds "enabled" to it, a case's recorded
/// inputs (caseInputsJson) use it as it is. Keys as in docs/results-format.md.
nlohmann::json irregularityParametersJson(const IrregularitySettings& irr);

/// Reads a summary.json text back. Throws std::runtime_error naming `source` and the first
/// missing or mistyped key.
CaseSummary caseSummaryFromJson(const std::string& text, const std::string& source);

} // namespace trackbed
