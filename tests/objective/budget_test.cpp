#include <gtest/gtest.h>

#include "objective/budgeted_problem.hpp"
#include "objective/test_functions.hpp"

namespace gaitopt::objective {
namespace {

class CountingSink : public EvaluationSink {
 public:
  void OnEvaluation(const objective::BudgetedProblem&, long index, const std::vector<double>&,
                    const Evaluation&) override {
    indices.push_back(index);
  }
  std::vector<long> indices;
};

TEST(Budget, NoCallerCanExceedTheBudget) {
  const TestProblem sphere(TestFunction::kSphere, 3);
  CountingSink sink;
  ThreadPool pool(2);
  BudgetedProblem p(sphere, 5, &pool, &sink);
  const std::vector<double> x(3, 0.5);
  p.Evaluate(x);
  const auto batch = p.EvaluateBatch(std::vector<std::vector<double>>(10, x));
  EXPECT_EQ(batch.size(), 4u);  // truncated to what is left
  EXPECT_EQ(p.Used(), 5);
  EXPECT_EQ(p.Remaining(), 0);
  EXPECT_THROW(p.Evaluate(x), BudgetExhausted);
  EXPECT_THROW(p.EvaluateBatch({x}), BudgetExhausted);
  EXPECT_EQ(p.Used(), 5);
  EXPECT_EQ(sink.indices, (std::vector<long>{1, 2, 3, 4, 5}));
}

TEST(Budget, RejectsPointsOutsideTheBoxWithoutCountingThem) {
  const TestProblem sphere(TestFunction::kSphere, 2);
  BudgetedProblem p(sphere, 3);
  EXPECT_THROW(p.Evaluate({0.5, 1.5}), std::invalid_argument);
  EXPECT_THROW(p.Evaluate({0.5}), std::invalid_argument);
  EXPECT_EQ(p.Used(), 0);
  EXPECT_THROW(BudgetedProblem(sphere, 0), std::invalid_argument);
}

TEST(Budget, TracksBestAndBestFeasibleInTheProblemsSense) {
  const TestProblem sphere(TestFunction::kSphere, 2);
  BudgetedProblem p(sphere, 10);
  p.Evaluate({0.5, 0.5});    // z = 0: f = 2
  p.Evaluate({0.75, 0.75});  // optimum: f = 0
  p.Evaluate({0.0, 0.0});    // f = 18
  ASSERT_TRUE(p.Best().has_value());
  EXPECT_DOUBLE_EQ(p.Best()->evaluation.value, 0.0);
  EXPECT_DOUBLE_EQ(p.BestFeasible()->evaluation.value, 0.0);
  EXPECT_EQ(p.Best()->x, (std::vector<double>{0.75, 0.75}));
}

TEST(TestFunctions, OptimaAreAtThreeQuartersWithZeroValue) {
  for (auto f : {TestFunction::kSphere, TestFunction::kEllipsoid, TestFunction::kRosenbrock,
                 TestFunction::kRastrigin}) {
    const TestProblem p(f, 10);
    EXPECT_NEAR(p.ValueAt(std::vector<double>(10, 0.75)), 0.0, 1e-12) << p.Name();
    EXPECT_GT(p.ValueAt(std::vector<double>(10, 0.7)), 0.0) << p.Name();
  }
  const TestProblem ellipsoid(TestFunction::kEllipsoid, 10);
  std::vector<double> x(10, 0.75);
  x[9] = 1.0;  // z = 2, (z-1)^2 = 1, weight 1e6
  EXPECT_NEAR(ellipsoid.ValueAt(x), 1e6, 1e-6);
  const TestProblem rastrigin(TestFunction::kRastrigin, 1);
  EXPECT_NEAR(rastrigin.ValueAt({1.0}), 1.0, 1e-12);  // z = 2: 10 + 1 - 10 cos(2 pi)
}

// The sleep test objective (throughput measurements) is the sphere after a fixed sleep.
TEST(TestFunctions, SleepIsTheSphereByName) {
  const TestProblem sleep = MakeTestProblem("sleep", 3), sphere(TestFunction::kSphere, 3);
  EXPECT_EQ(sleep.Name(), "sleep");
  const std::vector<double> x = {0.1, 0.5, 0.9};
  EXPECT_EQ(sleep.Evaluate(x).value, sphere.Evaluate(x).value);
  EXPECT_EQ(*ParseTestFunction("sleep"), TestFunction::kSleep);
}

}  // namespace
}  // namespace gaitopt::objective
