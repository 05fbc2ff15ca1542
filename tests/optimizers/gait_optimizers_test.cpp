// Every optimizer on the real gait objective, small budget, fast settings.
#include <gtest/gtest.h>

#include "objective/gait_problem.hpp"
#include "objective/thread_pool.hpp"
#include "optimizers/registry.hpp"

namespace gaitopt::optimizers {
namespace {

objective::GaitSettings FastSettings() {
  objective::GaitSettings s;
  s.sim.step_time = 0.1;
  s.sim.settle_time = 0.1;
  return s;
}

// The first evaluation of a run.
class FirstEvaluation : public objective::EvaluationSink {
 public:
  void OnEvaluation(const objective::BudgetedProblem&, long index, const std::vector<double>& x,
                    const objective::Evaluation& e) override {
    if (index == 1) first = {x, e};
  }
  std::optional<objective::Scored> first;
};

struct GaitRun {
  RunResult result;
  std::optional<objective::Scored> first;
};

GaitRun RunOnGait(const objective::Problem& problem, const std::string& name,
                  const OptionValues& settings, long budget) {
  objective::ThreadPool pool(2);
  FirstEvaluation sink;
  objective::BudgetedProblem budgeted(problem, budget, &pool, &sink);
  return {MakeOptimizer(name, settings)->Run(budgeted, {1, std::nullopt}), sink.first};
}

// Budget 60, seed 1 (the manual gait's fitness is 0.2 here). Measured best feasible values,
// seed 1: random 0.240, ssga 0.266, cmaes 0.276, crs2 = isres 0.261 (both spend 60 on their
// initial sample of n + 1), ceres 0.242, cmaes>ceres 0.254; over seeds 1-5 the lowest is ceres'
// 0.216. Every one ends at least 0.02 above the manual gait.
TEST(GaitOptimizers, EveryOptimizerEndsFeasibleAboveTheManualGaitByAMargin) {
  const objective::GaitProblem problem(FastSettings());
  const double manual = problem.Evaluate(problem.Centre()).value;
  const long budget = 60;
  for (const std::string name :
       {"random", "ssga", "cmaes", "crs2", "isres", "ceres", "cmaes>ceres"}) {
    const RunResult r = RunOnGait(problem, name, {}, budget).result;
    EXPECT_EQ(r.evaluations, budget) << name;
    ASSERT_TRUE(r.best_feasible.has_value()) << name;
    std::printf("%-12s best feasible %.4f (manual %.4f)\n", name.c_str(), r.best_feasible->value,
                manual);
    EXPECT_GE(r.best_feasible->value, manual + 0.02) << name;
  }
}

// Started from the manual gait (ssga with it in the population, cmaes with it as the mean),
// ssga and cmaes reach the level measured with seed 1 and 60 evaluations (ssga 0.262, cmaes
// 0.276; over seeds 1-5 at least 0.246 and 0.251), 0.25 with the slack.
TEST(GaitOptimizers, SsgaAndCmaesFromTheManualGaitReachTheMeasuredLevel) {
  const objective::GaitProblem problem(FastSettings());
  const double manual = problem.Evaluate(problem.Centre()).value;
  const GaitRun ssga = RunOnGait(problem, "ssga", {{"ssga.include_centre", "true"}}, 60);
  ASSERT_TRUE(ssga.first.has_value());
  EXPECT_EQ(ssga.first->x, problem.Centre());  // the manual gait is evaluated first
  EXPECT_EQ(ssga.first->evaluation.value, manual);
  const GaitRun cmaes = RunOnGait(problem, "cmaes", {}, 60);
  for (const auto* run : {&ssga, &cmaes}) {
    ASSERT_TRUE(run->result.best_feasible.has_value());
    EXPECT_GE(run->result.best_feasible->value, 0.25);
    EXPECT_GT(run->result.best_feasible->value, manual + 0.05);
  }
}

}  // namespace
}  // namespace gaitopt::optimizers
