// Shared pieces of the coupled-run benchmarks (`trackbed bench coupled|study|scaling`,
// bench/README.md): the study's own case, peak memory, scratch folders, medians and fitted
// exponents. Each benchmark ends its output with one line holding a JSON object of its figures.
#pragma once

#include "framework/api/case_spec.h"

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace trackbed {
class Registry;
}

namespace trackbed::bench {

/// The scenario the coupled-run benchmarks measure: they run what the study runs.
inline constexpr const char* kStudyScenario = "heavy-haul-study";

/// heavy-haul-study's own dynamic case (its probes, irregularity, output rate and step) for
/// one axle load and speed, with the given overrides as `--set` values (e.g. {"cars", "4"}):
/// the coupled benchmarks measure what the study runs and share its cached model.
CaseSpec studyCase(Registry& registry, double axleLoadT, double speedKmh,
                   const std::vector<std::pair<std::string, std::string>>& overrides,
                   const std::string& where);

/// Peak resident set of this process (GiB), from getrusage (ru_maxrss, KiB on Linux).
double peakRssGiB();

/// The folder `name` in the temporary folder (TMPDIR, else /tmp), whose writability is
/// checked first (InputError naming TMPDIR otherwise); the folder itself is not created.
std::string scratchFolder(const std::string& name);

double median(std::vector<double> values);

/// Least-squares slope of log(y) against log(x): the exponent p of y ≈ c·x^p.
double fittedExponent(const std::vector<double>& x, const std::vector<double>& y);

void addCoupledBench(CLI::App& bench); // coupled_bench.cpp
void addStudyBench(CLI::App& bench);   // study_bench.cpp
void addScalingBench(CLI::App& bench); // scaling_bench.cpp
void addMonteCarloBench(CLI::App& bench); // montecarlo_bench.cpp

} // namespace trackbed::bench
