#include "objective/calibration_problem.hpp"

#include <algorithm>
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

double StepCheck::AbsoluteTolerance(double at_fine) const {
  return tolerance * std::max(std::abs(at_fine), floor_m);
}

double StepCheck::Error(double at_dt, double at_fine) const {
  if (!std::isfinite(at_dt) || !std::isfinite(at_fine))
    return std::numeric_limits<double>::quiet_NaN();
  return (at_dt - at_fine) / AbsoluteTolerance(at_fine);
}

std::string StepCheck::StepText() const { return "dt/" + std::to_string(divisor); }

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
  if (fit_.empty())
    throw InputError("fit", "", "", "fit: no setting to fit: expected at least one");
  std::set<std::string> keys;
  for (const auto& p : fit_) {
    if (!keys.insert(p.key).second)
      throw InputError("fit", "", "", "fit: '" + p.key + "' is fitted twice");
    for (double end : {p.lo, p.hi}) {
      GaitSettings s = base_;
      auto problem = ApplySetting(s, p.key, FormatNumber(end));
      if (!problem) problem = s.Validate();
      if (problem) {
        throw InputError("fit", "", "",
                         "fit '" + p.Text() + "': the range end " + FormatNumber(end) +
                             " is invalid: " + problem->what());
      }
    }
  }
  if (targets_.step_check.enabled) {
    if (auto problem = ReferenceSettings(base_).Validate()) {
      throw InputError("step_check.divisor = " + std::to_string(targets_.step_check.divisor) +
                       " is invalid for sim.dt = " + FormatNumber(base_.sim.dt) +
                       ": the reference step " + targets_.step_check.StepText() + ": " +
                       problem->what());
    }
  }
}

GaitSettings CalibrationProblem::ReferenceSettings(const GaitSettings& s) const {
  GaitSettings reference = s;
  reference.sim.solver = sim::Solver::kExact;
  reference.sim.dt = s.sim.dt / targets_.step_check.divisor;
  return reference;
}

std::vector<std::string> CalibrationProblem::MetricNames() const {
  std::vector<std::string> names;
  bool manual = false;
  for (const auto& g : targets_.gaits) {
    manual = manual || g.label == "manual";
    for (const auto& q : g.quantities) names.push_back(g.label + "." + q.name);
  }
  for (const auto& q : targets_.robot) names.push_back("robot." + q.name);
  if (targets_.step_check.enabled) {
    for (const auto& g : targets_.gaits) {
      for (const auto& q : kStepCheckedQuantities) {
        names.push_back(g.label + "." + q + "@dt");
        names.push_back(g.label + "." + q + "@" + targets_.step_check.StepText());
      }
    }
  }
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
  for (size_t i = 0; i < fit_.size(); ++i) {
    // Within the range's ends, which the constructor applied: every key's range is an interval.
    if (auto problem = ApplySetting(s, fit_[i].key, FormatNumber(fit_[i].At(x.at(i)))))
      throw std::logic_error(problem->what());
  }
  return s;
}

namespace {

// A gait's quantity; the ratios are to the manual gait's walk (`manual`, present whenever a
// ratio is a target: ParseTargets checks it).
double Quantity(const sim::WalkResult& w, const std::string& name, const sim::WalkResult* manual) {
  if (name == "distance_m") return w.distance_m;
  if (name == "sway_m") return w.sway_m;
  if (name == "distance_ratio") return w.distance_m / manual->distance_m;
  if (name == "sway_ratio") return w.sway_m / manual->sway_m;
  return w.min_height_m;
}

}  // namespace

