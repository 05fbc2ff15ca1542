#include "objective/pagmo/udp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "objective/input_error.hpp"

namespace gaitopt::pagmo_bridge {

pagmo::vector_double FitnessVector(const objective::Evaluation& e, objective::Sense sense,
                                   ConstraintMode mode) {
  if (mode == ConstraintMode::kPenalized) return {objective::ToCost(sense, e.penalized)};
  pagmo::vector_double f;
  f.reserve(1 + e.constraints.size());
  f.push_back(objective::ToCost(sense, std::isfinite(e.value) ? e.value : e.penalized));
  f.insert(f.end(), e.constraints.begin(), e.constraints.end());
  return f;
}

pagmo::vector_double FitnessVector(const objective::Evaluation& e,
                                   const objective::Problem& problem, ConstraintMode mode) {
  if (problem.NumObjectives() == 1) return FitnessVector(e, problem.GetSense(), mode);
  if (static_cast<int>(e.penalized_objectives.size()) != problem.NumObjectives()) {
    throw std::logic_error("pagmo UDP: " + problem.Name() + " gave " +
                           std::to_string(e.penalized_objectives.size()) +
                           " objectives, expected " + std::to_string(problem.NumObjectives()));
  }
  return objective::ToCosts(problem.ObjectiveSenses(), e.penalized_objectives);
}

Udp::Udp(std::shared_ptr<const objective::Problem> problem, ConstraintMode mode,
         std::shared_ptr<objective::Evaluator> evaluator)
    : problem_(std::move(problem)), mode_(mode), evaluator_(std::move(evaluator)) {
  if (!problem_) throw objective::InputError("pagmo UDP: null problem");
}

Udp::Udp(objective::BudgetedProblem* budgeted, ConstraintMode mode)
    : budgeted_(budgeted), mode_(mode) {
  if (!budgeted_) throw objective::InputError("pagmo UDP: null budgeted problem");
}

const objective::Problem& Udp::Inner() const {
  if (budgeted_) return budgeted_->Inner();
  if (problem_) return *problem_;
  throw std::logic_error("pagmo UDP: evaluated without a problem");
}

std::vector<double> Udp::Clamped(const double* x) const {
  std::vector<double> point(x, x + Inner().Dimension());
  for (auto& v : point) v = std::isnan(v) ? 0.5 : std::clamp(v, 0.0, 1.0);
  return point;
}

pagmo::vector_double Udp::fitness(const pagmo::vector_double& x) const {
  const objective::Problem& inner = Inner();
  if (static_cast<int>(x.size()) != inner.Dimension()) {
    throw objective::InputError("pagmo UDP: point has " + std::to_string(x.size()) +
                                " values, expected " + std::to_string(inner.Dimension()));
  }
  const std::vector<double> point = Clamped(x.data());
  const objective::Evaluation e = budgeted_ ? budgeted_->Evaluate(point) : inner.Evaluate(point);
  return FitnessVector(e, inner, mode_);
}

std::pair<pagmo::vector_double, pagmo::vector_double> Udp::get_bounds() const {
  const auto n = static_cast<std::size_t>(Inner().Dimension());
  return {pagmo::vector_double(n, 0.0), pagmo::vector_double(n, 1.0)};
}

pagmo::vector_double::size_type Udp::get_nic() const {
  if (Inner().NumObjectives() > 1) return 0;  // penalized: see FitnessVector
  return mode_ == ConstraintMode::kNative ? static_cast<std::size_t>(Inner().NumConstraints()) : 0;
}

pagmo::vector_double::size_type Udp::get_nobj() const {
  return problem_ || budgeted_ ? static_cast<std::size_t>(Inner().NumObjectives()) : 1;
}

pagmo::vector_double Udp::batch_fitness(const pagmo::vector_double& xs) const {
  const objective::Problem& inner = Inner();
  const auto n = static_cast<std::size_t>(inner.Dimension());
  if (xs.size() % n != 0) {
    throw objective::InputError("pagmo UDP: batch of " + std::to_string(xs.size()) +
                                " values is not a multiple of the dimension " + std::to_string(n));
  }
  std::vector<std::vector<double>> points(xs.size() / n);
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = Clamped(xs.data() + i * n);
  std::vector<objective::Evaluation> evaluations;
  if (budgeted_) {
    evaluations = budgeted_->EvaluateBatch(points);
    if (evaluations.size() < points.size()) throw objective::BudgetExhausted();
  } else if (evaluator_) {
    evaluations = evaluator_->EvaluateBatch(inner, points);
  } else {
    evaluations = objective::SerialEvaluator().EvaluateBatch(inner, points);
  }
  pagmo::vector_double out;
  for (const auto& e : evaluations) {
    const pagmo::vector_double f = FitnessVector(e, inner, mode_);
    out.insert(out.end(), f.begin(), f.end());
  }
  return out;
}

pagmo::thread_safety Udp::get_thread_safety() const {
  // Problem::Evaluate is thread-safe; the budget wrapper is not.
  return budgeted_ ? pagmo::thread_safety::none : pagmo::thread_safety::basic;
}

std::string Udp::get_name() const {
  return problem_ || budgeted_ ? "gaitopt " + Inner().Name() : "gaitopt (empty)";
}

std::string Udp::get_extra_info() const {
  if (!problem_ && !budgeted_) return "";
  std::string info = std::string("sense folded in: pagmo minimizes ") +
                     (Inner().GetSense() == objective::Sense::kMaximize ? "-value" : "value") +
                     "; constraints " +
                     (mode_ == ConstraintMode::kNative ? "native (c <= 0 feasible)" : "penalized");
  if (budgeted_) {
    info += "; budget " + std::to_string(budgeted_->Budget()) + ", used " +
            std::to_string(budgeted_->Used());
  }
  return info + "\n";
}

}  // namespace gaitopt::pagmo_bridge
