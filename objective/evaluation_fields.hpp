// One evaluation as named fields: the record `gaitopt evaluate --json` prints and the Python
// module returns, built in one place from the problem's own names.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objective/problem.hpp"

namespace gaitopt::objective {

// One named field of an evaluation's record.
struct EvaluationField {
  enum class Kind { kNumber, kFlag, kText };
  std::string name;
  Kind kind = Kind::kNumber;
  // The value of a kNumber field (may be NaN, e.g. the fitness of a failed walk).
  double number = 0;
  // The value of a kFlag field.
  bool flag = false;
  // The value of a kText field.
  std::string text;
};

// The fields of `e`, in this order: fitness (Evaluation::value), penalized, feasible, one per
// constraint (Problem::ConstraintNames, e.g. violation_m), one per metric (Problem::MetricNames,
// e.g. f_d, distance_m, ks), then failure and infeasible_reason when they are not empty.
// Throws std::invalid_argument when `e` does not have the problem's constraint/metric count.
std::vector<EvaluationField> EvaluationFields(const Problem& problem, const Evaluation& e);

// Names of the numeric and flag fields EvaluationFields gives for every evaluation of `problem`
// (the text fields failure and infeasible_reason appear only when not empty).
std::vector<std::string> FixedFieldNames(const Problem& problem);

// The value of metric `name` of `e`, or nullopt when the problem has no such metric.
std::optional<double> MetricValue(const Problem& problem, const Evaluation& e,
                                  const std::string& name);

}  // namespace gaitopt::objective
