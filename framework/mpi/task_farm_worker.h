// serveCases: a worker rank's side of the task farm (distributed_sweep.h,
// task_farm_protocol.h). Its `jobs` slots each ask rank 0 for a case, run it with runCase
// (which writes the case folder) in a thread of their own, report the result and ask again,
// until rank 0 tells every slot to stop. The inputs are read when the first case comes.
// The main thread alone calls MPI.
#pragma once

#include "framework/mpi/distributed_sweep.h"

namespace trackbed::mpi {

void serveCases(const InputsLoader& load, int jobs);

} // namespace trackbed::mpi
