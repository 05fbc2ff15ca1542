// Helpers for optimizer tests: evaluations to reach a target, medians.
#pragma once

#include <algorithm>
#include <optional>
#include <vector>

#include "objective/budgeted_problem.hpp"
#include "objective/test_functions.hpp"
#include "optimizers/registry.hpp"

namespace gaitopt::testing_util {

// Remembers the first evaluation index whose value reached `target` (minimization).
class HitRecorder : public objective::EvaluationSink {
 public:
  explicit HitRecorder(double target) : target_(target) {}
  void OnEvaluation(const objective::BudgetedProblem&, long index, const std::vector<double>&,
                    const objective::Evaluation& e) override {
    if (!hit_ && e.value <= target_) hit_ = index;
  }
  std::optional<long> Hit() const { return hit_; }

 private:
  double target_;
  std::optional<long> hit_;
};

// Evaluations `optimizer` needs to reach f <= target on `problem`, or nullopt within budget.
inline std::optional<long> EvaluationsToTarget(const std::string& optimizer,
                                               const objective::Problem& problem, long budget,
                                               std::uint64_t seed, double target,
                                               const optimizers::OptionValues& settings = {}) {
  HitRecorder hits(target);
  objective::BudgetedProblem budgeted(problem, budget, nullptr, &hits);
  optimizers::MakeOptimizer(optimizer, settings)->Run(budgeted, {seed, std::nullopt});
  return hits.Hit();
}

// Median of values (upper median for even counts); budget+1 stands for "not reached".
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace gaitopt::testing_util
