// The distance floor (objective.min_distance): off by default (one constraint, the records as
// before), a second constraint that makes standing still infeasible, folded by a robust
// objective as the height constraint is.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "objective/gait_encoding.hpp"
#include "objective/gait_problem.hpp"
#include "objective/gait_settings.hpp"
#include "objective/robust_problem.hpp"

namespace gaitopt {
namespace {

using objective::GaitProblem;
using objective::GaitSettings;

GaitSettings Short() {
  GaitSettings s;
  s.sim.step_time = 0.1;
  s.sim.settle_time = 0.1;
  return s;
}

bool Recorded(const GaitProblem& p, const std::string& key) {
  for (const auto& [k, v] : p.RecordedSettings())
    if (k == key) return true;
  return false;
}

TEST(DistanceFloor, OffByDefaultOneConstraintAndNothingNewRecorded) {
  GaitSettings s = Short();
  const GaitProblem off(s);
  EXPECT_EQ(off.NumConstraints(), 1);
  EXPECT_EQ(off.ConstraintNames(), std::vector<std::string>{"violation_m"});
  EXPECT_FALSE(Recorded(off, "objective.min_distance"));
  EXPECT_EQ(off.Evaluate(off.Centre()).constraints.size(), 1u);
  ASSERT_FALSE(objective::ApplySetting(s, "objective.min_distance", "0.05"));
  const GaitProblem on(s);
  EXPECT_EQ(on.NumConstraints(), 2);
  EXPECT_EQ(on.ConstraintNames(),
            (std::vector<std::string>{"violation_m", "distance_shortfall_m"}));
  EXPECT_TRUE(Recorded(on, "objective.min_distance"));
  // The floor changes no number of the height constraint or the fitness.
  const auto a = off.Evaluate(off.Centre()), b = on.Evaluate(on.Centre());
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.constraints[0], b.constraints[0]);
  const auto bad = objective::ApplySetting(s, "objective.min_distance", "-0.1");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->field(), "objective.min_distance");
  EXPECT_NE(std::string(bad->what()).find("[0, 10]"), std::string::npos) << bad->what();
}

TEST(DistanceFloor, StandingStillScoresOneSixthFeasibleAndIsInfeasibleUnderTheFloor) {
  GaitSettings s = Short();
  const sim::Gait still{};  // every joint at zero in every step: the robot stands
  const auto free = GaitProblem(s).EvaluateGait(still);
  ASSERT_TRUE(free.feasible);
  EXPECT_NEAR(free.walk.distance_m, 0.0, 1e-3);
  EXPECT_NEAR(free.fitness, 1.0 / 6.0, 0.01);  // f_d = -1/3, f_s = 4/3 under eqs. (2)-(4)
  s.fitness.min_distance = 0.05;
  const GaitProblem floor(s);
  const auto held = floor.EvaluateGait(still);
  EXPECT_FALSE(held.feasible);
  EXPECT_DOUBLE_EQ(held.shortfall, 0.05 - held.walk.distance_m);
  EXPECT_EQ(held.fitness, free.fitness);
  EXPECT_DOUBLE_EQ(held.penalized, free.fitness - 100.0 * held.shortfall);
  // The manual gait walks centimetres: under a 10 m floor it is infeasible, and says why.
  s.fitness.min_distance = 10;
  const GaitProblem far(s);
  const auto e = far.Evaluate(far.Centre());
  EXPECT_FALSE(e.feasible);
  EXPECT_GT(e.constraints[1], 9.0);
  EXPECT_NE(e.infeasible_reason.find("short of the 10 m distance floor (objective.min_distance)"),
            std::string::npos)
      << e.infeasible_reason;
}

// The floor is on the signed distance: a gait that walks backwards (the manual gait's steps in
// reverse order, every angle negated: 2.9 cm back at these settings) falls short by the floor
// plus the distance it walked back.
TEST(DistanceFloor, AGaitThatWalksBackwardsIsShortOfTheFloorByMoreThanTheFloor) {
  GaitSettings s = Short();
  s.fitness.min_distance = 0.01;
  const GaitProblem floor(s);
  sim::Gait back = objective::ManualGait();
  std::reverse(back.angles.begin(), back.angles.end());
  for (auto& step : back.angles)
    for (auto& angle : step) angle = -angle;
  const auto e = floor.EvaluateGait(back);
  ASSERT_LT(e.walk.distance_m, -0.01) << "the reversed gait must walk backwards by more than 1 cm";
  EXPECT_DOUBLE_EQ(e.shortfall, 0.01 - e.walk.distance_m);
  EXPECT_GT(e.shortfall, 0.02);
  EXPECT_FALSE(e.feasible);
  // And forwards by as much clears it.
  const auto ahead = floor.EvaluateGait(objective::ManualGait());
  EXPECT_GT(ahead.walk.distance_m, 0.01);
  EXPECT_LT(ahead.shortfall, 0);
}

TEST(DistanceFloor, ARobustObjectiveFoldsTheShortfallsInItsMode) {
  GaitSettings s = Short();
  s.suite.robust = objective::RobustMode::kWorst;
  s.suite.instances = 3;
  s.fitness.min_distance = 0.02;
  const objective::RobustProblem p(s);
  ASSERT_EQ(p.NumConstraints(), 2);
  const std::vector<double> x = p.Centre();
  const auto e = p.Evaluate(x);
  ASSERT_EQ(e.constraints.size(), 2u);
  double worst = -1e300;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, p.Instance(k).Evaluate(x).constraints[1]);
  EXPECT_EQ(e.constraints[1], worst);
  EXPECT_EQ(e.feasible, e.constraints[0] <= 0 && e.constraints[1] <= 0);
  if (!e.feasible) EXPECT_LT(e.penalized, e.value);
}

}  // namespace
}  // namespace gaitopt
