// Every optimizer on the real gait objective, small budget, fast settings.
#include <gtest/gtest.h>

#include "objective/gait_problem.hpp"
#include "optimizers/registry.hpp"

namespace gaitopt::optimizers {
namespace {

objective::GaitSettings FastSettings() {
  objective::GaitSettings s;
  s.sim.step_time = 0.1;
  s.sim.settle_time = 0.1;
  return s;
}

TEST(GaitOptimizers, EveryOptimizerEndsFeasibleAndNoWorseThanManualOrRandom) {
  const objective::GaitProblem problem(FastSettings());
  const double manual = problem.Evaluate(std::vector<double>(65, 0.5)).value;
  objective::ThreadPool pool(2);
  const long budget = 60;
  auto run = [&](const std::string& name) {
    objective::BudgetedProblem budgeted(problem, budget, &pool);
    return MakeOptimizer(name, {})->Run(budgeted, {1, std::nullopt});
  };
  const RunResult random = run("random");
  ASSERT_TRUE(random.best_feasible.has_value());
  const double floor = std::min(manual, random.best_feasible->value);
  for (const std::string name : {"ssga", "cmaes", "crs2", "isres", "ceres", "cmaes>ceres"}) {
    const RunResult r = run(name);
    EXPECT_EQ(r.evaluations, budget) << name;
    ASSERT_TRUE(r.best_feasible.has_value()) << name;
    std::printf("%-12s best feasible %.4f (manual %.4f, random %.4f)\n", name.c_str(),
                r.best_feasible->value, manual, random.best_feasible->value);
    EXPECT_GE(r.best_feasible->value, floor) << name;
  }
}

}  // namespace
}  // namespace gaitopt::optimizers
