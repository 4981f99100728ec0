// runDistributedSweep: a sweep spread over the ranks of an MPI job as a task farm
// (`mpirun -n N trackbed run …`, docs/cluster.md).
//
// Rank 0 runs the sweep exactly as `trackbed run --jobs` does (runSweep: inputs checked,
// track models built or loaded once, finished cases reused, `.partial` folders removed,
// summary.json and the report written); only the cases of each batch go out, one at a time
// to whichever rank asks next, so faster ranks take more. Rank 0 runs cases too, in its own
// threads: its hand-outs are a few messages per case of seconds to minutes, so a rank kept
// for coordinating alone would leave a core idle. Rank 0 alone reads and checks the inputs;
// the other ranks read them when the first case comes (so bad input is one message and one
// exit code 2, and their processes wait meanwhile without spinning), make the same case list
// from the same parameters (sweepCases), run what they are given with runCase (which writes
// the case folder atomically, as with --jobs) and load the reduced model from the cache
// rank 0 filled.
#pragma once

#include "framework/run/sweep_runner.h"

#include <chrono>
#include <functional>

namespace trackbed::mpi {

/// Reads and checks a sweep's inputs (throws InputError for bad input).
using InputsLoader = std::function<SweepInputs()>;

/// Runs the sweep as rank `rank` of `size` ranks (size ≥ 2), `jobs` (≥ 1) cases at a time on
/// each rank; a rank that holds cases and is silent for `rankTimeout` ends the job
/// (task_farm_coordinator.h). Returns, on rank 0, the number of failed cases; 0 on the others.
int runDistributedSweep(const InputsLoader& load, int jobs, std::chrono::seconds rankTimeout, int rank, int size);

} // namespace trackbed::mpi
