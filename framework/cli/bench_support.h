// Shared pieces of the `trackbed bench` subcommands (bench/README.md): finding data files,
// peak memory, medians and fitted exponents. Each benchmark ends its output with one line
// holding a JSON object of its figures.
#pragma once

#include "framework/api/case_spec.h"
#include "framework/plugin/search_paths.h"

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace trackbed {
class Registry;
}

namespace trackbed::cli::bench {

/// heavy-haul-study's own dynamic case (its probes, irregularity, output rate and step) for
/// one axle load and speed, with the given overrides as `--set` values (e.g. {"cars", "4"}):
/// the coupled benchmarks measure what the study runs and share its cached model.
CaseSpec studyCase(Registry& registry, double axleLoadT, double speedKmh,
                   const std::vector<std::pair<std::string, std::string>>& overrides,
                   const std::string& where);

/// Peak resident set of this process (GiB), from getrusage (ru_maxrss, KiB on Linux).
double peakRssGiB();

/// `name` if it is an existing file, else the unshadowed file `name` + `suffix` on `path`.
/// Throws InputError naming the benchmark option otherwise.
std::string findData(const std::vector<SearchDir>& path, const std::string& suffix,
                     const std::string& name);

/// The folder `name` in the temporary folder (TMPDIR, else /tmp), whose writability is
/// checked first (InputError naming TMPDIR otherwise); the folder itself is not created.
std::string scratchFolder(const std::string& name);

double median(std::vector<double> values);

/// Least-squares slope of log(y) against log(x): the exponent p of y ≈ c·x^p.
double fittedExponent(const std::vector<double>& x, const std::vector<double>& y);

void addStudyBench(CLI::App& bench);   // bench_study.cpp
void addScalingBench(CLI::App& bench); // bench_scaling.cpp

} // namespace trackbed::cli::bench
