// The design-code checks of a finished run's output folder (`trackbed check`,
// docs/code-checks.md; the settlement: docs/settlement.md). Families, chosen by name:
//   tb10001    the Chinese railway subgrade codes: the design dynamic stress 0.26 P (1 + α v)
//              at the formation surface and the subgrade-bed depth where σzz falls to
//              0.2 (0.1) of the soil's self-weight stress (subgrade_bed_depth.h,
//              formation_design_stress.h);
//   arema      AREMA's sleeper–ballast pressure from the wheel load and Talbot's pressure on
//              the formation, and the computed maximum there, against AREMA's allowable
//              subgrade pressure (arema_ballast_pressure.h, talbot_pressure.h);
//   eisenmann  Eisenmann's dynamic factor for the case's speed and a track condition against
//              the computed dynamic stress coefficient at the formation (eisenmann_factor.h);
// and, when a settlement input is given, the Li–Selig settlement over the design life
// (settlement_check.h). The result is one JSON object (keys: docs/code-checks.md "JSON");
// codeChecksText and codeChecksMarkdown render it. Bad input throws InputError before
// anything is returned, so a caller prints all of the result or none of it.
#pragma once

#include "framework/run/arema_ballast_pressure.h"
#include "framework/run/formation_design_stress.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace trackbed {

/// The check families by name, in the order they are reported.
const std::vector<std::string>& codeCheckFamilies();

struct CodeCheckOptions {
    /// Families to run (names of codeCheckFamilies()); empty: all.
    std::vector<std::string> families;
    double alphaPerKmh = kDesignStressAlphaBallasted;               ///< tb10001
    double aremaAllowable = kAremaAllowableSubgradePressurePsi * kPsi; ///< Pa
    double distributionFactor = kAremaDefaultDistributionFactor;    ///< arema
    /// m; when unset, each case's vehicle file gives it (twice the first wheelset's radius).
    std::optional<double> wheelDiameter;
    std::string trackCondition = "good";     ///< eisenmann: very-good, good, bad
    std::string confidencePercent = "99.7";  ///< eisenmann: 68.3, 95.4, 99.7
    /// A settlement input file (settlement_input.h); empty: no settlement.
    std::string settlementFile;
};

/// Runs the checks on the results folder `dir`. Throws InputError for a bad folder, bad
/// options (naming the command-line key) or a bad settlement input.
nlohmann::json calcCodeChecks(const std::string& dir, const CodeCheckOptions& options);

/// The command's plain-text report of calcCodeChecks' result.
std::string codeChecksText(const nlohmann::json& report);

/// The same as Markdown tables under "### " headings, for a scenario's report.md.
std::string codeChecksMarkdown(const nlohmann::json& report);

/// The settlement alone (calcCodeChecks' "settlement", or calcSettlementCheck's result) as
/// Markdown under a "### " heading.
std::string settlementMarkdown(const nlohmann::json& settlement);

} // namespace trackbed
