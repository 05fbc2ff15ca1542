#include "optimizers/corners.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace gaitopt::optimizers {

std::optional<objective::InputError> CornersOptions::Validate() const {
  return ValidateFields("corners", CornersFields(), *this);
}

const std::vector<OptionField<CornersOptions>>& CornersFields() {
  static const std::vector<OptionField<CornersOptions>> fields = {
      IntField<CornersOptions>("starts", "random corners evaluated first (the best is the parent)",
                               &CornersOptions::starts, 1, 100000),
      IntField<CornersOptions>("lambda", "offspring per generation", &CornersOptions::lambda, 1,
                               100000),
      AutoRealField<CornersOptions>("flip_rate", "probability that a coordinate flips (auto: 1/n)",
                                    &CornersOptions::flip_rate, 0, 1, true, false),
      RealField<CornersOptions>("refine_after",
                                "share of the budget after which steps are Gaussian (1: never)",
                                &CornersOptions::refine_after, 0, 1, true, false),
      RealField<CornersOptions>("sigma", "Gaussian step per coordinate (box units)",
                                &CornersOptions::sigma, 0, 1, true, false),
  };
  return fields;
}

std::pair<Termination, std::string> Corners::DoRun(objective::BudgetedProblem& problem,
                                                   const RunContext& context) const {
  std::mt19937_64 rng(context.seed);
  const int n = problem.Dimension();
  const double flip = options_.flip_rate.value_or(1.0 / n);
  std::bernoulli_distribution coin(0.5), flips(flip);
  std::uniform_int_distribution<int> coordinate(0, n - 1);
  std::normal_distribution<double> step(0.0, options_.sigma);
  // The share of what is left at the start (a chain's second stage starts with part spent).
  const long refine_at =
      problem.Used() + static_cast<long>(std::ceil(options_.refine_after *
                                                   static_cast<double>(problem.Remaining())));

  // The first parent: the best of the starting corners (a chain's start, rounded, among them).
  std::vector<std::vector<double>> starts(options_.starts, std::vector<double>(n));
  for (auto& x : starts)
    for (auto& v : x) v = coin(rng) ? 1.0 : 0.0;
  if (context.x0) {
    for (int j = 0; j < n; ++j) starts[0][j] = (*context.x0)[j] < 0.5 ? 0.0 : 1.0;
  }
  std::vector<double> parent;
  double parent_cost = 0;
  const auto evaluated = problem.EvaluateBatch(starts);
  for (size_t i = 0; i < evaluated.size(); ++i) {
    const double cost = problem.Cost(evaluated[i]);
    if (parent.empty() || cost < parent_cost) parent = starts[i], parent_cost = cost;
  }
  while (problem.Remaining() > 0) {
    const bool refine = options_.refine_after < 1 && problem.Used() >= refine_at;
    std::vector<std::vector<double>> children(options_.lambda, parent);
    for (auto& child : children) {
      if (refine) {
        for (auto& v : child) v = std::clamp(v + step(rng), 0.0, 1.0);
      } else {
        bool flipped = false;
        for (auto& v : child) {
          if (flips(rng)) v = 1.0 - v, flipped = true;
        }
        if (!flipped) {
          double& v = child[coordinate(rng)];
          v = 1.0 - v;
        }
      }
    }
    const auto results = problem.EvaluateBatch(children);
    for (size_t i = 0; i < results.size(); ++i) {
      const double cost = problem.Cost(results[i]);
      if (cost <= parent_cost) parent = children[i], parent_cost = cost;
    }
  }
  return {Termination::kBudgetExhausted, ""};
}

}  // namespace gaitopt::optimizers
