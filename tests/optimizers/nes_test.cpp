// xNES and SNES: their constants, utilities and sampling, and their results on test functions.
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <numeric>

#include "optimizer_test_util.hpp"
#include "optimizers/evolution_strategy.hpp"
#include "optimizers/snes.hpp"
#include "optimizers/xnes.hpp"

namespace gaitopt::optimizers {
namespace {

using testing_util::EvaluationsToTarget;
using testing_util::Median;

// Wierstra et al. (2014), Table 1, at n = 10 and 65.
TEST(Nes, LearningRatesArePapersDefaults) {
  const XnesRates x10 = ComputeXnesRates(10, {}), x65 = ComputeXnesRates(65, {});
  EXPECT_EQ(x10.population, 10);
  EXPECT_EQ(x65.population, 16);
  EXPECT_DOUBLE_EQ(x10.eta_mu, 1.0);
  EXPECT_NEAR(x10.eta_sigma, 3 * (3 + std::log(10.0)) / (5 * 10 * std::sqrt(10.0)), 1e-15);
  EXPECT_NEAR(x65.eta_b, 0.0082142, 1e-7);
  EXPECT_NEAR(ComputeSnesRates(65, {}).eta_sigma, 0.17797, 1e-5);
  XnesOptions set;
  set.eta_b = 0.5;
  set.population = 40;
  EXPECT_DOUBLE_EQ(ComputeXnesRates(65, set).eta_b, 0.5);
  EXPECT_EQ(ComputeXnesRates(65, set).population, 40);
}

TEST(Nes, UtilitiesDecreaseAndSumToZeroWithTheWorstHalfAtMinusOneOverLambda) {
  const auto u = NesUtilities(16);
  EXPECT_NEAR(std::accumulate(u.begin(), u.end(), 0.0), 0.0, 1e-12);
  for (size_t k = 1; k < u.size(); ++k) EXPECT_LE(u[k], u[k - 1]);
  for (size_t k = 8; k < u.size(); ++k) EXPECT_DOUBLE_EQ(u[k], -1.0 / 16);
  // ln 9 - ln 1 over sum_{k=1..8} (ln 9 - ln k), minus 1/16.
  double sum = 0;
  for (int k = 1; k <= 8; ++k) sum += std::log(9.0) - std::log(double(k));
  EXPECT_NEAR(u[0], std::log(9.0) / sum - 1.0 / 16, 1e-12);
  const auto positive = NesUtilities(16, false);
  EXPECT_NEAR(std::accumulate(positive.begin(), positive.end(), 0.0), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(positive[15], 0.0);
}

TEST(Nes, MirroredSamplesComeInNegatedPairs) {
  std::mt19937_64 rng(3);
  const auto z = StandardNormalSamples(rng, 6, 4, true);
  for (int i = 0; i < 6; i += 2)
    for (int d = 0; d < 4; ++d) EXPECT_DOUBLE_EQ(z[i + 1][d], -z[i][d]);
  std::mt19937_64 rng2(3);
  EXPECT_NE(StandardNormalSamples(rng2, 6, 4, false)[1][0], -z[0][0]);
}

TEST(Nes, MirrorIntoUnitReflectsAtBothBounds) {
  EXPECT_DOUBLE_EQ(MirrorIntoUnit(0.3), 0.3);
  EXPECT_DOUBLE_EQ(MirrorIntoUnit(1.25), 0.75);
  EXPECT_DOUBLE_EQ(MirrorIntoUnit(-0.25), 0.25);
  EXPECT_DOUBLE_EQ(MirrorIntoUnit(2.5), 0.5);
}

// Evaluations to f <= 1e-8 on a 10-D test function over seeds 1..11 (a miss: budget + 1).
double MedianEvaluations(const std::string& name, objective::TestFunction f, long budget,
                         int* reached, const OptionValues& settings = {}) {
  const objective::TestProblem problem(f, 10);
  std::vector<double> evals;
  *reached = 0;
  for (std::uint64_t seed = 1; seed <= 11; ++seed) {
    const auto hit = EvaluationsToTarget(name, problem, budget, seed, 1e-8, settings);
    *reached += hit.has_value();
    evals.push_back(hit ? double(*hit) : double(budget + 1));
  }
  return Median(evals);
}

// Sum of x on [0,1]^n, minimized: its optimum is the corner x = 0, exactly reachable only by
// a sample that is clamped onto the bounds.
class CornerProblem : public objective::Problem {
 public:
  std::string Name() const override { return "corner"; }
  int Dimension() const override { return 8; }
  objective::Sense GetSense() const override { return objective::Sense::kMinimize; }
  objective::Evaluation Evaluate(const std::vector<double>& x) const override {
    objective::Evaluation e;
    e.value = 0;
    for (double v : x) e.value += v;
    e.penalized = e.value;
    e.feasible = true;
    return e;
  }
};

double BestOnCorner(const std::string& name, const std::string& bounds) {
  const CornerProblem problem;
  objective::BudgetedProblem budgeted(problem, 400);
  return MakeOptimizer(name, {{name + ".bounds", bounds}})
      ->Run(budgeted, {1, std::nullopt})
      .best.value;
}

TEST(Nes, ClampEvaluatesABoundExactlyAndMirrorNever) {
  for (const std::string name : {"xnes", "snes", "cmaes"}) {
    EXPECT_EQ(BestOnCorner(name, "clamp"), 0.0) << name;
    EXPECT_GT(BestOnCorner(name, "mirror"), 0.0) << name;
  }
}

// A 10-D sphere around the centre that keeps every point it is asked for, in order.
class RecordingSphere : public objective::Problem {
 public:
  std::string Name() const override { return "recording sphere"; }
  int Dimension() const override { return 10; }
  objective::Sense GetSense() const override { return objective::Sense::kMinimize; }
  objective::Evaluation Evaluate(const std::vector<double>& x) const override {
    objective::Evaluation e;
    e.value = 0;
    for (double v : x) e.value += (v - 0.5) * (v - 0.5);
    e.penalized = e.value;
    e.feasible = true;
    std::lock_guard<std::mutex> lock(mutex_);
    points_.push_back(x);
    return e;
  }
  // Root mean square distance of points [from, from + count) to their mean.
  double Spread(size_t from, size_t count) const {
    std::vector<double> mean(10, 0.0);
    for (size_t i = from; i < from + count; ++i)
      for (int j = 0; j < 10; ++j) mean[j] += points_.at(i)[j] / static_cast<double>(count);
    double sum = 0;
    for (size_t i = from; i < from + count; ++i)
      for (int j = 0; j < 10; ++j) sum += std::pow(points_[i][j] - mean[j], 2);
    return std::sqrt(sum / static_cast<double>(count));
  }

 private:
  mutable std::mutex mutex_;
  mutable std::vector<std::vector<double>> points_;
};

// sigma_final anneals the sampled step: from sigma0 at the first generation to
// sigma0 (sigma_final / sigma0)^(144/160) at the tenth of a 160-evaluation run, on top of what
// the run does without it (the same seed draws the same z).
TEST(Nes, SigmaFinalAnnealsTheSampledStepTowardsTheBudgetsEnd) {
  const auto last_over_first = [](const OptionValues& settings) {
    const RecordingSphere problem;
    objective::BudgetedProblem budgeted(problem, 160);
    MakeOptimizer("xnes", settings)->Run(budgeted, {1, std::nullopt});
    return problem.Spread(144, 16) / problem.Spread(0, 16);
  };
  const OptionValues plain = {{"xnes.sigma0", "0.1"}};
  OptionValues annealed = plain;
  annealed.emplace_back("xnes.sigma_final", "0.01");
  const double ratio = last_over_first(annealed) / last_over_first(plain);
  std::printf("spread ratio %.4f, expected %.4f\n", ratio, std::pow(0.1, 0.9));
  EXPECT_NEAR(ratio, std::pow(0.1, 0.9), 0.25 * std::pow(0.1, 0.9));
}

// Evaluations to f <= 1e-8 over seeds 1..11 on 10-D test functions (the limits are the measured
// medians + 15 %). xnes runs with bounds=mirror here: with its default clamp, a coordinate whose
// mean drifts beyond a bound sees a flat objective there and can stay stuck on the bound (4 of 11
// seeds end at f = 1 or 2 on the sphere, whose optimum x = 0.75 is inside the box).
TEST(Nes, SolveSphereAndRosenbrock10D) {
  struct Row {
    std::string optimizer;
    objective::TestFunction function;
    long budget;
    double limit;
    OptionValues settings;
  };
  const OptionValues mirror = {{"xnes.bounds", "mirror"}};
  const Row rows[] = {
      {"xnes", objective::TestFunction::kSphere, 20000, 8300, mirror},
      {"snes", objective::TestFunction::kSphere, 20000, 2300, {}},
      {"xnes", objective::TestFunction::kRosenbrock, 40000, 13100, mirror},
  };
  for (const Row& r : rows) {
    int reached = 0;
    const double median =
        MedianEvaluations(r.optimizer, r.function, r.budget, &reached, r.settings);
    std::printf("%s %s-10: median %.0f evaluations, %d/11\n", r.optimizer.c_str(),
                objective::TestFunctionName(r.function), median, reached);
    EXPECT_EQ(reached, 11) << r.optimizer;
    EXPECT_LE(median, r.limit) << r.optimizer;
  }
}

}  // namespace
}  // namespace gaitopt::optimizers
