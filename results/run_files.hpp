// The files of one run: trace.csv, best.json, run.json (written atomically).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "objective/budgeted_problem.hpp"
#include "optimizers/optimizer.hpp"
#include "results/files.hpp"
#include "results/hypervolume.hpp"

namespace gaitopt::results {

// A trace as numbers: one entry per evaluation, in counting order (NaN where the CSV is empty).
struct TraceColumns {
  std::vector<double> value, penalized, best, best_feasible;
  std::vector<char> feasible;
  // Two-objective problems only: the hypervolume of the feasible non-dominated set so far.
  std::vector<double> hypervolume;
};

// Records every evaluation as a trace row, in the order the wrapper counted them.
class TraceRecorder : public objective::EvaluationSink {
 public:
  explicit TraceRecorder(const objective::Problem& problem);
  void OnEvaluation(const objective::BudgetedProblem& source, long index,
                    const std::vector<double>& x, const objective::Evaluation& e) override;
  // The CSV text: header `evaluation,value,penalized,best,best_feasible,feasible` plus, for the
  // gait, `distance_m,sway_m,min_height_m`; for a two-objective problem also every objective
  // that is not already a column, then `hypervolume`: that of the feasible non-dominated set so
  // far against Problem::ReferencePoint() (Front2D, costs = objectives with their senses
  // folded in). Numbers in round-trip precision; empty = none yet.
  std::string Csv() const;
  // The feasible non-dominated set so far (two-objective problems; nullptr otherwise).
  const Front2D* Front() const { return front_ ? &*front_ : nullptr; }
  long Rows() const { return static_cast<long>(rows_.size()); }
  // The same rows as numbers (the columns value, penalized, best, best_feasible, feasible).
  const TraceColumns& Columns() const { return columns_; }

 private:
  std::vector<std::string> metric_names_;
  std::vector<int> metric_columns_;           // indices into Evaluation::metrics written to the CSV
  std::vector<std::string> objective_names_;  // objectives written as their own columns
  std::vector<int> objective_columns_;        // their indices into Evaluation::objectives
  std::vector<objective::Sense> senses_;
  std::optional<Front2D> front_;
  std::vector<std::string> rows_;
  TraceColumns columns_;
};

// Everything describing a run, for run.json.
struct RunDescription {
  std::string optimizer;
  optimizers::OptionValues options;
  std::string objective;
  int dimension = 0;
  // Objective settings (every key) for the gait; empty for test functions.
  std::vector<std::pair<std::string, std::string>> objective_settings;
  std::uint64_t seed = 0;
  long budget = 0;
  int threads = 1;
  // The optimizer a named variant runs (optimizers::OptimizerSpec); "" for no variant.
  std::string base;
};

// best.json: the best point (by penalized value) and the best feasible point, with metrics;
// for the gait also the decoded gains and 9 x 16 angle table.
nlohmann::json BestJson(const objective::Problem& problem, const optimizers::RunResult& result);
// run.json: the description, the result summary and the context block.
nlohmann::json RunJson(const RunDescription& run, const optimizers::RunResult& result,
                       const nlohmann::json& context);

// Reads the best feasible point (or the best point) of a gait run folder (its best.json).
// Throws objective::InputError when the folder is missing or is not a gait run.
std::vector<double> ReadRunBest(const std::string& run_folder);

}  // namespace gaitopt::results
