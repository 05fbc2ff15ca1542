#include <gtest/gtest.h>

#include "objective/gait_problem.hpp"

namespace gaitopt::objective {
namespace {

TEST(Fitness, PaperNumbersGiveFitness0569) {
  const FitnessSettings f;
  // Section 6: d_a = 18.9 cm, d_m = 8.6 cm, s_a = 55 cm, s_m = 100 cm.
  const double f_d = DistanceFitness(18.9, 8.6, f);
  const double f_s = SwayFitness(55, 100, f);
  EXPECT_NEAR(f_d, 10.3 / 25.8, 1e-12);
  EXPECT_NEAR(f_s, 1 - 5.0 / 150, 1e-12);
  EXPECT_NEAR(Fitness(f_d, f_s, f), 0.569, 5e-4);
}

TEST(Fitness, ManualGaitScoresExactlyPoint2) {
  const FitnessSettings f;
  EXPECT_DOUBLE_EQ(Fitness(DistanceFitness(8.6, 8.6, f), SwayFitness(100, 100, f), f), 0.2);
  const GaitProblem problem{GaitSettings{}};
  const Evaluation e = problem.Evaluate(std::vector<double>(kGaitDimension, 0.5));
  EXPECT_TRUE(e.feasible);
  EXPECT_NEAR(e.value, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(e.metrics[2], problem.ManualWalk().distance_m);
}

TEST(Fitness, ConstraintIsHeightMarginInMetresAndPenaltyUsesIt) {
  const GaitProblem problem{GaitSettings{}};
  const Evaluation e = problem.Evaluate(std::vector<double>(kGaitDimension, 0.5));
  ASSERT_EQ(e.constraints.size(), 1u);
  EXPECT_DOUBLE_EQ(e.constraints[0], 0.15 - e.metrics[4]);
  EXPECT_DOUBLE_EQ(e.penalized, e.value);  // feasible: no penalty

  GaitSettings strict;
  strict.fitness.min_height = 0.19;  // the manual gait dips below 19 cm
  const GaitProblem strict_problem{strict};
  const Evaluation s = strict_problem.Evaluate(std::vector<double>(kGaitDimension, 0.5));
  EXPECT_FALSE(s.feasible);
  EXPECT_GT(s.constraints[0], 0);
  EXPECT_DOUBLE_EQ(s.penalized, s.value - 100.0 * s.constraints[0]);
  EXPECT_NE(s.infeasible_reason.find("below"), std::string::npos);
}

TEST(Fitness, ManualGaitThatDoesNotWalkIsRejectedAtConstruction) {
  GaitSettings frictionless;
  frictionless.robot.friction = 0.05;  // the feet slip: the manual gait drifts backward
  EXPECT_THROW(GaitProblem{frictionless}, std::invalid_argument);
}

}  // namespace
}  // namespace gaitopt::objective
