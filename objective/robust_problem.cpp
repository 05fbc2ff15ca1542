#include "objective/robust_problem.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"

namespace gaitopt::objective {

double RobustFold(const SuiteSettings& suite, std::vector<double> values, bool larger_is_worse) {
  const double k = static_cast<double>(values.size());
  // Worst first.
  if (larger_is_worse) {
    std::sort(values.begin(), values.end(), std::greater<double>());
  } else {
    std::sort(values.begin(), values.end());
  }
  std::size_t count = values.size();  // kMean
  if (suite.robust == RobustMode::kWorst) count = 1;
  if (suite.robust == RobustMode::kCvar) {
    // ceil(alpha K) worst instances; the small tolerance keeps alpha = m / K at m.
    count = static_cast<std::size_t>(std::ceil(suite.cvar_alpha * k - 1e-9));
    count = std::clamp<std::size_t>(count, 1, values.size());
  }
  double sum = 0;
  for (std::size_t i = 0; i < count; ++i) sum += values[i];
  return sum / static_cast<double>(count);
}

RobustProblem::RobustProblem(const GaitSettings& settings) : GaitProblem(settings, RobustBase{}) {
  if (settings.suite.robust == RobustMode::kNone)
    throw objective::InputError("RobustProblem needs objective.robust = mean, cvar:ALPHA or worst");
  GaitSettings one = settings;
  one.suite.robust = RobustMode::kNone;
  for (int k = 1; k <= settings.suite.instances; ++k) {
    one.suite.instance = k;
    instances_.push_back(std::make_unique<GaitProblem>(one, ManualWalk()));
  }
}

std::vector<std::string> RobustProblem::MetricNames() const {
  std::vector<std::string> names = GaitProblem::MetricNames();
  names.push_back("feasible_share");
  return names;
}

Evaluation RobustProblem::EvaluatePart(const std::vector<double>& x, int part) const {
  return instances_[part]->Evaluate(x);
}

Evaluation RobustProblem::Evaluate(const std::vector<double>& x) const {
  std::vector<Evaluation> parts;
  for (int k = 0; k < Parts(); ++k) parts.push_back(EvaluatePart(x, k));
  return CombineParts(x, std::move(parts));
}

Evaluation RobustProblem::CombineParts(const std::vector<double>& x,
                                       std::vector<Evaluation> parts) const {
  (void)x;
  const SuiteSettings& suite = Settings().suite;
  const FitnessSettings& f = Settings().fitness;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool floor = f.DistanceFloor();
  std::vector<double> values, violations, shortfalls;
  int feasible = 0;
  Evaluation e;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Evaluation& p = parts[k];
    if (!p.failure.empty() && e.failure.empty())
      e.failure = "instance " + std::to_string(k + 1) + ": " + p.failure;
    values.push_back(p.value);
    violations.push_back(p.constraints.at(0));
    if (floor) shortfalls.push_back(p.constraints.at(1));
    feasible += p.feasible ? 1 : 0;
  }
  // Each constraint folded on its own, in the same mode as the fitness.
  const double violation = RobustFold(suite, violations, true);
  const double shortfall = floor ? RobustFold(suite, shortfalls, true) : 0.0;
  e.constraints = {violation};
  if (floor) e.constraints.push_back(shortfall);
  e.metrics.assign(GaitProblem::MetricNames().size(), 0.0);
  for (const auto& p : parts)
    for (std::size_t i = 0; i < e.metrics.size(); ++i)
      e.metrics[i] += p.metrics[i] / static_cast<double>(parts.size());
  e.metrics.push_back(static_cast<double>(feasible) / static_cast<double>(parts.size()));
  const std::string share = std::to_string(feasible) + "/" + std::to_string(parts.size());
  if (!e.failure.empty()) {
    e.value = nan;
    e.penalized = f.failure_value;
    e.feasible = false;
    e.infeasible_reason = "simulation failed on " + e.failure;
    return e;
  }
  e.value = RobustFold(suite, values, false);
  e.feasible = violation <= 0 && shortfall <= 0;
  // The one penalty rule, on the folded value and constraints.
  e.penalized = e.value - f.penalty_weight * (std::max(violation, 0.0) + std::max(shortfall, 0.0));
  if (!e.feasible) {
    const std::string over = " (" + RobustModeText(suite) + " over " +
                             std::to_string(parts.size()) + " instances; feasible on " + share +
                             ")";
    if (violation > 0)
      e.infeasible_reason = "robust height violation " + FormatNumber(violation) + " m";
    if (shortfall > 0) {
      e.infeasible_reason += std::string(e.infeasible_reason.empty() ? "" : "; ") +
                             "robust distance shortfall " + FormatNumber(shortfall) +
                             " m below the " + FormatNumber(f.min_distance) + " m floor";
    }
    e.infeasible_reason += over;
  }
  return e;
}

GaitProblem MakeGaitProblem(const GaitSettings& settings) {
  try {
    return GaitProblem(settings);
  } catch (const InputError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

std::unique_ptr<GaitProblem> MakeGaitObjective(const GaitSettings& settings) {
  try {
    if (settings.suite.robust != RobustMode::kNone)
      return std::make_unique<RobustProblem>(settings);
    return std::make_unique<GaitProblem>(settings);
  } catch (const InputError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

}  // namespace gaitopt::objective
