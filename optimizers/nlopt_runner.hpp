// Shared driver for NLopt's global algorithms (used by crs2 and isres).
#pragma once

#include <nlopt.hpp>

#include "optimizers/optimizer.hpp"

namespace gaitopt::optimizers {

// How one NLopt algorithm is run.
struct NloptSetup {
  nlopt::algorithm algorithm = nlopt::GN_CRS2_LM;
  // Population passed to nlopt::opt::set_population (>= n + 1 for CRS2).
  int population = 0;
  // Pass the problem's inequality constraints natively (ISRES) instead of the penalized cost.
  bool native_constraints = false;
};

// Runs NLopt on [0,1]^n with maxeval = the remaining budget, nlopt::srand(seed) first in this
// thread. When NLopt returns with budget left, it restarts from a uniform random point with a
// derived seed. Exceptions never unwind through NLopt: the callbacks store them, force-stop,
// and they are rethrown here.
std::pair<Termination, std::string> RunNlopt(const NloptSetup& setup,
                                             objective::BudgetedProblem& problem,
                                             const RunContext& context);

}  // namespace gaitopt::optimizers
