// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun), from the
// environment the launchers set, so that `trackbed run` starts MPI only then and a trackbed
// built without MPI refuses to run one whole sweep per rank into one folder.
#pragma once

namespace trackbed::cli {

/// The number of processes the launcher started (1 when not launched by one, or when it
/// does not say: srun with PMIx).
int launchedProcessCount();

/// True when an MPI launcher started this process, whatever the count.
bool launchedByMpi();

} // namespace trackbed::cli
