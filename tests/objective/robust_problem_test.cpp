// The robust objective (objective/robust_problem.hpp): folds, determinism over threads and the
// flattened batch, the records' simulation count.
#include "objective/robust_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "objective/budgeted_problem.hpp"
#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "objective/thread_pool.hpp"

namespace gaitopt {
namespace {

using objective::GaitSettings;
using objective::RobustMode;
using objective::RobustProblem;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

GaitSettings Robust(RobustMode mode, int k, double alpha = 1.0) {
  GaitSettings s;
  s.sim.step_time = 0.1;
  s.sim.settle_time = 0.1;
  s.suite.robust = mode;
  s.suite.instances = k;
  s.suite.cvar_alpha = alpha;
  return s;
}

TEST(RobustFold, MeanCvarAndWorstOfKnownValues) {
  const std::vector<double> v = {0.4, 0.1, 0.3, 0.2};
  objective::SuiteSettings s;
  s.robust = RobustMode::kMean;
  EXPECT_DOUBLE_EQ(objective::RobustFold(s, v, false), 0.25);
  s.robust = RobustMode::kWorst;
  EXPECT_DOUBLE_EQ(objective::RobustFold(s, v, false), 0.1);
  EXPECT_DOUBLE_EQ(objective::RobustFold(s, v, true), 0.4);
  s.robust = RobustMode::kCvar;
  s.cvar_alpha = 0.5;  // the worst 2 of 4
  EXPECT_DOUBLE_EQ(objective::RobustFold(s, v, false), 0.15);
  EXPECT_DOUBLE_EQ(objective::RobustFold(s, v, true), 0.35);
  s.cvar_alpha = 0.3;  // ceil(1.2) = 2
  EXPECT_DOUBLE_EQ(objective::RobustFold(s, v, false), 0.15);
  s.cvar_alpha = 1.0;
  EXPECT_DOUBLE_EQ(objective::RobustFold(s, v, false), 0.25);
}

TEST(RobustProblem, ValueIsTheFoldOfTheInstancesOwnEvaluations) {
  const RobustProblem p(Robust(RobustMode::kWorst, 3));
  ASSERT_EQ(p.Parts(), 3);
  const std::vector<double> x(65, 0.5);
  const auto e = p.Evaluate(x);
  double worst = INFINITY, worst_violation = -INFINITY;
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(p.Instance(k).Settings().suite.instance, k + 1);
    const auto ek = p.Instance(k).Evaluate(x);
    worst = std::min(worst, ek.value);
    worst_violation = std::max(worst_violation, ek.constraints[0]);
  }
  EXPECT_TRUE(SameBits(e.value, worst));
  EXPECT_TRUE(SameBits(e.constraints[0], worst_violation));
  EXPECT_EQ(e.feasible, worst_violation <= 0);
  EXPECT_EQ(p.MetricNames().back(), "feasible_share");
}

TEST(RobustProblem, BatchesOnTwoThreadsGiveTheSerialBits) {
  const RobustProblem p(Robust(RobustMode::kCvar, 4, 0.5));
  const std::vector<std::vector<double>> xs = {
      std::vector<double>(65, 0.4), std::vector<double>(65, 0.5), std::vector<double>(65, 0.6)};
  objective::ThreadPool one(1), two(2);
  const auto a = one.EvaluateBatch(p, xs), b = two.EvaluateBatch(p, xs);
  for (size_t i = 0; i < xs.size(); ++i) {
    const auto serial = p.Evaluate(xs[i]);
    EXPECT_TRUE(SameBits(a[i].value, serial.value));
    EXPECT_TRUE(SameBits(b[i].value, serial.value));
    EXPECT_TRUE(SameBits(b[i].penalized, serial.penalized));
    EXPECT_TRUE(SameBits(b[i].constraints[0], serial.constraints[0]));
    EXPECT_EQ(b[i].metrics.size(), serial.metrics.size());
  }
}

TEST(RobustProblem, TheBudgetCountsRobustEvaluations) {
  const RobustProblem p(Robust(RobustMode::kMean, 3));
  objective::ThreadPool pool(2);
  objective::BudgetedProblem budgeted(p, 2, &pool);
  budgeted.Evaluate(std::vector<double>(65, 0.5));
  budgeted.Evaluate(std::vector<double>(65, 0.6));
  EXPECT_EQ(budgeted.Used(), 2);
  EXPECT_THROW(budgeted.Evaluate(std::vector<double>(65, 0.5)), objective::BudgetExhausted);
}

TEST(RobustProblem, TheFactoryBuildsItFromTheSettingsAndTheSingleRobotRefusesThem) {
  objective::Settings kv = {{"sim.step_time", "0.1"},
                            {"sim.settle_time", "0.1"},
                            {"objective.robust", "mean"},
                            {"objective.instances", "2"}};
  const auto spec = objective::ResolveObjective("gait", std::nullopt, kv, nullptr);
  const auto problem = objective::MakeProblem(spec);
  EXPECT_EQ(problem->Parts(), 2);
  EXPECT_NE(dynamic_cast<const RobustProblem*>(problem.get()), nullptr);
  EXPECT_THROW(objective::MakeGaitProblem(spec.gait), objective::InputError);
  bool recorded = false;
  for (const auto& [k, v] : spec.settings_text) recorded = recorded || k == "objective.robust";
  EXPECT_TRUE(recorded);
}

}  // namespace
}  // namespace gaitopt
