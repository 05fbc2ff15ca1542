// Helpers for optimizer tests: evaluations to reach a target, medians.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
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

// Sphere with its optimum at x = 0.75 and the constraint x_0 + ... + x_{k-1} <= 0.5 k on its
// first k coordinates (k = n unless given): the constrained optimum is x_i = 0.5 for i < k and
// 0.75 for the others (projection of 0.75 onto the half-space), f = k / 16. The penalized value
// adds penalty * max(0, g); with penalty 0 only an optimizer that sees the constraint itself can
// tell feasible from infeasible.
class ConstrainedSphere : public objective::Problem {
 public:
  explicit ConstrainedSphere(int n, double penalty = 1e3, int k = 0)
      : n_(n), k_(k > 0 ? k : n), penalty_(penalty) {}
  std::string Name() const override { return "constrained_sphere"; }
  int Dimension() const override { return n_; }
  objective::Sense GetSense() const override { return objective::Sense::kMinimize; }
  int NumConstraints() const override { return 1; }
  objective::Evaluation Evaluate(const std::vector<double>& x) const override {
    objective::Evaluation e;
    double sum = 0;
    e.value = 0;
    for (int i = 0; i < n_; ++i) {
      e.value += (x[i] - 0.75) * (x[i] - 0.75);
      if (i < k_) sum += x[i];
    }
    const double g = sum - 0.5 * k_;
    e.constraints = {g};
    e.feasible = g <= 0;
    e.penalized = e.value + penalty_ * std::max(0.0, g);
    return e;
  }
  // f at the constrained optimum.
  double Optimum() const { return k_ / 16.0; }

 private:
  int n_, k_;
  double penalty_;
};

// ZDT1 (Zitzler, Deb and Thiele 2000), both objectives minimized: f0 = x_0, g = 1 + 9 mean(x_1..),
// f1 = g (1 - sqrt(f0 / g)); the front is g = 1, f1 = 1 - sqrt(f0). `value` is f0 + f1. Reference
// point (1.1, 11), beyond the worst f0 = 1 and f1 <= g = 10.
class Zdt1 : public objective::Problem {
 public:
  explicit Zdt1(int n) : n_(n) {}
  std::string Name() const override { return "zdt1"; }
  int Dimension() const override { return n_; }
  objective::Sense GetSense() const override { return objective::Sense::kMinimize; }
  int NumObjectives() const override { return 2; }
  std::vector<std::string> ObjectiveNames() const override { return {"f0", "f1"}; }
  std::vector<objective::Sense> ObjectiveSenses() const override {
    return {objective::Sense::kMinimize, objective::Sense::kMinimize};
  }
  std::vector<double> ReferencePoint() const override { return {1.1, 11.0}; }
  objective::Evaluation Evaluate(const std::vector<double>& x) const override {
    double g = 0;
    for (int i = 1; i < n_; ++i) g += x[i];
    g = 1 + 9 * g / (n_ - 1);
    objective::Evaluation e;
    e.objectives = {x[0], g * (1 - std::sqrt(x[0] / g))};
    e.penalized_objectives = e.objectives;
    e.value = e.penalized = e.objectives[0] + e.objectives[1];
    return e;
  }

 private:
  int n_;
};

// Median of values (upper median for even counts); budget+1 stands for "not reached".
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace gaitopt::testing_util
