#include "results/run_files.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "objective/checks.hpp"
#include "objective/gait_encoding.hpp"
#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "objective/registry.hpp"

namespace gaitopt::results {

TraceRecorder::TraceRecorder(const objective::Problem& problem) {
  const auto names = problem.MetricNames();
  for (const char* wanted : {"distance_m", "sway_m", "min_height_m"}) {
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == wanted) {
        metric_names_.push_back(wanted);
        metric_columns_.push_back(static_cast<int>(i));
      }
    }
  }
  if (problem.NumObjectives() == 2) {
    const auto objectives = problem.ObjectiveNames();
    for (size_t i = 0; i < objectives.size(); ++i) {
      if (std::find(metric_names_.begin(), metric_names_.end(), objectives[i]) !=
          metric_names_.end())
        continue;
      objective_names_.push_back(objectives[i]);
      objective_columns_.push_back(static_cast<int>(i));
    }
    senses_ = problem.ObjectiveSenses();
    const auto reference = objective::ToCosts(senses_, problem.ReferencePoint());
    front_.emplace(Costs2{reference.at(0), reference.at(1)});
  }
}

void TraceRecorder::OnEvaluation(const objective::BudgetedProblem& source, long index,
                                 const std::vector<double>&, const objective::Evaluation& e) {
  // The best-so-far columns are the wrapper's own (it has already counted this evaluation).
  const auto& feasible = source.BestFeasible();
  std::string row = std::to_string(index) + "," + CsvNumber(e.value) + "," +
                    CsvNumber(e.penalized) + "," + CsvNumber(source.Best()->evaluation.penalized) +
                    "," + (feasible ? CsvNumber(feasible->evaluation.value) : std::string()) + "," +
                    (e.feasible ? "1" : "0");
  for (int column : metric_columns_) row += "," + CsvNumber(e.metrics.at(column));
  if (front_) {
    for (int column : objective_columns_) row += "," + CsvNumber(e.objectives.at(column));
    if (e.feasible && e.objectives.size() == 2) {
      const auto costs = objective::ToCosts(senses_, e.objectives);
      front_->Insert({costs[0], costs[1]});
    }
    row += "," + CsvNumber(front_->Hypervolume());
    columns_.hypervolume.push_back(front_->Hypervolume());
  }
  rows_.push_back(std::move(row));
  columns_.value.push_back(e.value);
  columns_.penalized.push_back(e.penalized);
  columns_.best.push_back(source.Best()->evaluation.penalized);
  columns_.best_feasible.push_back(feasible ? feasible->evaluation.value : std::nan(""));
  columns_.feasible.push_back(e.feasible ? 1 : 0);
}

std::string TraceRecorder::Csv() const {
  std::string out = "evaluation,value,penalized,best,best_feasible,feasible";
  for (const auto& name : metric_names_) out += "," + name;
  if (front_) {
    for (const auto& name : objective_names_) out += "," + name;
    out += ",hypervolume";
  }
  out += "\n";
  for (const auto& row : rows_) out += row + "\n";
  return out;
}

namespace {

nlohmann::json PointJson(const objective::Problem& problem, const std::vector<double>& x,
                         const objective::Evaluation& e) {
  nlohmann::json j = {{"x", x},
                      {"value", JsonNumber(e.value)},
                      {"penalized", e.penalized},
                      {"feasible", e.feasible}};
  if (!e.constraints.empty()) j["constraints"] = e.constraints;
  const auto objective_names = problem.ObjectiveNames();
  if (!e.objectives.empty() && e.objectives.size() == objective_names.size()) {
    nlohmann::json objectives = nlohmann::json::object();
    for (size_t i = 0; i < objective_names.size(); ++i)
      objectives[objective_names[i]] = JsonNumber(e.objectives[i]);
    j["objectives"] = objectives;
  }
  if (!e.failure.empty()) j["failure"] = e.failure;
  if (!e.infeasible_reason.empty()) j["infeasible_reason"] = e.infeasible_reason;
  const auto names = problem.MetricNames();
  nlohmann::json metrics = nlohmann::json::object();
  for (size_t i = 0; i < names.size() && i < e.metrics.size(); ++i)
    metrics[names[i]] = JsonNumber(e.metrics[i]);
  j["metrics"] = metrics;
  if (nlohmann::json decoded = problem.Decoded(x); !decoded.is_null()) j["gait"] = decoded;
  return j;
}

}  // namespace

