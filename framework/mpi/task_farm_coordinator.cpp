#include "framework/mpi/task_farm_coordinator.h"

#include "framework/mpi/task_farm_protocol.h"

#include <chrono>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace trackbed::mpi {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// The result a worker reported for case `i`: a finished case is read back from its folder,
/// as a resumed sweep reads it, so the summary and report get what --jobs gives them.
CaseResult resultFromWorker(const CaseBatch& batch, size_t i, const nlohmann::json& r, int rank,
                            const std::string& outDir) {
    const CaseSpec& spec = batch.cases[i];
    CaseResult result;
    result.spec = spec;
    if (r.at("id").get<std::string>() != spec.id) {
        result.error = "rank " + std::to_string(rank) + " ran \"" + r.at("id").get<std::string>() +
                       "\" for \"" + spec.id + "\": the ranks made different case lists";
        return result;
    }
    if (!r.at("ok").get<bool>()) {
        result.error = r.at("error").get<std::string>();
        return result;
    }
    try {
        return finishedCaseResult(spec, outDir);
    } catch (const std::exception& e) {
        result.error = std::string("rank ") + std::to_string(rank) + " finished the case but its folder " +
                       "cannot be read here (is --out on a file system every rank shares?): " + e.what();
        return result;
    }
}

} // namespace

TaskFarmCoordinator::TaskFarmCoordinator(int size, int localJobs, std::chrono::seconds rankTimeout)
    : size_(size), localJobs_(localJobs), rankTimeout_(rankTimeout) {}

void TaskFarmCoordinator::checkRanksAlive() {
    const Clock::time_point now = Clock::now();
    while (std::optional<Message> beat = tryReceive(MPI_ANY_SOURCE, kHeartbeatTag)) lastHeard_[beat->source] = now;
    for (int rank = 1; rank < size_; ++rank) {
        // Not heard of yet: counted from its first look here (heartbeats queued while rank 0
        // built the model come in with the first look).
        const auto heard = lastHeard_.try_emplace(rank, now).first;
        if (now - heard->second <= rankTimeout_) continue;
        std::string ids;
        for (const std::string& id : casesOfRank_[rank]) ids += (ids.empty() ? "" : ", ") + id;
        std::fprintf(stderr,
                     "trackbed: rank %d has not answered for %lld s (--rank-timeout) while %s; ending the "
                     "job. Finished cases are kept: run the same command again to finish the sweep.\n",
                     rank, static_cast<long long>(rankTimeout_.count()),
                     ids.empty() ? "waiting for a case" : ("running " + ids).c_str());
        std::fflush(stderr);
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
}

std::optional<TaskFarmCoordinator::Request> TaskFarmCoordinator::tryReceiveRequest() {
    std::optional<Message> m = tryReceive(MPI_ANY_SOURCE, kRequestTag);
    if (!m) return std::nullopt;
    const nlohmann::json j = nlohmann::json::parse(m->text);
    slotsOfRank_[m->source] = j.at("slots").get<int>();
    lastHeard_[m->source] = Clock::now();
    if (!j.at("result").is_null()) casesOfRank_[m->source].erase(j.at("result").at("id").get<std::string>());
    return Request{WaitingSlot{m->source, j.at("slot").get<int>()}, j.at("result")};
}

void TaskFarmCoordinator::runBatch(const CaseBatch& batch, const RunSettings& run, Registry& registry) {
    std::mutex mutex; // guards queue, remaining, done, the results and the printing
    std::deque<size_t> queue(batch.todo.begin(), batch.todo.end());
    size_t remaining = batch.todo.size();
    size_t done = 0;
    const Clock::time_point start = Clock::now();
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [key, value] : batch.params.values()) params[key] = value;

    auto take = [&]() -> std::optional<size_t> {
        std::lock_guard<std::mutex> lock(mutex);
        if (queue.empty()) return std::nullopt;
        const size_t i = queue.front();
        queue.pop_front();
        return i;
    };
    auto record = [&](size_t i, CaseResult result, double wall, int rank) {
        std::lock_guard<std::mutex> lock(mutex);
        batch.results[i] = std::move(result);
        --remaining;
        ++done;
        const CaseResult& r = batch.results[i];
        if (!r.ok) {
            std::fprintf(stderr, "[%zu/%zu] %s FAILED (rank %d): %s\n", done, batch.todo.size(),
                         batch.cases[i].id.c_str(), rank, r.error.c_str());
        } else if (!quiet_) {
            const double elapsed = secondsSince(start);
            const double eta = elapsed * double(remaining) / double(done);
            std::fprintf(stderr, "[%zu/%zu] %s done in %.1f s (rank %d); ETA sweep %.0f s\n", done,
                         batch.todo.size(), batch.cases[i].id.c_str(), wall, rank, eta);
        }
    };

    // Rank 0's own threads take from the same queue as the workers.
    std::vector<std::thread> local;
    for (int t = 0; t < localJobs_; ++t) {
        local.emplace_back([&] {
            while (std::optional<size_t> i = take()) {
                const Clock::time_point t0 = Clock::now();
                CaseResult result = runCase(batch.cases[*i], run, registry, ProgressCallback{});
                record(*i, std::move(result), secondsSince(t0), kCoordinatorRank);
            }
        });
    }

    for (;;) {
        {
            std::lock_guard<std::mutex> lock(mutex);
            if (remaining == 0) break;
        }
        bool busy = false;
        while (!waiting_.empty()) {
            const std::optional<size_t> i = take();
            if (!i) break;
            const WaitingSlot w = waiting_.front();
            waiting_.pop_front();
            outbox_.send(w.rank, kReplyTag,
                         nlohmann::json{{"slot", w.slot}, {"case", *i}, {"id", batch.cases[*i].id}, {"params", params}}
                             .dump());
            casesOfRank_[w.rank].insert(batch.cases[*i].id);
            busy = true;
        }
        if (std::optional<Request> request = tryReceiveRequest()) {
            if (!request->result.is_null()) {
                const size_t i = request->result.at("case").get<size_t>();
                record(i, resultFromWorker(batch, i, request->result, request->from.rank, run.outDir),
                       request->result.at("wall_s").get<double>(), request->from.rank);
            }
            waiting_.push_back(request->from);
            busy = true;
        }
        outbox_.progress();
        checkRanksAlive();
        if (!busy) std::this_thread::sleep_for(pollInterval());
    }
    for (auto& t : local) t.join();
}

void TaskFarmCoordinator::stopWorkers() {
    auto stop = [this](const WaitingSlot& w) {
        outbox_.send(w.rank, kReplyTag, nlohmann::json{{"slot", w.slot}, {"stop", true}}.dump());
        ++stoppedOfRank_[w.rank];
    };
    for (const WaitingSlot& w : waiting_) stop(w);
    waiting_.clear();
    auto allStopped = [this] {
        for (int rank = 1; rank < size_; ++rank) {
            const auto slots = slotsOfRank_.find(rank);
            if (slots == slotsOfRank_.end() || stoppedOfRank_[rank] < slots->second) return false;
        }
        return true;
    };
    // A slot still running a case of a batch that failed midway asks once more when it is done.
    while (!allStopped()) {
        if (std::optional<Request> request = tryReceiveRequest()) stop(request->from);
        else std::this_thread::sleep_for(pollInterval());
        outbox_.progress();
        checkRanksAlive();
    }
    outbox_.drain();
}

} // namespace trackbed::mpi
