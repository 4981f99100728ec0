// TaskFarmCoordinator: rank 0's side of the task farm (distributed_sweep.h,
// task_farm_protocol.h). runBatch is the sweep's CaseScheduler: it hands the batch's cases
// out one at a time to the worker slots that ask and to rank 0's own threads, and returns
// when every result is in. Worker slots that ask while nothing is left wait for the next
// batch; stopWorkers tells each of them to stop once the sweep is over (or has failed).
// A rank that has sent nothing for `rankTimeout` (it sends a heartbeat every few seconds,
// running a case or not) ends the job (MPI_Abort) with a message naming it and its cases:
// their folders stay `.partial` and the next run runs them. Giving its cases to another rank
// instead would not be safe: the silent rank might wake up and write the same folders.
#pragma once

#include "framework/mpi/mpi_session.h"
#include "framework/run/sweep_runner.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace trackbed::mpi {

class TaskFarmCoordinator {
public:
    /// `size` ranks in all; `localJobs` (≥ 1) cases at a time in rank 0's own threads.
    TaskFarmCoordinator(int size, int localJobs, std::chrono::seconds rankTimeout);
    /// Quiet: only failed cases are printed.
    void setQuiet(bool quiet) { quiet_ = quiet; }

    void runBatch(const CaseBatch& batch, const RunSettings& run, Registry& registry);

    /// Answers every worker slot, waiting and future, with "stop"; returns when each rank's
    /// slots have all been told.
    void stopWorkers();

private:
    struct WaitingSlot {
        int rank;
        int slot;
    };
    struct Request {
        WaitingSlot from;
        nlohmann::json result; ///< null on a slot's first request
    };
    std::optional<Request> tryReceiveRequest();
    /// Takes the heartbeats that have come in; MPI_Abort if a rank is silent.
    void checkRanksAlive();

    int size_;
    int localJobs_;
    bool quiet_ = false;
    Outbox outbox_;
    std::deque<WaitingSlot> waiting_;
    std::map<int, int> slotsOfRank_;   ///< announced in each rank's requests
    std::map<int, int> stoppedOfRank_; ///< slots told to stop
    std::chrono::seconds rankTimeout_;
    std::map<int, std::chrono::steady_clock::time_point> lastHeard_;
    std::map<int, std::set<std::string>> casesOfRank_; ///< handed out, no result yet
};

} // namespace trackbed::mpi
