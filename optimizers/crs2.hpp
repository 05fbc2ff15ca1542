// NLopt's controlled random search with local mutation (GN_CRS2_LM).
#pragma once

#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

struct Crs2Options {
  // Population; auto: NLopt's 10 (n + 1), capped at a fifth of the budget so that at least
  // 80 % of it goes to iterations, never below n + 1 (CRS2's minimum).
  std::optional<int> population;

  // The first option out of its range, in words, or nullopt.
  std::optional<std::string> Validate() const;
};

const std::vector<OptionField<Crs2Options>>& Crs2Fields();
// The population used for dimension n and budget (see Crs2Options::population).
int Crs2Population(const Crs2Options& options, int n, long budget);

// Handles constraints through the problem's penalized value (CRS2 has none natively).
class Crs2 : public Optimizer {
 public:
  explicit Crs2(Crs2Options options) : options_(CheckedOptions(options)) {}
  std::string Name() const override { return "crs2"; }
  OptionValues Options() const override { return FieldValues("crs2", Crs2Fields(), options_); }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  Crs2Options options_;
};

}  // namespace gaitopt::optimizers
