#include "optimizers/ssga.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "optimizer_test_util.hpp"

namespace gaitopt::optimizers {
namespace {

double BestAfter(const std::string& name, const objective::Problem& p, long budget,
                 std::uint64_t seed) {
  objective::BudgetedProblem budgeted(p, budget);
  return MakeOptimizer(name, {})->Run(budgeted, {seed, std::nullopt}).best.value;
}

TEST(Ssga, BeatsRandomSearchOnRastrigin10DAt5000EvaluationsForEverySeed) {
  const objective::TestProblem rastrigin(objective::TestFunction::kRastrigin, 10);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const double ga = BestAfter("ssga", rastrigin, 5000, seed);
    const double random = BestAfter("random", rastrigin, 5000, seed);
    std::printf("seed %lu: ssga %.3f random %.3f\n", static_cast<unsigned long>(seed), ga, random);
    EXPECT_LT(ga, random) << "seed " << seed;
  }
}

TEST(Ssga, LinearScalingKeepsTheMeanAndStaysNonNegative) {
  const std::vector<double> raw{0, 1, 2, 3, 10};
  const auto s = LinearScaling(raw, 1.2);
  const double mean_raw = std::accumulate(raw.begin(), raw.end(), 0.0) / 5;
  EXPECT_NEAR(std::accumulate(s.begin(), s.end(), 0.0) / 5, mean_raw, 1e-12);
  for (double v : s) EXPECT_GE(v, 0.0);
  // Better raw scores never get a smaller weight.
  for (size_t i = 1; i < s.size(); ++i) EXPECT_GE(s[i], s[i - 1]);
  // All equal: uniform weights, no division by zero.
  EXPECT_EQ(LinearScaling({5, 5, 5}, 1.2), (std::vector<double>{1, 1, 1}));
}

TEST(Ssga, NegativeFitnessStillSelectsTheBetter) {
  // The GA sees fitness = worst cost - cost >= 0, so a maximized problem with negative values
  // works: on a negated sphere the GA must still improve on its initial population.
  class NegSphere : public objective::Problem {
   public:
    std::string Name() const override { return "neg"; }
    int Dimension() const override { return 5; }
    objective::Sense GetSense() const override { return objective::Sense::kMaximize; }
    objective::Evaluation Evaluate(const std::vector<double>& x) const override {
      objective::Evaluation e;
      e.value = -100;
      for (double v : x) e.value -= (v - 0.75) * (v - 0.75);
      e.penalized = e.value;
      return e;
    }
  } problem;
  objective::BudgetedProblem first(problem, 20), longer(problem, 2000);
  const double initial = MakeOptimizer("ssga", {})->Run(first, {4, std::nullopt}).best.value;
  const double evolved = MakeOptimizer("ssga", {})->Run(longer, {4, std::nullopt}).best.value;
  EXPECT_GT(evolved, initial + 0.1);
}

TEST(Ssga, UnmodifiedCopiesAreNotReevaluated) {
  // No crossover, no mutation: every child is a copy; only the initial population costs.
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 4);
  objective::BudgetedProblem budgeted(sphere, 1000);
  const auto r = MakeOptimizer("ssga", {{"ssga.pcrossover", "0"}, {"ssga.pmutation", "0"}})
                     ->Run(budgeted, {1, std::nullopt});
  EXPECT_EQ(r.evaluations, 20);
  EXPECT_EQ(r.termination, Termination::kStalled);
}

TEST(Ssga, AGenerationCostsAtMostTheReplacedCount) {
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 4);
  objective::BudgetedProblem budgeted(sphere, 20 + 10);
  MakeOptimizer("ssga", {{"ssga.pcrossover", "1"}})->Run(budgeted, {2, std::nullopt});
  EXPECT_EQ(budgeted.Used(), 30);
}

TEST(Ssga, IncludeCentrePutsTheCentreFirst) {
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 3);
  class FirstPoint : public objective::EvaluationSink {
   public:
    void OnEvaluation(const objective::BudgetedProblem&, long index, const std::vector<double>& x,
                      const objective::Evaluation&) override {
      if (index == 1) first = x;
    }
    std::vector<double> first;
  } sink;
  objective::BudgetedProblem budgeted(sphere, 20, nullptr, &sink);
  MakeOptimizer("ssga", {{"ssga.include_centre", "true"}})->Run(budgeted, {1, std::nullopt});
  EXPECT_EQ(sink.first, std::vector<double>(3, 0.5));
}

}  // namespace
}  // namespace gaitopt::optimizers
