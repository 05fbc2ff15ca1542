// Rank 0's side of the MPI pool: the process's Evaluator over every rank.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "objective/evaluator.hpp"

namespace gaitopt::mpi {

// What rank 0 knows of one rank: its process and machine (exchanged at start).
struct Peer {
  long pid = 0;
  std::string host;
  // True when it runs on rank 0's machine (then rank 0 can see its process end).
  bool same_host = false;
};

// Rank 0's evaluator: a queue of points served by `threads` local threads and by the `threads`
// workers of every other rank of `peers` (MPI initialized; peers[r] describes rank r). Starts
// the workers; destroying it sends them stop. A worker rank on rank 0's machine whose process
// ends is named on stderr at once, with `resume` (the command that resumes the job), and its
// points go to the other workers.
std::unique_ptr<objective::Evaluator> MakePool(int threads, std::vector<Peer> peers,
                                               std::string resume);

// Tells every worker rank of `size` to stop (when no pool was made).
void StopWorkers(int size);

}  // namespace gaitopt::mpi