std::vector<double> CalibrationProblem::Simulate(const std::vector<double>& x,
                                                 std::string* failure) const {
  const GaitSettings s = SettingsAt(x);
  const bool check = targets_.step_check.enabled;
  const GaitSettings reference = check ? ReferenceSettings(s) : s;
  std::vector<double> out;
  failure->clear();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (auto problem = s.Validate()) *failure = std::string("invalid settings: ") + problem->what();
  if (auto problem = reference.Validate(); check && failure->empty() && problem) {
    *failure =
        "invalid reference settings (" + targets_.step_check.StepText() + "): " + problem->what();
  }
  // Walks `gait` under `settings`; sets *failure (labelled) on the first failed walk.
  auto walk = [&](const TargetGait& g, const GaitSettings& settings, const std::string& label) {
    sim::WalkResult w;
    if (!failure->empty()) return w;
    const sim::Gait gait =
        g.table ? *g.table : Decode(g.genome, settings.encoding, settings.robot.joint_limit);
    w = sim::SimulateWalk(settings.robot, settings.sim, gait);
    if (w.failure != sim::Failure::kNone)
      *failure = label + ": " + sim::FailureName(w.failure) + ": " + w.failure_reason;
    return w;
  };
  std::optional<sim::WalkResult> manual;
  std::vector<sim::WalkResult> walks, fine;
  for (const auto& g : targets_.gaits) walks.push_back(walk(g, s, g.label));
  if (check) {
    for (const auto& g : targets_.gaits)
      fine.push_back(walk(g, reference, g.label + " at " + targets_.step_check.StepText()));
  }
  const bool ok = failure->empty();
  for (size_t i = 0; i < targets_.gaits.size(); ++i)
    if (targets_.gaits[i].label == "manual") manual = walks[i];
  for (size_t i = 0; i < targets_.gaits.size(); ++i) {
    for (const auto& q : targets_.gaits[i].quantities)
      out.push_back(ok ? Quantity(walks[i], q.name, manual ? &*manual : nullptr) : nan);
  }
  for (const auto& q : targets_.robot)
    out.push_back(q.name == "total_mass_kg" ? s.robot.TotalMass() : s.robot.StandingHeight());
  for (size_t i = 0; i < fine.size(); ++i) {
    for (const auto& q : kStepCheckedQuantities) {
      out.push_back(ok ? Quantity(walks[i], q, nullptr) : nan);
      out.push_back(ok ? Quantity(fine[i], q, nullptr) : nan);
    }
  }
  if (manual) {
    for (size_t i = 0; i < targets_.gaits.size(); ++i) {
      if (targets_.gaits[i].label == "manual") continue;
      const auto& w = walks[i];
      const double f = ok && manual->distance_m > 0 && manual->sway_m > 0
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
  if (targets_.step_check.enabled) {
    // The step-size check: (value at dt, value at dt / divisor) pairs, distance and sway per gait.
    const StepCheck& check = targets_.step_check;
    for (size_t k = 0; k < targets_.gaits.size() * kStepCheckedQuantities.size(); ++k, m += 2) {
      const double err = check.Error(e.metrics[m], e.metrics[m + 1]);
      loss += check.weight * err * err;
    }
  }
  e.value = loss;
  e.penalized = std::isfinite(loss) ? loss : kFailedCalibrationLoss;
  return e;
}

namespace {

nlohmann::json QuantitiesJson(const std::vector<TargetQuantity>& quantities) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& q : quantities) {
    nlohmann::json j = {{"name", q.name}, {"tolerance", q.tolerance}, {"weight", q.weight}};
    if (q.value) j["value"] = *q.value;
    if (q.min) j["min"] = *q.min;
    if (q.max) j["max"] = *q.max;
    out.push_back(j);
  }
  return out;
}

std::vector<TargetQuantity> QuantitiesFromJson(const nlohmann::json& j) {
  std::vector<TargetQuantity> out;
  for (const auto& e : j) {
    TargetQuantity q;
    q.name = e.at("name").get<std::string>();
    q.tolerance = e.at("tolerance").get<double>();
    q.weight = e.at("weight").get<double>();
    if (e.contains("value")) q.value = e["value"].get<double>();
    if (e.contains("min")) q.min = e["min"].get<double>();
    if (e.contains("max")) q.max = e["max"].get<double>();
    out.push_back(q);
  }
  return out;
}

}  // namespace

nlohmann::json CalibrationJson(const std::vector<FitParameter>& fit, const Targets& targets) {
  nlohmann::json j = {{"fit", nlohmann::json::array()},
                      {"gaits", nlohmann::json::array()},
                      {"robot", QuantitiesJson(targets.robot)},
                      {"source", targets.source}};
  const StepCheck& c = targets.step_check;
  j["step_check"] = {{"enabled", c.enabled},
                     {"divisor", c.divisor},
                     {"tolerance", c.tolerance},
                     {"weight", c.weight},
                     {"floor_m", c.floor_m}};
  for (const auto& p : fit)
    j["fit"].push_back({{"key", p.key}, {"lo", p.lo}, {"hi", p.hi}, {"log", p.log}});
  for (const auto& g : targets.gaits) {
    nlohmann::json gait = {{"label", g.label}, {"quantities", QuantitiesJson(g.quantities)}};
    if (g.table) {
      gait["angles"] = g.table->angles;
      gait["ks"] = g.table->ks;
      gait["kd"] = g.table->kd;
    } else {
      gait["genome"] = g.genome;
    }
    j["gaits"].push_back(gait);
  }
  return j;
}

std::pair<std::vector<FitParameter>, Targets> CalibrationFromJson(const nlohmann::json& j) {
  std::pair<std::vector<FitParameter>, Targets> out;
  try {
    for (const auto& p : j.at("fit")) {
      out.first.push_back({p.at("key").get<std::string>(), p.at("lo").get<double>(),
                           p.at("hi").get<double>(), p.at("log").get<bool>()});
    }
    Targets& t = out.second;
    for (const auto& g : j.at("gaits")) {
      TargetGait gait;
      gait.label = g.at("label").get<std::string>();
      gait.quantities = QuantitiesFromJson(g.at("quantities"));
      if (g.contains("angles")) {
        sim::Gait table;
        g["angles"].get_to(table.angles);
        table.ks = g.at("ks").get<double>();
        table.kd = g.at("kd").get<double>();
        gait.table = table;
      } else {
        gait.genome = g.at("genome").get<std::vector<double>>();
      }
      t.gaits.push_back(std::move(gait));
    }
    t.robot = QuantitiesFromJson(j.at("robot"));
    t.source = j.at("source");
    const auto& c = j.at("step_check");
    t.step_check.enabled = c.at("enabled").get<bool>();
    t.step_check.divisor = c.at("divisor").get<int>();
    t.step_check.tolerance = c.at("tolerance").get<double>();
    t.step_check.weight = c.at("weight").get<double>();
    t.step_check.floor_m = c.at("floor_m").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("calibration description is damaged: ") + e.what());
  }
  return out;
}

}  // namespace gaitopt::objective
