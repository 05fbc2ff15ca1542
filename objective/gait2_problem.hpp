// The gait with two objectives ("gait2"): maximize the distance walked, minimize the
// accumulated side sway, the height constraint kept.
#pragma once

#include <string>
#include <vector>

#include "objective/gait_problem.hpp"

namespace gaitopt::objective {

// The gait problem with Evaluation::objectives = {distance_m (maximized), sway_m (minimized)}.
// `value` stays the eq. (2) fitness (the weighted sum of the two, normalized by the manual gait),
// so that where the weighted sum's optimum lies on the front can be read off the records.
// Penalty rule (for algorithms without constraint handling, e.g. every pagmo multi-objective
// algorithm): an infeasible point's penalized objectives are distance - penalty_weight * v and
// sway + penalty_weight * v (v: the violation in m, as in the single-objective penalty); a failed
// walk's are (failure_value m, -failure_value m), i.e. (-100 m, 100 m) by default.
class Gait2Problem : public GaitProblem {
 public:
  // As GaitProblem (one robot; InputError-style std::invalid_argument on bad settings).
  explicit Gait2Problem(const GaitSettings& settings);

  std::string Name() const override { return "gait2"; }
  int NumObjectives() const override { return 2; }
  std::vector<std::string> ObjectiveNames() const override { return {"distance_m", "sway_m"}; }
  std::vector<Sense> ObjectiveSenses() const override {
    return {Sense::kMaximize, Sense::kMinimize};
  }
  // (0 m, k_su * s_m): a gait counts when it walks forward at all and sways less than the
  // sway at which eq. (4)'s sway fitness reaches 0 (2 s_m with the paper's k_su = 2).
  std::vector<double> ReferencePoint() const override;
  Evaluation Evaluate(const std::vector<double>& x) const override;
};

}  // namespace gaitopt::objective
