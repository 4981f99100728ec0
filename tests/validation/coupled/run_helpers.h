// Helpers for coupled-run validation tests: run `trackbed run heavy-haul-study` on the small
// test track, read a case's summary.json and histories.csv.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace trackbed::testing {

/// Runs the heavy-haul-study scenario with the given --set options into `out` (a folder
/// under the test work dir). Returns the exit code.
int runStudy(const std::string& out, const std::vector<std::string>& sets);

/// Path of the test work folder `name` (created fresh when `fresh`).
std::string workDir(const std::string& name, bool fresh);

nlohmann::json readJson(const std::string& path);

/// A CSV file as named columns.
std::map<std::string, std::vector<double>> readCsvColumns(const std::string& path);

/// Linear interpolation of (x, y) at xq; x increasing.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq);

} // namespace trackbed::testing
