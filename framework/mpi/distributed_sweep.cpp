#include "framework/mpi/distributed_sweep.h"

#include "framework/mpi/task_farm_coordinator.h"
#include "framework/mpi/task_farm_protocol.h"
#include "framework/mpi/task_farm_worker.h"

namespace trackbed::mpi {

int runDistributedSweep(const InputsLoader& load, int jobs, std::chrono::seconds rankTimeout, int rank, int size) {
    if (rank != kCoordinatorRank) {
        serveCases(load, jobs);
        return 0;
    }
    TaskFarmCoordinator coordinator(size, jobs, rankTimeout);
    int failed = 0;
    try {
        SweepInputs in = load();
        coordinator.setQuiet(in.options.quiet);
        in.options.scheduler = [&coordinator](const CaseBatch& batch, const RunSettings& run, Registry& reg) {
            coordinator.runBatch(batch, run, reg);
        };
        failed = runSweep(*in.scenario, in.params, in.options, *in.registry);
    } catch (...) {
        // Bad input or a failed report: the workers, waiting for their first case or for
        // the next batch, are released before the error is reported.
        coordinator.stopWorkers();
        throw;
    }
    coordinator.stopWorkers();
    return failed;
}

} // namespace trackbed::mpi
