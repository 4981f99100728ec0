// Distributed sweeps (docs/cluster.md): `mpirun --oversubscribe -n 3 trackbed run …` writes what
// `trackbed run --jobs 2` writes, on a tiny sweep (mpi_sweep_support.h): 5 km/h and two seeds
// at 70 and 100 km/h, 5 cases of 1–2 s.
//
// The sweep summary.json is compared byte for byte with no field excluded: the sweep summary
// carries no timing or host field (its writer drops each case's wall_time_s and timing; only
// the case folders' own summary.json keep them, so those are not compared). The report and
// every case's histories.csv are compared byte for byte too, for a plain sweep and for one
// in batches (the seed stopping rule).
#include "mpi_sweep_support.h"

using namespace trackbed::robustness;
using namespace trackbed::robustness::mpi_sweep;

TEST(MpiSweep, ThreeRanksWriteWhatJobs2Writes) {
    const Reference ref = runReference("mpi-sweep-summary", sweepOf("5,70,100"));
    ASSERT_EQ(ref.ids.size(), 5u) << ref.summary;
    // Without --quiet: rank 0's progress lines name the rank that ran each case.
    std::string args = ref.args(ref.dir + "/mpi3");
    args.replace(args.find("--quiet"), 7, "");
    const Outcome r = runMpi(args, ref.dir + "/mpi3.err");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectSameAsJobs2(ref, ref.dir + "/mpi3");
    int ranksSeen = 0;
    for (const char* rank : {"(rank 0)", "(rank 1)", "(rank 2)"}) ranksSeen += r.err.find(rank) != std::string::npos;
    EXPECT_GE(ranksSeen, 2) << "the cases were not shared:\n" << r.err;
    // Rank 0 alone prints the end of the run.
    EXPECT_EQ(r.err.find("results in"), r.err.rfind("results in")) << r.err;
}

TEST(MpiSweep, BadInputIsOneMessageAndExitCode2BeforeAnyFolder) {
    const std::string dir = scratchDir("mpi-sweep-bad-input");
    const Outcome r = runMpi(tinyRunArgs(dir + "/out", "--set cars=0"), dir + "/err");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    const std::string message = "cars = 0: expected an integer in [1, 20]";
    ASSERT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(message), r.err.rfind(message)) << "printed by more than one rank:\n" << r.err;
    EXPECT_FALSE(fs::exists(dir + "/out"));
}

// The seed stopping rule runs the sweep in batches, each with a longer seed list: the worker
// ranks must make each batch's case list from the values rank 0 sends. f = 1e-9 cannot be
// met by 4 seeds, so the rule adds seeds 3 and 4 one at a time and stops at max_seeds.
TEST(MpiSweep, SeedStoppingRuleBatchesWriteWhatJobs2Writes) {
    const std::string stopping = sweepOf("5,100") +
                                 " --set seeds_until_ci=1e-9 --set max_seeds=4 --set seed_batch=1";
    const Reference ref = runReference("mpi-sweep-stopping", stopping);
    ASSERT_EQ(ref.ids.size(), 5u) << ref.summary; // the 5 km/h reference and seeds 1-4
    const Outcome r = runMpi(ref.args(ref.dir + "/mpi3"), ref.dir + "/mpi3.err");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectSameAsJobs2(ref, ref.dir + "/mpi3");
    EXPECT_NE(ref.summary.find("\"stopped_because\": \"max_seeds\""), std::string::npos);
}
