#include "objective/gait2_problem.hpp"

#include <algorithm>
#include <cmath>

#include "objective/evaluation_fields.hpp"

namespace gaitopt::objective {

Gait2Problem::Gait2Problem(const GaitSettings& settings) : GaitProblem(settings) {}

std::vector<double> Gait2Problem::ReferencePoint() const {
  return {0.0, Settings().fitness.k_su * ManualWalk().sway_m};
}

Evaluation Gait2Problem::Evaluate(const std::vector<double>& x) const {
  Evaluation e = GaitProblem::Evaluate(x);
  const double distance = *MetricValue(*this, e, "distance_m");
  const double sway = *MetricValue(*this, e, "sway_m");
  const FitnessSettings& f = Settings().fitness;
  if (!e.failure.empty()) {
    e.objectives = {std::nan(""), std::nan("")};
    e.penalized_objectives = {f.failure_value, -f.failure_value};
    return e;
  }
  e.objectives = {distance, sway};
  // The one penalty rule, per metre of violation (of each constraint), on both objectives.
  double penalty = 0;
  for (const double c : e.constraints) penalty += f.penalty_weight * std::max(c, 0.0);
  e.penalized_objectives = {distance - penalty, sway + penalty};
  return e;
}

}  // namespace gaitopt::objective
