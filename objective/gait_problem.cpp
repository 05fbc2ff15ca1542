#include "objective/gait_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "objective/gait_encoding.hpp"
#include "objective/gait_json.hpp"
#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "sim/instance.hpp"

namespace gaitopt::objective {

double DistanceFitness(double d_a, double d_m, const FitnessSettings& f) {
  return (d_a - f.k_dl * d_m) / ((f.k_du - f.k_dl) * d_m);  // Eq. (3)
}

double SwayFitness(double s_a, double s_m, const FitnessSettings& f) {
  return 1.0 - (s_a - f.k_sl * s_m) / ((f.k_su - f.k_sl) * s_m);  // Eq. (4)
}

double Fitness(double f_d, double f_s, const FitnessSettings& f) {
  return f.distance_weight * f_d + (1.0 - f.distance_weight) * f_s;  // Eq. (2)
}

namespace {

void CheckSingleRobot(const GaitSettings& settings) {
  if (auto problem = settings.Validate()) throw *problem;
  if (settings.suite.robust != RobustMode::kNone) {
    throw objective::InputError(
        "objective.robust = " + RobustModeText(settings.suite) +
        " asks for a robust objective over " + std::to_string(settings.suite.instances) +
        " robots, not one walk: walk one robot with objective.robust = none and "
        "objective.instance = K (the library builds the robust objective with "
        "MakeGaitObjective)");
  }
}

}  // namespace

GaitProblem::GaitProblem(const GaitSettings& settings) : settings_(settings) {
  CheckSingleRobot(settings_);
  Build(nullptr);
}

GaitProblem::GaitProblem(const GaitSettings& settings, const sim::WalkResult& nominal_manual)
    : settings_(settings) {
  CheckSingleRobot(settings_);
  Build(&nominal_manual);
}

GaitProblem::GaitProblem(const GaitSettings& settings, RobustBase) : settings_(settings) {
  if (auto problem = settings_.Validate()) throw *problem;
  Build(nullptr);  // instance 0: a robust mode needs objective.instance = 0
}

void GaitProblem::Build(const sim::WalkResult* nominal_manual) {
  const SuiteSettings& suite = settings_.suite;
  model_ = sim::BuildRobotModel(sim::DrawInstance(suite.instance, settings_.robot, suite.ranges,
                                                  settings_.sim.control_period),
                                settings_.sim);
  if (nominal_manual) {
    manual_ = *nominal_manual;
  } else if (suite.instance == 0) {
    manual_ = sim::SimulateWalk(model_, ManualGait());
  } else {
    manual_ = sim::SimulateWalk(settings_.robot, settings_.sim, ManualGait());
  }
  if (manual_.failure != sim::Failure::kNone) {
    throw objective::InputError("the manual gait's simulation failed under these settings (" +
                                manual_.failure_reason + "): no d_m, s_m to normalize by");
  }
  if (!(manual_.distance_m > 0) || !(manual_.sway_m > 0)) {
    throw objective::InputError(
        "the manual gait does not walk forward under these settings (d_m = " +
        std::to_string(manual_.distance_m) + " m, s_m = " + std::to_string(manual_.sway_m) +
        " m): eqs. (3)-(4) need d_m > 0 and s_m > 0");
  }
}

std::vector<std::string> GaitProblem::ConstraintNames() const {
  if (settings_.fitness.DistanceFloor()) return {"violation_m", "distance_shortfall_m"};
  return {"violation_m"};
}

std::vector<std::string> GaitProblem::MetricNames() const {
  return {"f_d", "f_s", "distance_m", "sway_m", "min_height_m", "ks", "kd"};
}

sim::Gait GaitProblem::Decode(const std::vector<double>& x) const {
  return objective::Decode(x, settings_.encoding, settings_.robot.joint_limit);
}

GaitEvaluation GaitProblem::EvaluateGait(const sim::Gait& gait) const {
  const FitnessSettings& f = settings_.fitness;
  GaitEvaluation e;
  e.walk = sim::SimulateWalk(model_, gait);
  if (e.walk.failure != sim::Failure::kNone) {
    e.f_d = e.f_s = e.fitness = std::numeric_limits<double>::quiet_NaN();
    e.violation = 1.0;
    if (f.DistanceFloor()) e.shortfall = 1.0;
    e.feasible = false;
    e.penalized = f.failure_value;
    return e;
  }
  e.f_d = DistanceFitness(e.walk.distance_m, manual_.distance_m, f);
  e.f_s = SwayFitness(e.walk.sway_m, manual_.sway_m, f);
  e.fitness = Fitness(e.f_d, e.f_s, f);
  e.violation = f.min_height - e.walk.min_height_m;
  if (e.walk.flipped) e.violation = std::max(e.violation, 0.0) + 1.0;
  if (f.DistanceFloor()) e.shortfall = f.min_distance - e.walk.distance_m;
  e.feasible = e.violation <= 0 && e.shortfall <= 0;
  // The one penalty rule: subtract penalty_weight per metre of violation (of each constraint).
  e.penalized = e.fitness - f.penalty_weight * std::max(e.violation, 0.0);
  if (f.DistanceFloor()) e.penalized -= f.penalty_weight * std::max(e.shortfall, 0.0);
  return e;
}

Evaluation GaitProblem::Evaluate(const std::vector<double>& x) const {
  const sim::Gait gait = Decode(x);
  const GaitEvaluation g = EvaluateGait(gait);
  Evaluation e;
  e.value = g.fitness;
  e.penalized = g.penalized;
  e.constraints = {g.violation};
  if (settings_.fitness.DistanceFloor()) e.constraints.push_back(g.shortfall);
  e.feasible = g.feasible;
  if (g.walk.failure != sim::Failure::kNone) {
    e.failure = std::string(sim::FailureName(g.walk.failure)) + ": " + g.walk.failure_reason;
    e.infeasible_reason = "simulation failed: " + e.failure;
  } else if (g.walk.flipped) {
    e.infeasible_reason = "flipped (body tilt " + std::to_string(g.walk.max_tilt_rad) + " rad)";
  } else if (!g.feasible) {
    if (g.violation > 0) {
      e.infeasible_reason = "body fell to " + std::to_string(g.walk.min_height_m) +
                            " m, below the " + std::to_string(settings_.fitness.min_height) +
                            " m allowed";
    }
    if (g.shortfall > 0) {
      e.infeasible_reason += std::string(e.infeasible_reason.empty() ? "" : "; ") + "walked " +
                             FormatNumber(g.walk.distance_m) + " m, short of the " +
                             FormatNumber(settings_.fitness.min_distance) +
                             " m distance floor (objective.min_distance)";
    }
  }
  e.metrics = {g.f_d,   g.f_s,  g.walk.distance_m, g.walk.sway_m, g.walk.min_height_m,
               gait.ks, gait.kd};
  return e;
}

std::vector<std::pair<std::string, std::string>> GaitProblem::RecordedSettings() const {
  return objective::RecordedSettings(settings_);
}

nlohmann::json GaitProblem::Decoded(const std::vector<double>& x) const {
  return GaitJson(Decode(x));
}

nlohmann::json GaitProblem::ObjectiveSpaceReferences() const {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json references = nlohmann::json::object();
  for (const auto& [label, walk] : {std::pair<const char*, sim::WalkResult>{"manual", ManualWalk()},
                                    {"paper_table2", EvaluateGait(PaperOptimizedGait()).walk}}) {
    references[label] = {{"distance_m", number(walk.distance_m)},
                         {"sway_m", number(walk.sway_m)},
                         {"min_height_m", number(walk.min_height_m)}};
  }
  const FitnessSettings& f = settings_.fitness;
  return {{"reference_gaits", references},
          {"weighted_sum",
           {{"d_m", ManualWalk().distance_m},
            {"s_m", ManualWalk().sway_m},
            {"w", f.distance_weight},
            {"k_du", f.k_du},
            {"k_dl", f.k_dl},
            {"k_su", f.k_su},
            {"k_sl", f.k_sl}}}};
}

}  // namespace gaitopt::objective
