// MPI scale-out: one evaluation pool over every rank of an mpirun/srun job.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mpi/mpi_pool.hpp"
#include "objective/evaluator.hpp"

namespace gaitopt::mpi {

// "Open MPI 4.1.4" (the library this build uses), or "" when built without MPI.
std::string LibraryVersion();

// The MPI side of one process. Under mpirun/srun it initializes MPI, checks that every rank
// runs the same binary with the same options, and on rank 0 owns the evaluation pool; started
// alone (or built without MPI) it does nothing.
class Session {
 public:
  Session(int argc, char** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // True when started by mpirun/srun (also with one rank).
  int Rank() const { return rank_; }
  int Size() const { return size_; }
  // Empty when every rank runs the same binary with the same options; otherwise the message
  // that names the first rank that differs (every rank must then return without serving).
  const std::string& Mismatch() const { return mismatch_; }

  // Rank != 0: evaluates what rank 0 sends until it says stop; returns the exit code.
  int ServeAsWorker();
  // Rank 0 of a launched job: the process's evaluator, every rank contributing `threads`
  // workers (created on the first call; later calls return the same pool). nullptr otherwise.
  objective::Evaluator* ProcessEvaluator(int threads);
  // Rank 0: ends the pool and releases the workers (also done by the destructor).
  void Stop();

  // The session of this process (nullptr before one is made or after it ended).
  static Session* Current();

 private:
  bool launched_ = false;
  int rank_ = 0, size_ = 1;
  std::string mismatch_;
  // Rank 0: every rank's process and machine, and this command as a shell line (for the
  // message that names a rank that died).
  std::vector<Peer> peers_;
  std::string resume_;
  std::unique_ptr<objective::Evaluator> pool_;
  bool stopped_ = false;
};

}  // namespace gaitopt::mpi
