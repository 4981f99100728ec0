#include "framework/mpi/task_farm_worker.h"

#include "framework/mpi/mpi_session.h"
#include "framework/mpi/task_farm_protocol.h"
#include "framework/run/process_model_store.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace trackbed::mpi {

namespace {

using Clock = std::chrono::steady_clock;

/// One case at a time in a thread; `finished` is set when `result` may be read.
struct Slot {
    std::thread thread;
    std::atomic<bool> finished{false};
    nlohmann::json result;
};

/// The case lists of the batches seen so far, keyed by their parameter values: each batch's
/// list is made once per rank, from this rank's parameters with the values that differ set.
class CaseLists {
public:
    CaseLists(const Scenario& scenario, const ParameterSet& params, const std::string& scenarioName)
        : scenario_(scenario), params_(params), scenarioName_(scenarioName) {}

    /// Throws what sweepCases throws.
    const std::vector<CaseSpec>& of(const nlohmann::json& values) {
        const std::string key = values.dump();
        auto it = lists_.find(key);
        if (it != lists_.end()) return it->second;
        ParameterSet batch = params_;
        const std::map<std::string, std::string> mine = params_.values();
        for (auto v = values.begin(); v != values.end(); ++v) {
            const auto own = mine.find(v.key());
            if (own == mine.end() || own->second != v.value().get<std::string>())
                batch.set(v.key(), v.value().get<std::string>(), "rank 0's batch");
        }
        return lists_.emplace(key, sweepCases(scenario_, batch, scenarioName_)).first->second;
    }

private:
    const Scenario& scenario_;
    const ParameterSet& params_;
    const std::string& scenarioName_;
    std::map<std::string, std::vector<CaseSpec>> lists_;
};

nlohmann::json failedResult(size_t index, const std::string& id, const std::string& error) {
    return {{"case", index}, {"id", id}, {"ok", false}, {"error", error}, {"wall_s", 0.0}};
}

/// This rank's inputs, read on first use; a rank that cannot read what rank 0 read (a file
/// missing on its node) fails every case it is given, with the reason.
class RankInputs {
public:
    explicit RankInputs(const InputsLoader& load) : load_(load) {}

    /// The case `index` of the batch with parameter values `values`; throws with the reason
    /// when there is none.
    const CaseSpec& caseOf(const nlohmann::json& values, size_t index) {
        if (!in_ && error_.empty()) {
            try {
                in_ = load_();
                if (in_->options.run.models == nullptr) in_->options.run.models = &store_;
                lists_.emplace(*in_->scenario, in_->params, in_->options.scenarioName);
            } catch (const std::exception& e) {
                in_.reset();
                error_ = e.what();
            }
        }
        if (!in_) throw std::runtime_error("rank " + std::to_string(rank()) + " cannot read the inputs: " + error_);
        const std::vector<CaseSpec>& cases = lists_->of(values);
        if (index >= cases.size())
            throw std::runtime_error("case " + std::to_string(index) + " is not in the case list of rank " +
                                     std::to_string(rank()));
        return cases[index];
    }
    const RunSettings& run() const { return in_->options.run; }
    Registry& registry() { return *in_->registry; }

private:
    static int rank() {
        int r = 0;
        MPI_Comm_rank(MPI_COMM_WORLD, &r);
        return r;
    }
    const InputsLoader& load_;
    // The rank's own model store: the reduced model is loaded from the cache once per rank.
    ProcessModelStore store_;
    std::optional<SweepInputs> in_;
    std::optional<CaseLists> lists_;
    std::string error_;
};

} // namespace

void serveCases(const InputsLoader& load, int jobs) {
    jobs = std::max(1, jobs);
    RankInputs inputs(load);
    std::vector<std::unique_ptr<Slot>> slots;
    Outbox outbox;
    auto ask = [&](int slot, const nlohmann::json& result) {
        outbox.send(kCoordinatorRank, kRequestTag,
                    nlohmann::json{{"slot", slot}, {"slots", jobs}, {"result", result}}.dump());
    };
    for (int s = 0; s < jobs; ++s) {
        slots.push_back(std::make_unique<Slot>());
        ask(s, nullptr);
    }

    int stopped = 0;
    Clock::time_point lastBeat = Clock::now();
    while (stopped < jobs) {
        bool busy = false;
        if (Clock::now() - lastBeat >= kHeartbeatInterval) {
            outbox.send(kCoordinatorRank, kHeartbeatTag, "");
            lastBeat = Clock::now();
        }
        for (int s = 0; s < jobs; ++s) {
            Slot& slot = *slots[s];
            if (!slot.finished.load()) continue;
            slot.thread.join();
            slot.finished = false;
            ask(s, slot.result);
            busy = true;
        }
        if (std::optional<Message> m = tryReceive(kCoordinatorRank, kReplyTag)) {
            busy = true;
            const nlohmann::json reply = nlohmann::json::parse(m->text);
            Slot& slot = *slots[reply.at("slot").get<size_t>()];
            if (reply.value("stop", false)) {
                ++stopped;
            } else {
                const size_t index = reply.at("case").get<size_t>();
                const std::string id = reply.at("id").get<std::string>();
                const CaseSpec* spec = nullptr;
                std::string error;
                try {
                    spec = &inputs.caseOf(reply.at("params"), index);
                } catch (const std::exception& e) {
                    error = e.what();
                }
                slot.thread = std::thread([&slot, &inputs, spec, index, id, error] {
                    if (spec == nullptr) {
                        slot.result = failedResult(index, id, error);
                    } else {
                        const Clock::time_point t0 = Clock::now();
                        const CaseResult r = runCase(*spec, inputs.run(), inputs.registry(), ProgressCallback{});
                        slot.result = {{"case", index},
                                       {"id", r.spec.id},
                                       {"ok", r.ok},
                                       {"error", r.error},
                                       {"wall_s", std::chrono::duration<double>(Clock::now() - t0).count()}};
                    }
                    slot.finished = true;
                });
            }
        }
        outbox.progress();
        if (!busy) std::this_thread::sleep_for(pollInterval());
    }
    outbox.drain();
}

} // namespace trackbed::mpi
