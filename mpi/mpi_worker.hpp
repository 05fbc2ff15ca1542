// A worker rank's side of the MPI pool.
#pragma once

namespace gaitopt::mpi {

// Evaluates what rank 0 sends (MPI initialized, rank != 0) until it says stop; returns 0.
int ServeRankZero();

}  // namespace gaitopt::mpi
