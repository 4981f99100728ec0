// trackbed-bench — the coupled-run benchmarks (bench/README.md), run as
// `trackbed bench coupled|study|scaling|montecarlo …`: the `trackbed` program hands its arguments after
// `bench` to this program, which lies beside it (framework/cli/bench_command.cpp). Each
// benchmark prints its figures and ends with one line holding a JSON object. Exit codes as
// `trackbed`'s: 0 success, 2 bad input, 1 anything else.
#include "bench/coupled/bench_support.h"

#include "common/entry_point.h"

#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
    return trackbed::runEntryPoint("trackbed bench", [argc, argv] {
        CLI::App bench{"Benchmarks of the coupled run (see bench/README.md)", "trackbed bench"};
        bench.require_subcommand(1);
        trackbed::bench::addCoupledBench(bench);
        trackbed::bench::addStudyBench(bench);
        trackbed::bench::addScalingBench(bench);
        trackbed::bench::addMonteCarloBench(bench);
        try {
            bench.parse(argc, argv);
        } catch (const CLI::ParseError& e) {
            // --help is an "error" with exit code 0 in CLI11.
            const int code = bench.exit(e);
            return code == 0 ? 0 : 2;
        }
        return 0;
    });
}
