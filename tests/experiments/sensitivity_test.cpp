#include "experiments/sensitivity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "objective/test_functions.hpp"

namespace gaitopt::experiments {
namespace {

TEST(OneAtATime, SphereProfilesAreTheAnalyticParabolas) {
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 4);
  std::vector<double> base{0.5, 0.75, 0.25, 1.0};
  objective::ThreadPool pool(2);
  const auto design = OneAtATime(sphere, base, {0, 2, 3}, 9, pool);
  ASSERT_EQ(design.size(), 27u);
  for (const auto& p : design) {
    // f = sum_j (4 x_j - 3)^2 with x_i = v and the others at the base.
    double expected = 0;
    for (int j = 0; j < 4; ++j) {
      const double x = j == p.parameter ? p.value : base[j];
      expected += (4 * x - 3) * (4 * x - 3);
    }
    EXPECT_DOUBLE_EQ(p.evaluation.value, expected) << p.parameter << " at " << p.value;
  }
  EXPECT_DOUBLE_EQ(design[0].value, 0.0);
  EXPECT_DOUBLE_EQ(design[8].value, 1.0);
}

// f = 3 x0 + x1^2 + 0.5 sin(4 x2) x3, and x4..x9 inert.
class InertTail : public objective::Problem {
 public:
  std::string Name() const override { return "inert_tail"; }
  int Dimension() const override { return 10; }
  objective::Sense GetSense() const override { return objective::Sense::kMinimize; }
  objective::Evaluation Evaluate(const std::vector<double>& x) const override {
    objective::Evaluation e;
    e.value = 3 * x[0] + x[1] * x[1] + 0.5 * std::sin(4 * x[2]) * x[3];
    e.penalized = e.value;
    return e;
  }
};

TEST(Morris, RanksKnownInertParametersLastWithZeroEffect) {
  const InertTail problem;
  objective::ThreadPool pool(2);
  const MorrisEffects m = Morris(problem, std::vector<double>(10, 0.5), 0.5, 20, 4, 3, pool);
  EXPECT_EQ(m.evaluations, 20 * 11);
  std::vector<int> order(10);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return m.mu_star[a] > m.mu_star[b]; });
  for (int rank = 4; rank < 10; ++rank) EXPECT_GE(order[rank], 4) << "rank " << rank;
  for (int j = 4; j < 10; ++j) {
    EXPECT_EQ(m.mu_star[j], 0.0);
    EXPECT_EQ(m.sigma[j], 0.0);
  }
  EXPECT_NEAR(m.mu_star[0], 3.0, 1e-12);  // linear: every elementary effect is 3
  EXPECT_NEAR(m.sigma[0], 0.0, 1e-12);
  EXPECT_GT(m.sigma[2], 0.0);  // interacting and nonlinear
}

TEST(Morris, SameSeedSameEffectsOnAnyThreadCount) {
  const InertTail problem;
  objective::ThreadPool one(1), two(2);
  const auto a = Morris(problem, std::vector<double>(10, 0.5), 0.5, 5, 4, 9, one);
  const auto b = Morris(problem, std::vector<double>(10, 0.5), 0.5, 5, 4, 9, two);
  EXPECT_EQ(a.mu_star, b.mu_star);
  EXPECT_EQ(a.sigma, b.sigma);
}

}  // namespace
}  // namespace gaitopt::experiments
