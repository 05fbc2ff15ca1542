// Rank 0's side of the MPI pool: the process's Evaluator over every rank.
#pragma once

#include <memory>

#include "objective/evaluator.hpp"

namespace gaitopt::mpi {

// Rank 0's evaluator: a queue of points served by `threads` local threads and by the `threads`
// workers of every other rank of `size` (MPI initialized). Starts the workers; destroying it
// sends them stop.
std::unique_ptr<objective::Evaluator> MakePool(int threads, int size);

// Tells every worker rank of `size` to stop (when no pool was made).
void StopWorkers(int size);

}  // namespace gaitopt::mpi
