// framework/api/engineering_report.h: the sections from the cases' summaries
// (engineering_sections.h) and, from the results folder, the design-code checks and the
// settlement of `trackbed check` (code_checks.h), rendered by the same code as the command's.
#include "framework/api/engineering_report.h"

#include "common/input_error.h"
#include "framework/run/code_check_families.h"
#include "framework/run/code_checks.h"
#include "framework/run/engineering_sections.h"
#include "framework/run/results_folder.h"

#include <filesystem>
#include <set>
#include <sstream>
#include <utility>

namespace trackbed {

namespace {

/// What a section says when its check cannot be made on this folder.
/// How the sections name the results folder: the same text wherever the folder is, so that two
/// runs of the same cases into different folders (--jobs, MPI ranks) write the same report.
const char* const kDir = "DIR";

std::string notMade(const std::string& what, const InputError& error, const std::string& command) {
    return what + ": " + std::string(error.what()) + ". `" + command +
           "` prints the same message.\n\n";
}

std::string codeChecksSection(const std::string& dir) {
    std::ostringstream md;
    md << "## Design-code checks\n\n";
    try {
        const nlohmann::json checks = calcCodeChecks(dir, CodeCheckOptions{});
        md << "`trackbed check` on this folder with its defaults (docs/code-checks.md; other "
              "options: `trackbed check --help`): every finished case against the TB 10001 forms "
              "(design dynamic stress at the formation surface, speed coefficient "
           << formatValue(checks["alpha_per_kmh"].get<double>())
           << " per km/h; subgrade-bed depth), AREMA's allowable formation pressure ("
           << formatValue(checks["arema"]["allowable_psi"].get<double>())
           << " psi) with Talbot's equation, and Eisenmann's dynamic factor (track condition "
           << checks["eisenmann"]["track_condition"].get<std::string>() << ", "
           << checks["eisenmann"]["confidence_percent"].get<std::string>()
           << " %). Margin = allowable − computed (bed depth: the bed's thickness − the depth found; "
              "Eisenmann: φ − the computed coefficient); pass when it is ≥ 0. The computed stresses "
              "are the unfiltered maxima of σzz.\n"
           << codeChecksMarkdown(checks) << '\n';
    } catch (const InputError& e) {
        md << notMade("The design-code checks were not made", e, std::string("trackbed check ") + kDir);
    }
    return md.str();
}

std::string settlementSection(const std::string& dir, const std::string& file) {
    std::ostringstream md;
    md << "## Settlement over the design life\n\n";
    if (file.empty()) {
        md << "This run names no settlement input. `trackbed check " << kDir << " --settlement FILE` ("
           << kDir
           << " this report's results folder) computes the Li–Selig settlement of the soil layers "
              "over a design life's traffic from these results (the input file: docs/settlement.md); a "
              "scenario that declares the `"
           << kSettlementInputKey << "` parameter puts it here with `--set " << kSettlementInputKey << "=FILE`.\n\n";
        return md.str();
    }
    try {
        const nlohmann::json settlement = calcSettlementCheck(readResultsFolder(dir), file);
        md << "The settlement input of this run, as `trackbed check " << kDir << " --settlement " << file
           << "` computes it (docs/settlement.md). Margin = allowable − computed; pass when it is ≥ 0.\n"
           << settlementMarkdown(settlement) << '\n';
    } catch (const InputError& e) {
        md << notMade("The settlement was not computed", e,
                      std::string("trackbed check ") + kDir + " --settlement " + file);
    }
    return md.str();
}

} // namespace

ParameterSpec settlementInputParameter() {
    return {kSettlementInputKey,
            ParameterSpec::Type::String,
            "",
            0,
            0,
            {},
            "a settlement input file (TOML: traffic over the design life, soil per layer; "
            "docs/settlement.md): the report then has the Li–Selig settlement of the run's cases",
            ""};
}

void checkSettlementInput(const std::string& file, const std::vector<CaseSpec>& cases) {
    if (file.empty()) return;
    const InputLocation where{"scenario parameters", 0, kSettlementInputKey};
    if (!std::filesystem::is_regular_file(file))
        throw InputError(where, "\"" + file + "\"", "an existing settlement input file (docs/settlement.md)");
    if (cases.empty()) throw InputError(where, "\"" + file + "\"", "a run with cases for its traffic");
    std::set<std::pair<double, double>> loadSpeeds;
    for (const CaseSpec& c : cases) loadSpeeds.insert({c.axleLoadT, c.speedKmh});
    // The soil layers have the same names on every track description (track_description.h).
    checkSettlementTraffic(file, cases.front().trackFile, {loadSpeeds.begin(), loadSpeeds.end()});
}

EngineeringSections engineeringSections(const std::vector<CaseResult>& results, const std::string& resultsDir,
                                        const EngineeringReportOptions& options) {
    EngineeringSections s;
    s.runningSafety = runningSafetySection(results);
    s.ride = rideSection(results);
    s.stressState = stressStateSection(results);
    s.codeChecks = codeChecksSection(resultsDir);
    s.settlement = settlementSection(resultsDir, options.settlementFile);
    return s;
}

} // namespace trackbed
