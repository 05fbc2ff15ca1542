// Sending and receiving the pool's messages over MPI_COMM_WORLD (rank 0 and the workers). The
// session sets MPI_ERRORS_RETURN on it, so a failed call is an exception naming the peer instead
// of an abort.
#pragma once

#include <mpi.h>

#include <chrono>
#include <list>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpi/mpi_wire.hpp"

namespace gaitopt::mpi {

// Shortest sleep of a polling loop with nothing to do (when an answer or a point is due): short
// against an evaluation (milliseconds for the gait).
constexpr auto kIdle = std::chrono::microseconds(50);
// Longest sleep of a polling loop that expects nothing soon: each look costs the evaluating
// threads a context switch, so an idle loop looks at most this often.
constexpr auto kSlowPoll = std::chrono::microseconds(1000);

// A failed MPI call with the rank it talked to (-1: any rank).
class TransportError : public std::runtime_error {
 public:
  TransportError(int rank, const std::string& what) : std::runtime_error(what), rank_(rank) {}
  int Rank() const { return rank_; }

 private:
  int rank_;
};

inline void Check(int code, int rank, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw TransportError(rank, std::string(what) +
                                 (rank >= 0 ? " rank " + std::to_string(rank) : std::string()) +
                                 " failed: " + std::string(text, static_cast<std::size_t>(length)));
}

inline void Send(const Buffer& b, int rank, int tag) {
  Check(MPI_Send(b.Bytes().data(), static_cast<int>(b.Bytes().size()), MPI_BYTE, rank, tag,
                 MPI_COMM_WORLD),
        rank, "MPI send to");
}

// Sends that never wait for their receiver (MPI_Isend; a blocking MPI_Send of Open MPI's shared
// memory transport can wait until the receiver enters MPI, i.e. until a worker evaluating inline
// finishes its point): each message stays here until MPI is done with it.
class Outbox {
 public:
  void Post(Buffer message, int rank, int tag) {
    pending_.push_back({std::move(message), rank, MPI_REQUEST_NULL});
    Pending& p = pending_.back();
    const int code = MPI_Isend(p.message.Bytes().data(), static_cast<int>(p.message.Bytes().size()),
                               MPI_BYTE, rank, tag, MPI_COMM_WORLD, &p.request);
    if (code != MPI_SUCCESS) pending_.pop_back();
    Check(code, rank, "MPI send to");
  }
  // Forgets the sends MPI has completed; TransportError naming the rank of a failed one.
  void Progress() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      MPI_Status status;
      const int code = MPI_Test(&it->request, &done, &status);
      const int rank = it->rank;
      if (code != MPI_SUCCESS || done) it = pending_.erase(it);
      Check(code, rank, "MPI send to");
      if (!done) ++it;
    }
  }
  // Gives up the sends to `rank` (it is lost; MPI frees them when it can).
  void Abandon(int rank) {
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->rank != rank) {
        ++it;
        continue;
      }
      MPI_Request_free(&it->request);
      it = pending_.erase(it);
    }
  }
  bool Empty() const { return pending_.empty(); }

 private:
  struct Pending {
    Buffer message;
    int rank;
    MPI_Request request;
  };
  std::list<Pending> pending_;  // a list: MPI holds the addresses of the messages
};

// True (and `status` filled) when a message from `source` (MPI_ANY_SOURCE: any rank) waits.
inline bool Probe(int source, MPI_Status* status) {
  int flag = 0;
  Check(MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, status),
        source == MPI_ANY_SOURCE ? -1 : source, "MPI probe of");
  return flag != 0;
}

// Receives the probed message.
inline std::vector<char> Receive(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::vector<char> bytes(static_cast<std::size_t>(count));
  Check(MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        probed.MPI_SOURCE, "MPI receive from");
  return bytes;
}

}  // namespace gaitopt::mpi
