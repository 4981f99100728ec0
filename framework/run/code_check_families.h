// One function per check family of `trackbed check` (code_checks.h), each turning one
// finished case into its JSON entry (keys: docs/code-checks.md "JSON"). Internal to the
// checks: code_checks.cpp reads the folder and the options and calls these.
// Units: SI inside (Pa, m, N, m/s); the JSON states kPa, kN, km/h and mph where its keys say.
#pragma once

#include "framework/run/code_checks.h"
#include "framework/run/results_folder.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace trackbed {

namespace track {
struct TrackDescription;
}

/// The project's g (vehicles/static_loads.h uses the same): axle loads in t → N, ρ g h.
constexpr double kCheckGravity = 9.81;

/// A finished case as the families see it.
struct CheckedCase {
    const ResultsCase& results;
    const track::TrackDescription& track;
    const std::vector<ProbeLine>& lines;    ///< the centreline first
};

/// tb10001: "design_stress" and "lines" (subgrade-bed depth), as one object with both keys.
nlohmann::json calcTb10001Check(const CheckedCase& c, double alphaPerKmh);

/// arema: Talbot's and the computed formation pressure against the allowable.
/// `wheelDiameter` (m) and where it came from.
nlohmann::json calcAremaCheck(const CheckedCase& c, const CodeCheckOptions& o, double wheelDiameter,
                              const std::string& wheelDiameterFrom);

/// eisenmann: the computed dynamic stress coefficient at the formation of every probe line
/// against Eisenmann's factor. `reference`: the quasi-static case of the same axle load and
/// track (nullptr when there is none, or when `c` is that case itself, `isReference`).
nlohmann::json calcEisenmannCheck(const CheckedCase& c, const CheckedCase* reference, bool isReference,
                                  const CodeCheckOptions& o);

/// The settlement over the design life of the folder's traffic (settlement_input.h), one
/// entry per probe line of the cases the traffic names.
nlohmann::json calcSettlementCheck(const ResultsFolder& folder, const std::string& inputFile);

/// Before a run: reads the settlement input with the soil layers of `trackFile` and checks
/// that every traffic share has the axle load and speed of one of `loadSpeeds` (t, km/h: the
/// cases the run will make). Throws InputError naming the file, line and key.
void checkSettlementTraffic(const std::string& inputFile, const std::string& trackFile,
                            const std::vector<std::pair<double, double>>& loadSpeeds);

} // namespace trackbed
