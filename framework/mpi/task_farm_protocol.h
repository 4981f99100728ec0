// The messages of the task farm (distributed_sweep.h), JSON text on MPI_COMM_WORLD.
//
//   worker slot → rank 0, kRequestTag: {"slot": s, "slots": J, "result": null | R}
//       R = {"case": index, "id": case id, "ok": bool, "error": text, "wall_s": seconds}
//       Each of a rank's J slots asks once at start and once after every case it ran.
//   rank 0 → worker, kReplyTag: {"slot": s, "case": index, "id": case id, "params": {k: v}}
//       or {"slot": s, "stop": true}. Every request gets exactly one reply; "params" are the
//       batch's parameter values as text (with the seed stopping rule each batch has its own
//       seed list), from which the worker makes the same case list as rank 0.
//   worker → rank 0, kHeartbeatTag: "" every kHeartbeatInterval, from the worker's main
//       thread, which never runs a case: a rank that stops sending (stopped, hung, its node
//       cut off) is given up after --rank-timeout.
#pragma once

#include <chrono>

namespace trackbed::mpi {

inline constexpr int kCoordinatorRank = 0;
inline constexpr int kRequestTag = 1;
inline constexpr int kReplyTag = 2;
inline constexpr int kHeartbeatTag = 3;
// A few per minute cost nothing; the timeout is many of them (one late beat on a loaded
// node is not a lost rank).
inline constexpr std::chrono::seconds kHeartbeatInterval{2};

} // namespace trackbed::mpi
