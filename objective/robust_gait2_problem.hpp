// The two-objective gait on robot instances: distance and sway, each folded over the instances
// (mean, CVaR or worst), so that a multi-objective optimizer finds a front of robust gaits.
#pragma once

#include <string>
#include <vector>

#include "objective/robust_problem.hpp"

namespace gaitopt::objective {

// "gait2" with objective.robust: the gait on instances 1..K as RobustProblem walks it (common
// random numbers, parts run in parallel), with Evaluation::objectives = {robust_distance_m
// (maximized): the fold of the instances' distances, the worst being the shortest;
// robust_sway_m (minimized): the fold of their sways, the worst being the largest}, each in the
// suite's mode (mean, cvar:ALPHA: the mean of the worst ceil(alpha K) for that objective alone,
// or worst). `value`, the constraints (height, and the distance floor when set), feasibility
// and the metrics (the instances' mean distance_m and sway_m among them) are RobustProblem's.
// Penalty rule as Gait2Problem's, on the folded objectives and constraints: distance -
// penalty_weight * v and sway + penalty_weight * v (v the sum of the positive folded
// constraint values, m); a failure on any instance gives (failure_value m, -failure_value m).
class RobustGait2Problem : public RobustProblem {
 public:
  // settings.suite.robust != kNone; throws InputError like RobustProblem.
  explicit RobustGait2Problem(const GaitSettings& settings);

  std::string Name() const override { return "gait2"; }
  int NumObjectives() const override { return 2; }
  std::vector<std::string> ObjectiveNames() const override {
    return {"robust_distance_m", "robust_sway_m"};
  }
  std::vector<Sense> ObjectiveSenses() const override {
    return {Sense::kMaximize, Sense::kMinimize};
  }
  // (0 m, k_su * s_m) as Gait2Problem's, s_m the nominal robot's manual sway.
  std::vector<double> ReferencePoint() const override;
  Evaluation CombineParts(const std::vector<double>& x,
                          std::vector<Evaluation> parts) const override;
  // GaitProblem's, with each reference gait's robust_distance_m and robust_sway_m (the manual
  // and Table 2 gaits folded over the same instances), so that fronts draw them.
  nlohmann::json ObjectiveSpaceReferences() const override;
};

}  // namespace gaitopt::objective
