#include "optimizers/crs2.hpp"

#include <algorithm>

#include "optimizers/nlopt_runner.hpp"

namespace gaitopt::optimizers {

std::optional<std::string> Crs2Options::Validate() const {
  return ValidateFields("crs2", Crs2Fields(), *this);
}

const std::vector<OptionField<Crs2Options>>& Crs2Fields() {
  static const std::vector<OptionField<Crs2Options>> fields = {
      AutoIntField<Crs2Options>("population", "population (auto: min(10(n+1), budget/5), >= n+1)",
                                &Crs2Options::population, 2, 10000000),
  };
  return fields;
}

int Crs2Population(const Crs2Options& options, int n, long budget) {
  if (options.population) return std::max(*options.population, n + 1);
  return static_cast<int>(std::max<long>(n + 1, std::min<long>(10L * (n + 1), budget / 5)));
}

std::pair<Termination, std::string> Crs2::DoRun(objective::BudgetedProblem& problem,
                                                const RunContext& context) const {
  NloptSetup setup;
  setup.algorithm = nlopt::GN_CRS2_LM;
  setup.population = Crs2Population(options_, problem.Dimension(), problem.Remaining());
  return RunNlopt(setup, problem, context);
}

}  // namespace gaitopt::optimizers
