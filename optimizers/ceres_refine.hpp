// Local refinement with Ceres' line-search minimizer (L-BFGS) and central differences.
#pragma once

#include "objective/input_error.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

struct CeresOptions {
  // Central-difference step in x (box units), (0, 0.5). Each gradient costs 2n evaluations
  // plus the value; near a bound the difference becomes one-sided.
  double step = 1e-3;
  // L-BFGS memory (Ceres max_lbfgs_rank), [1, 100].
  int lbfgs_rank = 20;
  // Standard deviation (box units) of the Gaussian probes that spend a remainder too small for
  // another gradient, and of the restart perturbation after Ceres converges, (0, 1].
  double probe_sigma = 0.02;

  // The first option out of its range, in words, or nullopt.
  std::optional<objective::InputError> Validate() const;
};

const std::vector<OptionField<CeresOptions>>& CeresFields();

// Minimizes the cost (penalized value, negated for maximized problems: an unknown optimum
// needs no target, so it is a GradientProblem, not least squares) over u in R^n with the
// bounds honoured by the smooth map x = (1 + sin u) / 2. Starts at the chain's point or the
// centre. When Ceres stops with budget left it restarts from the best point perturbed by
// probe_sigma; a remainder smaller than one gradient is spent on Gaussian probes around the
// best point. Stops exactly at the budget.
class CeresRefine : public Optimizer {
 public:
  explicit CeresRefine(CeresOptions options) : options_(CheckedOptions(options)) {}
  std::string Name() const override { return "ceres"; }
  OptionValues Options() const override { return FieldValues("ceres", CeresFields(), options_); }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  CeresOptions options_;
};

}  // namespace gaitopt::optimizers
