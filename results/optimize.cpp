#include "results/optimize.hpp"

#include "objective/input_error.hpp"
#include "objective/thread_pool.hpp"
#include "optimizers/registry.hpp"
#include "results/run_files.hpp"

namespace gaitopt::results {

std::optional<std::string> OptimizeSpec::Validate() const {
  if (budget < 1) return "--budget " + std::to_string(budget) + " is invalid: expected >= 1";
  if (threads < 1 || threads > 256)
    return "--threads " + std::to_string(threads) + " is out of range: expected 1..256";
  try {
    optimizers::CheckOptimizerSettings({optimizer}, optimizer_settings);
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  if (out.empty()) return "--out is empty: expected a new folder";
  return std::nullopt;
}

OptimizeOutcome RunOptimize(const OptimizeSpec& spec) {
  if (auto problem = spec.Validate()) throw objective::InputError(*problem);
  const auto optimizer = optimizers::MakeOptimizer(spec.optimizer, spec.optimizer_settings);
  CheckFreshOutput(spec.out);
  const auto problem = objective::MakeProblem(spec.objective);

  objective::ThreadPool pool(spec.threads);
  TraceRecorder trace(*problem);
  objective::BudgetedProblem budgeted(*problem, spec.budget, &pool, &trace);
  OptimizeOutcome outcome{optimizer->Name(), optimizer->Run(budgeted, {spec.seed, std::nullopt})};
  const RunDescription run{optimizer->Name(),
                           optimizer->Options(),
                           spec.objective.name,
                           spec.objective.dimension,
                           spec.objective.settings_text,
                           spec.seed,
                           spec.budget,
                           spec.threads};
  RecordRun(spec.out, *problem, run, trace, outcome.result, ContextBlock(spec.command));
  return outcome;
}

}  // namespace gaitopt::results
