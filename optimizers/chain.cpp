#include "optimizers/chain.hpp"

#include <cmath>

namespace gaitopt::optimizers {

std::optional<objective::InputError> ChainOptions::Validate() const {
  return ValidateFields("chain", ChainFields(), *this);
}

const std::vector<OptionField<ChainOptions>>& ChainFields() {
  static const std::vector<OptionField<ChainOptions>> fields = {
      RealField<ChainOptions>("split", "budget fraction of the first optimizer",
                              &ChainOptions::split, 0, 1, true, true),
  };
  return fields;
}

OptionValues Chain::Options() const {
  OptionValues all = FieldValues("chain", ChainFields(), options_);
  for (auto& kv : first_->Options()) all.push_back(kv);
  for (auto& kv : second_->Options()) all.push_back(kv);
  return all;
}

std::pair<Termination, std::string> Chain::DoRun(objective::BudgetedProblem& problem,
                                                 const RunContext& context) const {
  const long total = problem.Remaining();
  const long first_budget =
      std::max(1L, static_cast<long>(std::floor(options_.split * static_cast<double>(total))));
  problem.SetStageLimit(problem.Used() + first_budget);
  const RunResult a = first_->Run(problem, {DeriveSeed(context.seed, 0), context.x0});
  problem.SetStageLimit(std::nullopt);
  if (a.termination == Termination::kFailed)
    return {a.termination, first_->Name() + ": " + a.message};
  RunContext next{DeriveSeed(context.seed, 1), a.best_x};
  if (a.best_x.empty()) next.x0.reset();
  const RunResult b = second_->Run(problem, next);
  return {b.termination, first_->Name() + " used " + std::to_string(a.evaluations) + ", " +
                             second_->Name() + " used " + std::to_string(b.evaluations) +
                             " evaluations (" + b.message + ")"};
}

}  // namespace gaitopt::optimizers
