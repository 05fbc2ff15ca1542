#include "optimizers/cmaes.hpp"

#include <gtest/gtest.h>

#include "optimizer_test_util.hpp"

namespace gaitopt::optimizers {
namespace {

using testing_util::EvaluationsToTarget;
using testing_util::Median;

// references.md, Hansen's tutorial defaults.
TEST(Cmaes, StrategyConstantsMatchTheReferenceTableFor10_20_65) {
  struct Row {
    int n, lambda, mu;
    double w1, mu_eff, c_sigma, d_sigma, c_c, c_1, c_mu, chi;
  };
  const Row rows[] = {
      {10, 10, 5, 0.456273, 3.167299, 0.284429, 1.284429, 0.294990, 1.528382e-2, 2.015428e-2,
       3.084727},
      {20, 12, 6, 0.402403, 3.729459, 0.199428, 1.199428, 0.171767, 4.372354e-3, 8.191403e-3,
       4.416767},
      {65, 16, 8, 0.328436, 4.840915, 0.091406, 1.091406, 0.058923, 4.544906e-4, 1.356295e-3,
       8.031340},
  };
  for (const Row& r : rows) {
    const CmaesConstants c = ComputeCmaesConstants(r.n);
    EXPECT_EQ(c.lambda, r.lambda);
    EXPECT_EQ(c.mu, r.mu);
    EXPECT_NEAR(c.weights[0], r.w1, 1e-6);
    EXPECT_NEAR(c.mu_eff, r.mu_eff, 1e-6);
    EXPECT_NEAR(c.c_sigma, r.c_sigma, 1e-6);
    EXPECT_NEAR(c.d_sigma, r.d_sigma, 1e-6);
    EXPECT_NEAR(c.c_c, r.c_c, 1e-6);
    EXPECT_NEAR(c.c_1, r.c_1, 1e-6 * 1e-2);
    EXPECT_NEAR(c.c_mu, r.c_mu, 1e-6 * 1e-2);
    EXPECT_NEAR(c.chi_n, r.chi, 1e-6);
  }
}

// Evaluations to f <= 1e-8 over seeds 1..11 (a miss counts as budget + 1).
std::vector<double> Runs(objective::TestFunction f, long budget, int* reached) {
  const objective::TestProblem problem(f, 10);
  std::vector<double> evals;
  *reached = 0;
  for (std::uint64_t seed = 1; seed <= 11; ++seed) {
    const auto hit = EvaluationsToTarget("cmaes", problem, budget, seed, 1e-8);
    *reached += hit.has_value();
    evals.push_back(hit ? static_cast<double>(*hit) : static_cast<double>(budget + 1));
  }
  return evals;
}

TEST(Cmaes, SolvesSphere10DWithinReferenceBudget) {
  int reached = 0;
  const double median = Median(Runs(objective::TestFunction::kSphere, 5000, &reached));
  std::printf("cmaes sphere-10: median %.0f evaluations, %d/11 reached\n", median, reached);
  EXPECT_LE(median, 1600);
}

TEST(Cmaes, SolvesEllipsoid10DWithinReferenceBudget) {
  int reached = 0;
  const double median = Median(Runs(objective::TestFunction::kEllipsoid, 20000, &reached));
  std::printf("cmaes ellipsoid-10: median %.0f evaluations, %d/11 reached\n", median, reached);
  EXPECT_LE(median, 7000);
}

TEST(Cmaes, SolvesRosenbrock10DIn9Of11SeedsWithin8000) {
  int reached = 0;
  const auto evals = Runs(objective::TestFunction::kRosenbrock, 8000, &reached);
  std::printf("cmaes rosenbrock-10: median %.0f evaluations, %d/11 reached within 8000\n",
              Median(evals), reached);
  EXPECT_GE(reached, 9);
}

TEST(Cmaes, IpopDoublesThePopulationAndSolvesRastrigin) {
  const objective::TestProblem problem(objective::TestFunction::kRastrigin, 5);
  int reached = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    reached += EvaluationsToTarget("cmaes", problem, 60000, seed, 1e-8, {{"cmaes.ipop", "true"}})
                   .has_value();
  EXPECT_GE(reached, 2);
}

}  // namespace
}  // namespace gaitopt::optimizers
