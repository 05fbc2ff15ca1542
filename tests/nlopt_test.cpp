#include <gtest/gtest.h>

#include <cmath>

#include "optimizer_test_util.hpp"
#include "optimizers/crs2.hpp"
#include "optimizers/isres.hpp"

namespace gaitopt::optimizers {
namespace {

using testing_util::EvaluationsToTarget;

TEST(Crs2, SolvesSphere10DWithin8000Evaluations) {
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 10);
  const auto hit = EvaluationsToTarget("crs2", sphere, 8000, 1, 1e-8);
  ASSERT_TRUE(hit.has_value());
  std::printf("crs2 sphere-10: %ld evaluations\n", *hit);
}

TEST(Isres, SolvesSphere10DWithin80000Evaluations) {
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 10);
  const auto hit = EvaluationsToTarget("isres", sphere, 80000, 1, 1e-8);
  ASSERT_TRUE(hit.has_value());
  std::printf("isres sphere-10: %ld evaluations\n", *hit);
}

// Sphere with its optimum at x = 0.75 and the constraint sum(x) <= 0.5 n: the constrained
// optimum is x = 0.5 everywhere (projection of 0.75 onto the half-space).
class ConstrainedSphere : public objective::Problem {
 public:
  explicit ConstrainedSphere(int n) : n_(n) {}
  std::string Name() const override { return "constrained_sphere"; }
  int Dimension() const override { return n_; }
  objective::Sense GetSense() const override { return objective::Sense::kMinimize; }
  int NumConstraints() const override { return 1; }
  objective::Evaluation Evaluate(const std::vector<double>& x) const override {
    objective::Evaluation e;
    double sum = 0;
    e.value = 0;
    for (double v : x) {
      e.value += (v - 0.75) * (v - 0.75);
      sum += v;
    }
    const double g = sum - 0.5 * n_;
    e.constraints = {g};
    e.feasible = g <= 0;
    e.penalized = e.value + 1e3 * std::max(0.0, g);
    return e;
  }

 private:
  int n_;
};

TEST(Isres, HonoursAConstraintAndFindsTheConstrainedOptimum) {
  const ConstrainedSphere problem(3);
  objective::BudgetedProblem budgeted(problem, 60000);
  const RunResult r = MakeOptimizer("isres", {})->Run(budgeted, {1, std::nullopt});
  ASSERT_TRUE(r.best_feasible.has_value());
  const double optimum = 3 * 0.25 * 0.25;  // f at x = 0.5
  EXPECT_NEAR(r.best_feasible->value, optimum, 1e-3);
  for (double v : *r.best_feasible_x) EXPECT_NEAR(v, 0.5, 0.03);
}

TEST(Nlopt, DefaultPopulationsFitTheBudget) {
  EXPECT_EQ(Crs2Population({}, 65, 1000), 200);
  EXPECT_EQ(Crs2Population({}, 10, 8000), 110);  // NLopt's own 10(n+1)
  EXPECT_EQ(IsresPopulation({}, 65, 1000), 100);
  EXPECT_EQ(IsresPopulation({}, 10, 80000), 220);  // NLopt's own 20(n+1)
  EXPECT_EQ(Crs2Population({}, 65, 100), 66);      // never below n+1
}

}  // namespace
}  // namespace gaitopt::optimizers
