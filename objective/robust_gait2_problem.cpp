#include "objective/robust_gait2_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>

#include "objective/evaluation_fields.hpp"
#include "objective/gait_encoding.hpp"

namespace gaitopt::objective {

namespace {

// The objectives folded over the instances: (distance, worst the shortest; sway, worst the
// largest).
std::pair<double, double> Folded(const SuiteSettings& suite, const std::vector<double>& distances,
                                 const std::vector<double>& sways) {
  return {RobustFold(suite, distances, false), RobustFold(suite, sways, true)};
}

}  // namespace

RobustGait2Problem::RobustGait2Problem(const GaitSettings& settings) : RobustProblem(settings) {}

std::vector<double> RobustGait2Problem::ReferencePoint() const {
  return {0.0, Settings().fitness.k_su * ManualWalk().sway_m};
}

Evaluation RobustGait2Problem::CombineParts(const std::vector<double>& x,
                                            std::vector<Evaluation> parts) const {
  std::vector<double> distances, sways;
  for (const Evaluation& p : parts) {
    distances.push_back(*MetricValue(Instance(0), p, "distance_m"));
    sways.push_back(*MetricValue(Instance(0), p, "sway_m"));
  }
  Evaluation e = RobustProblem::CombineParts(x, std::move(parts));
  const FitnessSettings& f = Settings().fitness;
  if (!e.failure.empty()) {
    e.objectives = {std::nan(""), std::nan("")};
    e.penalized_objectives = {f.failure_value, -f.failure_value};
    return e;
  }
  const auto [distance, sway] = Folded(Settings().suite, distances, sways);
  e.objectives = {distance, sway};
  double penalty = 0;
  for (const double c : e.constraints) penalty += f.penalty_weight * std::max(c, 0.0);
  e.penalized_objectives = {distance - penalty, sway + penalty};
  return e;
}

nlohmann::json RobustGait2Problem::ObjectiveSpaceReferences() const {
  nlohmann::json references = RobustProblem::ObjectiveSpaceReferences();
  for (const auto& [label, gait] : {std::pair<const char*, sim::Gait>{"manual", ManualGait()},
                                    {"paper_table2", PaperOptimizedGait()}}) {
    std::vector<double> distances, sways;
    bool walked = true;
    for (int k = 0; k < Parts(); ++k) {
      const GaitEvaluation g = Instance(k).EvaluateGait(gait);
      walked = walked && g.walk.failure == sim::Failure::kNone;
      distances.push_back(g.walk.distance_m);
      sways.push_back(g.walk.sway_m);
    }
    nlohmann::json& entry = references["reference_gaits"][label];
    entry["robust_distance_m"] = nullptr;
    entry["robust_sway_m"] = nullptr;
    if (walked) {  // (a failed walk has no distance: nothing to fold)
      const auto [distance, sway] = Folded(Settings().suite, distances, sways);
      entry["robust_distance_m"] = distance;
      entry["robust_sway_m"] = sway;
    }
  }
  return references;
}

}  // namespace gaitopt::objective
