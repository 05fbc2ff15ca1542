// The robust gait objective: one evaluation walks the gait on K robot instances and folds the
// fitness and the height constraint over them (mean, CVaR or worst).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "objective/gait_problem.hpp"

namespace gaitopt::objective {

// Fold of K values (in instance order) by a robust mode: the mean; the mean of the worst
// ceil(alpha * K) (CVaR); or the worst. `larger_is_worse`: a constraint's violation (the worst
// is the largest); otherwise a fitness (the worst is the smallest).
double RobustFold(const SuiteSettings& suite, std::vector<double> values, bool larger_is_worse);

// The gait on robot instances 1..K (settings.suite.instances) with common random numbers: the
// same K robots for every point, so the value is deterministic. Every instance's fitness is
// normalized by the nominal robot's manual gait. Value: the fold of the instances' fitness;
// constraints: the fold of their height violations (and, with the distance floor, of their
// distance shortfalls), each in the same mode; a simulation failure on
// any instance fails the evaluation (named). Metrics: the gait's, averaged over the instances,
// and feasible_share (share of instances feasible on their own). One evaluation is K parts,
// which a thread pool runs in parallel (Problem::Parts); Decode, Settings and the manual walk
// are the nominal robot's, as for GaitProblem.
class RobustProblem : public GaitProblem {
 public:
  // settings.suite.robust != kNone. Throws std::invalid_argument like GaitProblem.
  explicit RobustProblem(const GaitSettings& settings);

  std::vector<std::string> MetricNames() const override;
  Evaluation Evaluate(const std::vector<double>& x) const override;
  int Parts() const override { return static_cast<int>(instances_.size()); }
  Evaluation EvaluatePart(const std::vector<double>& x, int part) const override;
  Evaluation CombineParts(const std::vector<double>& x,
                          std::vector<Evaluation> parts) const override;

  // The problem of instance part + 1 (part in [0, Parts())).
  const GaitProblem& Instance(int part) const { return *instances_[part]; }

 private:
  std::vector<std::unique_ptr<GaitProblem>> instances_;
};

// Builds the gait Problem of one robot; InputError when the settings leave no d_m, s_m to
// normalize by, or ask for a robust objective (use MakeGaitObjective).
GaitProblem MakeGaitProblem(const GaitSettings& settings);
// Builds the gait objective the settings describe: a RobustProblem when objective.robust is set,
// the GaitProblem of one robot otherwise. InputError as MakeGaitProblem.
std::unique_ptr<GaitProblem> MakeGaitObjective(const GaitSettings& settings);

}  // namespace gaitopt::objective
