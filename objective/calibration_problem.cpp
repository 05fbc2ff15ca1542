#include "objective/calibration_problem.hpp"

#include <cmath>
#include <limits>
#include <set>

#include "objective/gait_encoding.hpp"
#include "objective/gait_problem.hpp"
#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "sim/walk.hpp"

namespace gaitopt::objective {

std::string TargetQuantity::TargetText() const {
  if (value) return FormatNumber(*value);
  if (min && max) return FormatNumber(*min) + ".." + FormatNumber(*max);
  if (min) return ">= " + FormatNumber(*min);
  return "<= " + FormatNumber(*max);
}

double TargetQuantity::Error(double simulated) const {
  if (!std::isfinite(simulated)) return std::numeric_limits<double>::quiet_NaN();
  if (value) return (simulated - *value) / tolerance;
  if (min && simulated < *min) return (simulated - *min) / tolerance;
  if (max && simulated > *max) return (simulated - *max) / tolerance;
  return 0.0;
}

double FitParameter::At(double u) const {
  return log ? lo * std::pow(hi / lo, u) : lo + u * (hi - lo);
}

double FitParameter::Position(double value) const {
  const double u = log ? std::log(value / lo) / std::log(hi / lo) : (value - lo) / (hi - lo);
  return std::isfinite(u) ? std::min(1.0, std::max(0.0, u)) : 0.5;
}

std::string FitParameter::Text() const {
  return key + ":" + FormatNumber(lo) + ":" + FormatNumber(hi) + (log ? ":log" : "");
}

CalibrationProblem::CalibrationProblem(GaitSettings base, std::vector<FitParameter> fit,
                                       Targets targets)
    : base_(std::move(base)), fit_(std::move(fit)), targets_(std::move(targets)) {
  if (fit_.empty()) throw InputError("fit: no setting to fit: expected at least one");
  std::set<std::string> keys;
  for (const auto& p : fit_) {
    if (!keys.insert(p.key).second) throw InputError("fit: '" + p.key + "' is fitted twice");
    for (double end : {p.lo, p.hi}) {
      GaitSettings s = base_;
      ApplySetting(s, p.key, FormatNumber(end));
      if (auto problem = s.Validate()) {
        throw InputError("fit '" + p.Text() + "': the range end " + FormatNumber(end) +
                         " is invalid: " + *problem);
      }
    }
  }
}

std::vector<std::string> CalibrationProblem::MetricNames() const {
  std::vector<std::string> names;
  bool manual = false;
  for (const auto& g : targets_.gaits) {
    manual = manual || g.label == "manual";
    for (const auto& q : g.quantities) names.push_back(g.label + "." + q.name);
  }
  for (const auto& q : targets_.robot) names.push_back("robot." + q.name);
  if (manual) {
    for (const auto& g : targets_.gaits)
      if (g.label != "manual") names.push_back(g.label + ".fitness");
  }
  return names;
}

std::vector<double> CalibrationProblem::Centre() const {
  std::vector<double> x;
  for (const auto& p : fit_) {
    double value = 0;
    for (const auto& k : SettingKeys()) {
      if (k.key == p.key) value = *ParseReal(k.get(base_));
    }
    x.push_back(p.Position(value));
  }
  return x;
}

GaitSettings CalibrationProblem::SettingsAt(const std::vector<double>& x) const {
  GaitSettings s = base_;
  for (size_t i = 0; i < fit_.size(); ++i)
    ApplySetting(s, fit_[i].key, FormatNumber(fit_[i].At(x.at(i))));
  return s;
}

std::vector<double> CalibrationProblem::Simulate(const std::vector<double>& x,
                                                 std::string* failure) const {
  const GaitSettings s = SettingsAt(x);
  std::vector<double> out;
  failure->clear();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (auto problem = s.Validate()) *failure = "invalid settings: " + *problem;
  std::optional<sim::WalkResult> manual;
  std::vector<sim::WalkResult> walks;
  for (const auto& g : targets_.gaits) {
    sim::WalkResult w;
    if (failure->empty()) {
      const sim::Gait gait = g.table ? *g.table : Decode(g.genome, s.encoding, s.robot.joint_limit);
      w = sim::SimulateWalk(s.robot, s.sim, gait);
      if (w.failure != sim::Failure::kNone) {
        *failure = g.label + ": " + sim::FailureName(w.failure) + ": " + w.failure_reason;
      }
    }
    const bool ok = failure->empty();
    for (const auto& q : g.quantities) {
      if (!ok) {
        out.push_back(nan);
      } else if (q.name == "distance_m") {
        out.push_back(w.distance_m);
      } else if (q.name == "sway_m") {
        out.push_back(w.sway_m);
      } else {
        out.push_back(w.min_height_m);
      }
    }
    if (g.label == "manual") manual = w;
    walks.push_back(w);
  }
  for (const auto& q : targets_.robot)
    out.push_back(q.name == "total_mass_kg" ? s.robot.TotalMass() : s.robot.StandingHeight());
  if (manual) {
    for (size_t i = 0; i < targets_.gaits.size(); ++i) {
      if (targets_.gaits[i].label == "manual") continue;
      const auto& w = walks[i];
      const double f = failure->empty() && manual->distance_m > 0 && manual->sway_m > 0
                           ? Fitness(DistanceFitness(w.distance_m, manual->distance_m, s.fitness),
                                     SwayFitness(w.sway_m, manual->sway_m, s.fitness), s.fitness)
                           : nan;
      out.push_back(f);
    }
  }
  return out;
}

Evaluation CalibrationProblem::Evaluate(const std::vector<double>& x) const {
  Evaluation e;
  e.metrics = Simulate(x, &e.failure);
  if (!e.failure.empty()) {
    e.value = std::numeric_limits<double>::quiet_NaN();
    e.penalized = kFailedCalibrationLoss;
    e.feasible = false;
    e.infeasible_reason = "simulation failed: " + e.failure;
    return e;
  }
  double loss = 0;
  size_t m = 0;
  for (const auto& g : targets_.gaits) {
    for (const auto& q : g.quantities) {
      const double err = q.Error(e.metrics[m++]);
      loss += q.weight * err * err;
    }
  }
  for (const auto& q : targets_.robot) {
    const double err = q.Error(e.metrics[m++]);
    loss += q.weight * err * err;
  }
  e.value = loss;
  e.penalized = std::isfinite(loss) ? loss : kFailedCalibrationLoss;
  return e;
}

}  // namespace gaitopt::objective
