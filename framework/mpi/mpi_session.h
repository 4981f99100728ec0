// MpiSession: MPI for the lifetime of one distributed sweep (docs/cluster.md). MPI is started
// with MPI_THREAD_FUNNELED: the cases run in threads of a rank, but only the thread that made
// the session calls MPI. Every wait polls and sleeps instead of blocking inside MPI, because
// Open MPI's blocking calls spin a core at 100 % — a rank waiting minutes for the reduced
// model to be built, or for the report, would take a core from the ranks that work.
#pragma once

#include <mpi.h>

#include <chrono>
#include <list>
#include <optional>
#include <string>

namespace trackbed::mpi {

class MpiSession {
public:
    /// `endTimeout`: how long rank 0 waits at the end for the other ranks before it ends the
    /// job (MPI_Abort) with a message; the other ranks wait for rank 0 as long as it takes.
    explicit MpiSession(std::chrono::seconds endTimeout);
    /// Waits (politely) for every rank to arrive here, then finalizes MPI.
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    int rank_ = 0;
    int size_ = 1;
    std::chrono::seconds endTimeout_;
};

/// How long a waiting rank sleeps between two looks at its messages.
std::chrono::milliseconds pollInterval();

/// Completes `request` by testing it every pollInterval(); false if `timeout` passes first.
bool waitPolitely(MPI_Request& request, std::optional<std::chrono::seconds> timeout = std::nullopt);

/// A text message received from `source` (MPI_ANY_SOURCE for any) with `tag`, if one is
/// waiting; never blocks.
struct Message {
    int source = 0;
    std::string text;
};
std::optional<Message> tryReceive(int source, int tag);

/// Messages on their way out (MPI_Isend): each buffer is kept until its send completes, and
/// sending never waits for the receiver, so two ranks that send to each other at once
/// cannot block each other.
class Outbox {
public:
    void send(int destination, int tag, std::string text);
    /// Lets finished sends go; never blocks.
    void progress();
    /// Waits (politely) until every send has completed.
    void drain();

private:
    struct Pending {
        std::string text;
        MPI_Request request = MPI_REQUEST_NULL;
    };
    std::list<Pending> pending_;
};

} // namespace trackbed::mpi
