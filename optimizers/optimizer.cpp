#include "optimizers/optimizer.hpp"

#include <ceres/version.h>

#include <Eigen/Core>
#include <chrono>
#include <nlopt.hpp>

#include "objective/input_error.hpp"

namespace gaitopt::optimizers {

const char* TerminationName(Termination t) {
  switch (t) {
    case Termination::kBudgetExhausted:
      return "budget_exhausted";
    case Termination::kStalled:
      return "stalled";
    case Termination::kFailed:
      return "failed";
  }
  return "unknown";
}

std::optional<std::string> ObjectivesError(const Optimizer& optimizer, const std::string& objective,
                                           int objectives) {
  if (optimizer.HandlesObjectives(objectives)) return std::nullopt;
  if (objectives == 1) {
    return "optimizer " + optimizer.Name() + " is multi-objective; objective " + objective +
           " has one objective: use a single-objective optimizer, or objective gait2";
  }
  return "optimizer " + optimizer.Name() + " is single-objective; objective " + objective +
         " has " + std::to_string(objectives) +
         " objectives: use a multi-objective optimizer (pagmo.nsga2, pagmo.moead, pagmo.nspso, "
         "pagmo.maco, pagmo.ihs)";
}

RunResult Optimizer::Run(objective::BudgetedProblem& problem, const RunContext& context) const {
  if (auto problem_text = CheckDimension(problem.Dimension()))
    throw objective::InputError(*problem_text);
  if (auto problem_text =
          ObjectivesError(*this, problem.Inner().Name(), problem.Inner().NumObjectives()))
    throw objective::InputError(*problem_text);
  const auto start = std::chrono::steady_clock::now();
  const long used_before = problem.Used();
  const double evaluation_before = problem.EvaluationSeconds();
  RunResult result;
  try {
    std::tie(result.termination, result.message) = DoRun(problem, context);
  } catch (const objective::BudgetExhausted&) {
    result.termination = Termination::kBudgetExhausted;
  }
  if (result.termination == Termination::kBudgetExhausted && result.message.empty()) {
    result.message =
        "used the whole budget of " + std::to_string(problem.Budget()) + " evaluations";
  }
  result.evaluations = problem.Used() - used_before;
  if (problem.Best()) {
    result.best_x = problem.Best()->x;
    result.best = problem.Best()->evaluation;
  }
  if (problem.BestFeasible()) {
    result.best_feasible_x = problem.BestFeasible()->x;
    result.best_feasible = problem.BestFeasible()->evaluation;
  }
  result.evaluation_time_s = problem.EvaluationSeconds() - evaluation_before;
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<std::pair<std::string, std::string>> NumericLibraryVersions() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  return {
      {"nlopt", std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix)},
      {"ceres", CERES_VERSION_STRING},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)}};
}

std::optional<std::string> TinyBudgetWarning(const Optimizer& optimizer, int dimension,
                                             long budget) {
  const std::optional<long> sample = optimizer.InitialSampleSize(dimension, budget);
  if (!sample || budget > *sample) return std::nullopt;
  // The smallest budget above the sample it makes (sizes may grow with the budget).
  long needed = *sample + 1;
  for (int i = 0; i < 100; ++i) {
    const std::optional<long> at = optimizer.InitialSampleSize(dimension, needed);
    if (!at || *at < needed) break;
    needed = *at + 1;
  }
  return optimizer.Name() + ": the budget of " + std::to_string(budget) +
         " is spent on its initial sample (population " + std::to_string(*sample) +
         "), so the run is a random sample; a budget of at least " + std::to_string(needed) +
         " does more than sample";
}

std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace gaitopt::optimizers
