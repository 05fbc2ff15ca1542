#include "objective/evaluation_fields.hpp"

#include <stdexcept>

#include "objective/input_error.hpp"

namespace gaitopt::objective {
namespace {

EvaluationField Number(const std::string& name, double v) {
  EvaluationField f;
  f.name = name;
  f.kind = EvaluationField::Kind::kNumber;
  f.number = v;
  return f;
}

EvaluationField Text(const std::string& name, const std::string& text) {
  EvaluationField f;
  f.name = name;
  f.kind = EvaluationField::Kind::kText;
  f.text = text;
  return f;
}

}  // namespace

std::vector<EvaluationField> EvaluationFields(const Problem& problem, const Evaluation& e) {
  const std::vector<std::string> constraints = problem.ConstraintNames();
  const std::vector<std::string> metrics = problem.MetricNames();
  if (e.constraints.size() != constraints.size() || e.metrics.size() != metrics.size()) {
    throw objective::InputError(
        "evaluation of " + problem.Name() + " has " + std::to_string(e.constraints.size()) +
        " constraints and " + std::to_string(e.metrics.size()) + " metrics: expected " +
        std::to_string(constraints.size()) + " and " + std::to_string(metrics.size()));
  }
  std::vector<EvaluationField> fields{Number("fitness", e.value), Number("penalized", e.penalized)};
  EvaluationField feasible;
  feasible.name = "feasible";
  feasible.kind = EvaluationField::Kind::kFlag;
  feasible.flag = e.feasible;
  fields.push_back(feasible);
  for (size_t i = 0; i < constraints.size(); ++i)
    fields.push_back(Number(constraints[i], e.constraints[i]));
  for (size_t i = 0; i < metrics.size(); ++i) fields.push_back(Number(metrics[i], e.metrics[i]));
  if (!e.failure.empty()) fields.push_back(Text("failure", e.failure));
  if (!e.infeasible_reason.empty())
    fields.push_back(Text("infeasible_reason", e.infeasible_reason));
  return fields;
}

std::vector<std::string> FixedFieldNames(const Problem& problem) {
  std::vector<std::string> names{"fitness", "penalized", "feasible"};
  for (const auto& n : problem.ConstraintNames()) names.push_back(n);
  for (const auto& n : problem.MetricNames()) names.push_back(n);
  return names;
}

std::optional<double> MetricValue(const Problem& problem, const Evaluation& e,
                                  const std::string& name) {
  const std::vector<std::string> names = problem.MetricNames();
  for (size_t i = 0; i < names.size() && i < e.metrics.size(); ++i)
    if (names[i] == name) return e.metrics[i];
  return std::nullopt;
}

}  // namespace gaitopt::objective
