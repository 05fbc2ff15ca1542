#include "optimizers/isres.hpp"

#include <algorithm>

#include "optimizers/nlopt_runner.hpp"

namespace gaitopt::optimizers {

std::optional<std::string> IsresOptions::Validate() const {
  return ValidateFields("isres", IsresFields(), *this);
}

const std::vector<OptionField<IsresOptions>>& IsresFields() {
  static const std::vector<OptionField<IsresOptions>> fields = {
      AutoIntField<IsresOptions>("population", "population (auto: min(20(n+1), budget/10), >= n+1)",
                                 &IsresOptions::population, 2, 10000000),
  };
  return fields;
}

int IsresPopulation(const IsresOptions& options, int n, long budget) {
  if (options.population) return *options.population;
  return static_cast<int>(std::max<long>(n + 1, std::min<long>(20L * (n + 1), budget / 10)));
}

std::pair<Termination, std::string> Isres::DoRun(objective::BudgetedProblem& problem,
                                                 const RunContext& context) const {
  NloptSetup setup;
  setup.algorithm = nlopt::GN_ISRES;
  setup.population = IsresPopulation(options_, problem.Dimension(), problem.Remaining());
  setup.native_constraints = problem.NumConstraints() > 0;
  return RunNlopt(setup, problem, context);
}

}  // namespace gaitopt::optimizers
