// Shared driver for NLopt's derivative-free algorithms (crs2, isres and the nlopt.* catalogue).
#pragma once

#include <nlopt.hpp>
#include <optional>

#include "optimizers/optimizer.hpp"

namespace gaitopt::optimizers {

// How one NLopt algorithm is run.
struct NloptSetup {
  nlopt::algorithm algorithm = nlopt::GN_CRS2_LM;
  // Population passed to nlopt::opt::set_population (>= n + 1 for CRS2); 0: NLopt's default.
  int population = 0;
  // Pass the problem's inequality constraints natively (ISRES, COBYLA, ...) instead of the
  // penalized cost.
  bool native_constraints = false;
  // Relative x tolerance of the algorithm itself; 0: off (only the budget stops it).
  double xtol_rel = 0;
  // Subsidiary local algorithm (MLSL, AUGLAG) and its relative x tolerance.
  std::optional<nlopt::algorithm> local;
  double local_xtol_rel = 1e-4;
};

// Runs NLopt on [0,1]^n with maxeval = the remaining budget, nlopt::srand(seed) first in this
// thread. When NLopt returns with budget left (converged, or stopped on round-off), it restarts
// from a uniform random point with a derived seed. Exceptions never unwind through NLopt: the
// callbacks store them, force-stop, and they are rethrown here.
std::pair<Termination, std::string> RunNlopt(const NloptSetup& setup,
                                             objective::BudgetedProblem& problem,
                                             const RunContext& context);

}  // namespace gaitopt::optimizers
