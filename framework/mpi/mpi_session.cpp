#include "framework/mpi/mpi_session.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace trackbed::mpi {

namespace {

// Short against a case (seconds to minutes) and long against a message's flight
// (microseconds): a waiting rank costs almost no CPU and answers within a few ms.
constexpr std::chrono::milliseconds kPollInterval{5};

} // namespace

MpiSession::MpiSession(std::chrono::seconds endTimeout) : endTimeout_(endTimeout) {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("MPI_Init_thread failed");
    if (provided < MPI_THREAD_FUNNELED) {
        MPI_Finalize();
        throw std::runtime_error("the MPI library does not support threads (MPI_THREAD_FUNNELED), "
                                 "which the cases of a rank run in");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
    // MPI_Finalize synchronises the ranks and spins while it waits: meet in a polled barrier
    // first, so that ranks done early do not spin while rank 0 writes the report.
    MPI_Request barrier = MPI_REQUEST_NULL;
    MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
    if (!waitPolitely(barrier, rank_ == 0 ? std::optional(endTimeout_) : std::nullopt)) {
        std::fprintf(stderr,
                     "trackbed: a rank did not reach the end of the job within %lld s (--rank-timeout); "
                     "ending the job\n",
                     static_cast<long long>(endTimeout_.count()));
        std::fflush(stderr);
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    MPI_Finalize();
}

bool waitPolitely(MPI_Request& request, std::optional<std::chrono::seconds> timeout) {
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
        int done = 0;
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done) return true;
        if (timeout && std::chrono::steady_clock::now() - start > *timeout) return false;
        std::this_thread::sleep_for(kPollInterval);
    }
}

std::optional<Message> tryReceive(int source, int tag) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &waiting, &status);
    if (!waiting) return std::nullopt;
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    Message m;
    m.source = status.MPI_SOURCE;
    m.text.resize(static_cast<size_t>(count));
    MPI_Recv(m.text.data(), count, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return m;
}

void Outbox::send(int destination, int tag, std::string text) {
    pending_.push_back(Pending{std::move(text), MPI_REQUEST_NULL});
    Pending& p = pending_.back();
    MPI_Isend(p.text.data(), static_cast<int>(p.text.size()), MPI_CHAR, destination, tag, MPI_COMM_WORLD,
              &p.request);
}

void Outbox::progress() {
    for (auto it = pending_.begin(); it != pending_.end();) {
        int done = 0;
        MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
        it = done ? pending_.erase(it) : std::next(it);
    }
}

void Outbox::drain() {
    for (Pending& p : pending_) waitPolitely(p.request);
    pending_.clear();
}

std::chrono::milliseconds pollInterval() { return kPollInterval; }

} // namespace trackbed::mpi
