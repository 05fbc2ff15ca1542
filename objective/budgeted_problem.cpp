#include "objective/budgeted_problem.hpp"

#include <chrono>
#include <cmath>
#include <string>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"

namespace gaitopt::objective {

BudgetedProblem::BudgetedProblem(const Problem& problem, long budget, Evaluator* evaluator,
                                 EvaluationSink* sink)
    : problem_(problem), budget_(budget), evaluator_(evaluator), sink_(sink) {
  if (budget < 1)
    throw objective::InputError("budget", "", "",
                                "budget = " + std::to_string(budget) + ": expected >= 1");
}

void BudgetedProblem::Check(const std::vector<double>& x) const {
  if (auto problem = PointError(x, Dimension())) throw objective::InputError(*problem);
}

void BudgetedProblem::Account(const std::vector<double>& x, const Evaluation& e) {
  ++used_;
  const double cost = Cost(e);
  if (!best_ || cost < Cost(best_->evaluation)) best_ = Scored{x, e};
  if (e.feasible && (!best_feasible_ || ToCost(GetSense(), e.value) <
                                            ToCost(GetSense(), best_feasible_->evaluation.value))) {
    best_feasible_ = Scored{x, e};
  }
  if (sink_) sink_->OnEvaluation(*this, used_, x, e);
}

Evaluation BudgetedProblem::Evaluate(const std::vector<double>& x) {
  if (Remaining() <= 0) throw BudgetExhausted();
  Check(x);
  const auto start = std::chrono::steady_clock::now();
  // Through the evaluator too, so that a run's single evaluations reach every worker.
  Evaluation e = evaluator_ ? std::move(evaluator_->EvaluateBatch(problem_, {x}, 1).front())
                            : problem_.Evaluate(x);
  evaluation_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Account(x, e);
  return e;
}

std::vector<Evaluation> BudgetedProblem::EvaluateBatch(const std::vector<std::vector<double>>& xs) {
  const size_t n = std::min<size_t>(xs.size(), static_cast<size_t>(std::max(0L, Remaining())));
  if (n == 0 && !xs.empty()) throw BudgetExhausted();
  for (size_t i = 0; i < n; ++i) Check(xs[i]);
  const auto start = std::chrono::steady_clock::now();
  std::vector<Evaluation> out;
  if (evaluator_) {
    out = evaluator_->EvaluateBatch(problem_, xs, n);
  } else {
    out = SerialEvaluator().EvaluateBatch(problem_, xs, n);
  }
  evaluation_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (size_t i = 0; i < n; ++i) Account(xs[i], out[i]);
  return out;
}

}  // namespace gaitopt::objective
