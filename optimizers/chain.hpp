// "A>B": A spends a fraction of the budget, B starts from A's best and spends the rest.
#pragma once

#include <memory>

#include "objective/input_error.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

struct ChainOptions {
  // Fraction of the budget given to the first optimizer, (0, 1).
  double split = 0.8;

  // The first option out of its range, in words, or nullopt.
  std::optional<objective::InputError> Validate() const;
};

const std::vector<OptionField<ChainOptions>>& ChainFields();

class Chain : public Optimizer {
 public:
  Chain(std::unique_ptr<Optimizer> first, std::unique_ptr<Optimizer> second, ChainOptions options)
      : first_(std::move(first)), second_(std::move(second)), options_(CheckedOptions(options)) {}
  std::string Name() const override { return first_->Name() + ">" + second_->Name(); }
  OptionValues Options() const override;
  // The first optimizer's problem with the dimension, else the second's.
  std::optional<std::string> CheckDimension(int dimension) const override {
    if (auto problem = first_->CheckDimension(dimension)) return problem;
    return second_->CheckDimension(dimension);
  }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  std::unique_ptr<Optimizer> first_, second_;
  ChainOptions options_;
};

}  // namespace gaitopt::optimizers