nlohmann::json BestJson(const objective::Problem& problem, const optimizers::RunResult& result) {
  nlohmann::json j = {{"objective", problem.Name()}};
  if (!result.best_x.empty()) {
    j["best"] = PointJson(problem, result.best_x, result.best);
  }
  if (result.best_feasible) {
    j["best_feasible"] = PointJson(problem, *result.best_feasible_x, *result.best_feasible);
    // The headline fields: the best feasible point at the top level.
    for (const char* key : {"x", "value", "feasible", "metrics", "gait"}) {
      if (j["best_feasible"].contains(key)) j[key] = j["best_feasible"][key];
    }
  } else if (!result.best_x.empty()) {
    for (const char* key : {"x", "value", "feasible", "metrics", "gait"}) {
      if (j["best"].contains(key)) j[key] = j["best"][key];
    }
  }
  return j;
}

nlohmann::json RunJson(const RunDescription& run, const optimizers::RunResult& result,
                       const nlohmann::json& context) {
  nlohmann::json options = nlohmann::json::object();
  for (const auto& [k, v] : run.options) options[k] = v;
  nlohmann::json settings = nlohmann::json::object();
  for (const auto& [k, v] : run.objective_settings) settings[k] = v;
  nlohmann::json j = {
      {"optimizer", run.optimizer},
      {"options", options},
      {"objective", run.objective},
      {"dimension", run.dimension},
      {"objective_settings", settings},
      {"seed", run.seed},
      {"budget", run.budget},
      {"threads", run.threads},
      {"evaluations", result.evaluations},
      {"termination", optimizers::TerminationName(result.termination)},
      {"message", result.message},
      {"best_value", JsonNumber(result.best.value)},
      {"best_feasible_value",
       result.best_feasible ? JsonNumber(result.best_feasible->value) : nlohmann::json()},
      {"wall_time_s", result.wall_time_s},
      {"evaluation_time_s", result.evaluation_time_s},
      {"context", context}};
  if (!run.base.empty()) j["base"] = run.base;
  return j;
}

std::vector<double> ReadRunBest(const std::string& run_folder) {
  namespace fs = std::filesystem;
  const fs::path best = fs::path(run_folder) / "best.json";
  if (!fs::exists(run_folder))
    throw objective::InputError(
        "run", "", "",
        "run '" + run_folder + "' does not exist: expected a run folder (DIR/runs/OPTIMIZER/SEED)");
  if (!fs::is_directory(run_folder))
    throw objective::InputError(
        "run", "", "",
        "run '" + run_folder +
            "' is not a folder: expected a run folder (DIR/runs/OPTIMIZER/SEED)");
  if (!fs::exists(best))
    throw objective::InputError(
        "run", "", "", "run '" + run_folder + "' holds no best.json: expected a run folder");
  std::ifstream in(best);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw objective::InputError(best.string() + " is not valid JSON: " + e.what());
  }
  const nlohmann::json name = j.is_object() ? j.value("objective", nlohmann::json()) : nullptr;
  const objective::ObjectiveEntry* entry =
      name.is_string() ? objective::FindObjective(name.get<std::string>()) : nullptr;
  if (!entry || !entry->walks || entry->objectives != 1 || !j.contains("x")) {
    throw objective::InputError(best.string() + " is not the best point of a gait run");
  }
  std::vector<double> x;
  try {
    x = j["x"].get<std::vector<double>>();
  } catch (const nlohmann::json::exception&) {
    throw objective::InputError(best.string() + ": x is not a list of numbers");
  }
  if (auto problem = objective::PointError(x, objective::kGaitDimension, best.string()))
    throw objective::InputError(*problem);
  return x;
}

}  // namespace gaitopt::results
