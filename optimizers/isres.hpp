// NLopt's improved stochastic ranking evolution strategy (GN_ISRES), with native constraints.
#pragma once

#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

struct IsresOptions {
  // Population per generation; auto: NLopt's 20 (n + 1), capped at a tenth of the budget so a
  // run sees at least 10 generations, never below n + 1.
  std::optional<int> population;

  // The first option out of its range, in words, or nullopt.
  std::optional<std::string> Validate() const;
};

const std::vector<OptionField<IsresOptions>>& IsresFields();
// The population used for dimension n and budget (see IsresOptions::population).
int IsresPopulation(const IsresOptions& options, int n, long budget);

// Receives the problem's inequality constraint natively (stochastic ranking) and the raw value.
class Isres : public Optimizer {
 public:
  explicit Isres(IsresOptions options) : options_(CheckedOptions(options)) {}
  std::string Name() const override { return "isres"; }
  OptionValues Options() const override { return FieldValues("isres", IsresFields(), options_); }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  IsresOptions options_;
};

}  // namespace gaitopt::optimizers
