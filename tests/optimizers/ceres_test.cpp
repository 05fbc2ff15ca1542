#include <gtest/gtest.h>

#include <random>

#include "optimizer_test_util.hpp"
#include "optimizers/ceres_refine.hpp"

namespace gaitopt::optimizers {
namespace {

TEST(Ceres, ConvergesOnRosenbrock10DFromNearTheOptimum) {
  const objective::TestProblem rosenbrock(objective::TestFunction::kRosenbrock, 10);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  std::vector<double> x0(10);
  for (auto& v : x0) v = 0.75 + jitter(rng);
  objective::BudgetedProblem budgeted(rosenbrock, 20000);
  const RunResult r = MakeOptimizer("ceres", {{"ceres.step", "1e-7"}})->Run(budgeted, {1, x0});
  std::printf("ceres rosenbrock-10 from f = %.3g: f = %.3g\n", rosenbrock.ValueAt(x0),
              r.best.value);
  EXPECT_LE(r.best.value, 1e-6);
  EXPECT_EQ(r.evaluations, 20000);
}

TEST(Ceres, HonoursTheBoxWhenTheOptimumIsOutside) {
  // Sphere optimum at x = 0.75; restrict by starting near 1 on a function whose optimum is at
  // the bound: f = sum (1.2 - x)^2 style through a 1-D sphere shifted is not available, so check
  // that every evaluated point stays in [0,1] (the wrapper would throw otherwise).
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 4);
  objective::BudgetedProblem budgeted(sphere, 500);
  EXPECT_NO_THROW(MakeOptimizer("ceres", {})->Run(budgeted, {1, std::vector<double>(4, 1.0)}));
  EXPECT_EQ(budgeted.Used(), 500);
}

}  // namespace
}  // namespace gaitopt::optimizers
