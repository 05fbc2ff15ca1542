// A gaitopt Problem as a pagmo2 user-defined problem (UDP): bounds [0,1]^n, fitness with the
// sense folded in (pagmo minimizes), the problem's constraints as pagmo inequalities, and
// batch_fitness through gaitopt's batch evaluation. Only users of this header link pagmo.
#pragma once

#include <memory>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>
#include <string>
#include <utility>

#include "objective/budgeted_problem.hpp"
#include "objective/evaluator.hpp"
#include "objective/problem.hpp"

namespace gaitopt::pagmo_bridge {

// How the problem's inequality constraints reach pagmo.
enum class ConstraintMode {
  // fitness = [cost(value), c_1, ..., c_m] with c_i <= 0 feasible; a failed evaluation gives the
  // penalized cost and its (violated) constraints. For pagmo algorithms that handle constraints.
  kNative,
  // fitness = [cost(penalized value)], no constraints: the problem's one penalty rule. For
  // algorithms that refuse constrained problems.
  kPenalized,
};

// The pagmo fitness vector of one gaitopt evaluation (sense folded in: cost = value for a
// minimized problem, -value for a maximized one).
pagmo::vector_double FitnessVector(const objective::Evaluation& e, objective::Sense sense,
                                   ConstraintMode mode);
// The pagmo fitness vector of one evaluation of `problem`: FitnessVector above for one objective;
// for several, the costs of Evaluation::penalized_objectives (senses folded in), always
// penalized: pagmo's multi-objective algorithms take no constraints.
pagmo::vector_double FitnessVector(const objective::Evaluation& e,
                                   const objective::Problem& problem, ConstraintMode mode);

// A gaitopt Problem as a pagmo UDP. Two ways to build it:
// - from a shared Problem (pure: any pagmo algorithm, island, archipelago or bfe may call it
//   from any thread; batch_fitness runs on the given Evaluator, e.g. a ThreadPool, which takes
//   batches from several threads at once);
// - from a BudgetedProblem (counted: every evaluation goes through the budget wrapper, which
//   records it and throws objective::BudgetExhausted when the budget is spent; single-threaded,
//   as gaitopt's pagmo optimizers use it).
// Points outside [0,1] (cmaes/xnes without force_bounds) are evaluated clamped into the box.
class Udp {
 public:
  // An empty UDP (pagmo requires default construction); evaluating it throws.
  Udp() = default;
  // Pure: wraps `problem`; `evaluator` (optional; else serial) runs batch_fitness.
  explicit Udp(std::shared_ptr<const objective::Problem> problem,
               ConstraintMode mode = ConstraintMode::kNative,
               std::shared_ptr<objective::Evaluator> evaluator = nullptr);
  // Counted: wraps `budgeted` (not owned; must outlive every copy of this UDP).
  Udp(objective::BudgetedProblem* budgeted, ConstraintMode mode);

  // pagmo UDP interface.
  pagmo::vector_double fitness(const pagmo::vector_double& x) const;
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const;
  pagmo::vector_double::size_type get_nic() const;
  // The problem's objectives (Problem::NumObjectives).
  pagmo::vector_double::size_type get_nobj() const;
  // Evaluates the points concatenated in `xs` (n values each) as one gaitopt batch; in counted
  // mode a batch cut short by the budget is recorded, then BudgetExhausted is thrown.
  pagmo::vector_double batch_fitness(const pagmo::vector_double& xs) const;
  bool has_batch_fitness() const { return true; }
  pagmo::thread_safety get_thread_safety() const;
  std::string get_name() const;
  std::string get_extra_info() const;

 private:
  const objective::Problem& Inner() const;
  std::vector<double> Clamped(const double* x) const;

  std::shared_ptr<const objective::Problem> problem_;
  objective::BudgetedProblem* budgeted_ = nullptr;
  ConstraintMode mode_ = ConstraintMode::kNative;
  std::shared_ptr<objective::Evaluator> evaluator_;
};

}  // namespace gaitopt::pagmo_bridge
