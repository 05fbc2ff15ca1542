// Uniform random search: the floor that every optimizer must beat.
#pragma once

#include "objective/input_error.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

struct RandomSearchOptions {
  // Points drawn and evaluated together (one parallel batch), >= 1.
  int batch = 16;

  // The first option out of its range, in words, or nullopt.
  std::optional<objective::InputError> Validate() const;
};

// The option fields of RandomSearchOptions.
const std::vector<OptionField<RandomSearchOptions>>& RandomSearchFields();

// Draws x uniformly in [0,1]^n until the budget is spent.
class RandomSearch : public Optimizer {
 public:
  explicit RandomSearch(RandomSearchOptions options) : options_(CheckedOptions(options)) {}
  std::string Name() const override { return "random"; }
  OptionValues Options() const override {
    return FieldValues("random", RandomSearchFields(), options_);
  }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  RandomSearchOptions options_;
};

}  // namespace gaitopt::optimizers
