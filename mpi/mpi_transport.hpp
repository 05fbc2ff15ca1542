// Sending and receiving the pool's messages over MPI_COMM_WORLD (rank 0 and the workers).
#pragma once

#include <mpi.h>

#include <chrono>
#include <vector>

#include "mpi/mpi_wire.hpp"

namespace gaitopt::mpi {

// Sleep of a polling loop with nothing to do: short against an evaluation (milliseconds for
// the gait), long enough to leave the core to the evaluating threads.
constexpr auto kIdle = std::chrono::microseconds(50);

inline void Send(const Buffer& b, int rank, int tag) {
  MPI_Send(b.Bytes().data(), static_cast<int>(b.Bytes().size()), MPI_BYTE, rank, tag,
           MPI_COMM_WORLD);
}

// Receives the probed message.
inline std::vector<char> Receive(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::vector<char> bytes(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

}  // namespace gaitopt::mpi
