// The optimizer contract: Run(problem, context) under the problem's hard budget.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "objective/budgeted_problem.hpp"

namespace gaitopt::optimizers {

// Why a run ended.
enum class Termination {
  // The evaluation budget was spent (the normal end of a fixed-budget run).
  kBudgetExhausted,
  // The algorithm cannot make further progress (e.g. no offspring differ from their parents).
  kStalled,
  // An error stopped the run; see the message.
  kFailed,
};

// "budget_exhausted", "stalled", "failed".
const char* TerminationName(Termination t);

// What a run may start from.
struct RunContext {
  // Seed of every random draw of the run.
  std::uint64_t seed = 1;
  // Starting point (a chain's previous best); nullopt: the optimizer's own choice.
  std::optional<std::vector<double>> x0;
};

// The outcome of one run.
struct RunResult {
  // Best point by the penalized value and its evaluation.
  std::vector<double> best_x;
  objective::Evaluation best;
  // Best feasible point, when one was found.
  std::optional<std::vector<double>> best_feasible_x;
  std::optional<objective::Evaluation> best_feasible;
  // Evaluations used (equal to the budget unless the run stopped early).
  long evaluations = 0;
  Termination termination = Termination::kBudgetExhausted;
  // Human-readable account of how the run ended.
  std::string message;
  double wall_time_s = 0;
  // Part of wall_time_s spent inside the objective's evaluations.
  double evaluation_time_s = 0;
};

// Options as (key, value-as-text) pairs, every key present.
using OptionValues = std::vector<std::pair<std::string, std::string>>;

// One optimization algorithm with its options fixed at construction.
class Optimizer {
 public:
  virtual ~Optimizer() = default;
  // Registry name ("cmaes", "ssga>ceres", ...).
  virtual std::string Name() const = 0;
  // Every option with its value (defaults filled in), keys prefixed by the name ("cmaes.sigma0").
  virtual OptionValues Options() const = 0;
  // Runs until the budget is spent (or the algorithm cannot continue). Never throws
  // BudgetExhausted; throws objective::InputError before any evaluation when CheckDimension
  // refuses the problem's dimension or ObjectivesError its objectives; other exceptions
  // propagate.
  RunResult Run(objective::BudgetedProblem& problem, const RunContext& context) const;
  // What makes the options unfit for a problem of this dimension (e.g. a population smaller
  // than the n + 1 points CRS2 needs), naming the option, its value and what was expected; nullopt
  // when they fit. Options are validated without a problem; this is the part that needs one.
  virtual std::optional<std::string> CheckDimension(int dimension) const {
    (void)dimension;
    return std::nullopt;
  }
  // Whether the optimizer handles a problem with this many objectives: 1 unless it says otherwise
  // (pagmo's multi-objective algorithms handle 2, pagmo.ihs both).
  virtual bool HandlesObjectives(int objectives) const { return objectives == 1; }
  // Evaluations of the initial population or sample the algorithm evaluates before any step
  // that uses what it saw, in a problem of this dimension under this budget (auto sizes may
  // depend on the budget); nullopt when it has none (random search, Ceres, chains).
  virtual std::optional<long> InitialSampleSize(int dimension, long budget) const {
    (void)dimension;
    (void)budget;
    return std::nullopt;
  }

 protected:
  // The algorithm itself; may stop by letting BudgetExhausted escape. Returns how it ended when
  // it stops on its own.
  virtual std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                                    const RunContext& context) const = 0;
};

// When `budget` is spent on the optimizer's initial sample alone (budget <= its size), a
// one-line warning naming the sample's size and the smallest budget that does more than
// sample; nullopt otherwise (or when the optimizer has no initial sample).
std::optional<std::string> TinyBudgetWarning(const Optimizer& optimizer, int dimension,
                                             long budget);

// When `optimizer` does not handle the `objectives` objectives of `objective` (a single-objective
// optimizer on gait2, a multi-objective one on gait), the refusal naming both; nullopt otherwise.
std::optional<std::string> ObjectivesError(const Optimizer& optimizer, const std::string& objective,
                                           int objectives);

// Versions of the numerical libraries linked in (NLopt, Ceres, Eigen) as name -> version.
std::vector<std::pair<std::string, std::string>> NumericLibraryVersions();

// A derived seed for a sub-stream (splitmix64 of seed and stream index).
std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream);

}  // namespace gaitopt::optimizers
