// Sending and receiving the pool's messages over MPI_COMM_WORLD (rank 0 and the workers). The
// session sets MPI_ERRORS_RETURN on it, so a failed call is an exception naming the peer instead
// of an abort.
#pragma once

#include <mpi.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpi/mpi_wire.hpp"

namespace gaitopt::mpi {

// Sleep of a polling loop with nothing to do: short against an evaluation (milliseconds for
// the gait), long enough to leave the core to the evaluating threads.
constexpr auto kIdle = std::chrono::microseconds(50);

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
