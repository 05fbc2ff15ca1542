// NLopt's derivative-free algorithms as gaitopt optimizers "nlopt.<NAME>", and crs2 and isres
// (two of them with gaitopt's populations): one adapter, one table (nlopt_catalogue.cpp), all
// run by the one NLopt runner (nlopt_runner.hpp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "objective/input_error.hpp"
#include "optimizers/entry.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

// Options of one catalogue algorithm; each row uses the subset that applies to it.
struct NloptOptions {
  // Population (CRS2, ISRES, ESCH; points per MLSL iteration), >= 1 (CRS2: >= n + 1, checked
  // against the problem's dimension n); auto: NLopt's own default (crs2, isres: gaitopt's).
  std::optional<int> population;
  // Relative x tolerance of the local (LN_) algorithms: once met, the algorithm returns and the
  // runner restarts it from a random point. NLopt's default is 0 (off), with which a converged
  // local search grinds on (NEWUOA_BOUND's bounded subproblem then takes seconds per step);
  // [0, 1), 0: off.
  double xtol_rel = 1e-6;
  // Subsidiary local algorithm of MLSL and AUGLAG (a derivative-free NLopt LN_ algorithm).
  std::string local = "LN_COBYLA";
  // The local algorithm's relative x tolerance, (0, 1): NLopt has no default, and without one
  // the first local search would spend the whole budget.
  double local_xtol_rel = 1e-4;

  // The first field out of its range (named with its value and the expected range), or
  // nullopt. Every field is checked, also those a row does not use.
  std::optional<objective::InputError> Validate() const;
};

// The registry entries of every catalogue algorithm built into this NLopt ("nlopt.GN_DIRECT_L",
// ...; GN_AGS only when NLopt was compiled with it).
const std::vector<OptimizerEntry>& NloptEntries();
// The registry entries of crs2 and isres: GN_CRS2_LM and GN_ISRES of the catalogue with
// populations sized by gaitopt for the budget.
const std::vector<OptimizerEntry>& GaitoptNloptEntries();

// Builds "nlopt.<NAME>", "crs2" or "isres" with the settings "<that name>.KEY"; throws
// std::invalid_argument on an unknown name or key (listing the valid ones) or a bad value (with
// its range).
std::unique_ptr<Optimizer> MakeNloptOptimizer(const std::string& name,
                                              const OptionValues& settings);

}  // namespace gaitopt::optimizers
