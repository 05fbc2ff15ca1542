#include "optimizers/random_search.hpp"

#include <random>

namespace gaitopt::optimizers {

std::optional<objective::InputError> RandomSearchOptions::Validate() const {
  return ValidateFields("random", RandomSearchFields(), *this);
}

const std::vector<OptionField<RandomSearchOptions>>& RandomSearchFields() {
  static const std::vector<OptionField<RandomSearchOptions>> fields = {
      IntField<RandomSearchOptions>("batch", "points per parallel batch",
                                    &RandomSearchOptions::batch, 1, 100000),
  };
  return fields;
}

std::pair<Termination, std::string> RandomSearch::DoRun(objective::BudgetedProblem& problem,
                                                        const RunContext& context) const {
  std::mt19937_64 rng(context.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = problem.Dimension();
  while (problem.Remaining() > 0) {
    const long count = std::min<long>(options_.batch, problem.Remaining());
    std::vector<std::vector<double>> xs(count, std::vector<double>(n));
    for (auto& x : xs)
      for (auto& v : x) v = unit(rng);
    problem.EvaluateBatch(xs);
  }
  return {Termination::kBudgetExhausted, ""};
}

}  // namespace gaitopt::optimizers
