// The paper's gait fitness (eqs. 2-4) with its height constraint, as a Problem on [0,1]^65.
#pragma once

#include <vector>

#include "objective/gait_settings.hpp"
#include "objective/problem.hpp"
#include "sim/walk.hpp"

namespace gaitopt::objective {

// Walk and fitness of one gait.
struct GaitEvaluation {
  sim::WalkResult walk;
  // Eq. (3), eq. (4) and eq. (2); NaN when the walk failed.
  double f_d = 0, f_s = 0, fitness = 0;
  // Constraint value, m: min_height - lowest body height (+1 when flipped, 1 when failed);
  // feasible when <= 0.
  double violation = 0;
  // The distance floor's constraint value, m: min_distance - distance walked (1 when failed);
  // 0 when the floor is off.
  double shortfall = 0;
  bool feasible = true;
  // Fitness after the penalty rule (finite).
  double penalized = 0;
};

// Eq. (3): distance fitness.
double DistanceFitness(double d_a, double d_m, const FitnessSettings& f);
// Eq. (4): side-sway fitness.
double SwayFitness(double s_a, double s_m, const FitnessSettings& f);
// Eq. (2): f = w f_d + (1 - w) f_s (w = 0.7 in the paper).
double Fitness(double f_d, double f_s, const FitnessSettings& f);

// x -> gait -> simulated walk -> fitness, maximized. Metrics: f_d, f_s, distance_m, sway_m,
// min_height_m, ks, kd. Constructing it simulates the manual gait once to get d_m and s_m.
class GaitProblem : public Problem {
 public:
  // Throws std::invalid_argument when the settings are invalid, ask for a robust objective
  // (RobustProblem, MakeGaitObjective) or the manual gait does not walk forward under them (the
  // normalization of eqs. 3-4 needs d_m > 0 and s_m > 0). The robot is instance
  // settings.suite.instance (sim::DrawInstance); d_m and s_m are always the nominal robot's
  // (instance 0), so that the fitness of every instance is on one scale.
  explicit GaitProblem(const GaitSettings& settings);
  // The same with the nominal robot's manual walk given (it is not simulated again).
  GaitProblem(const GaitSettings& settings, const sim::WalkResult& nominal_manual);

  std::string Name() const override { return "gait"; }
  int Dimension() const override { return kGaitDimension; }
  Sense GetSense() const override { return Sense::kMaximize; }
  // 1 (the height), 2 with the distance floor (objective.min_distance > 0).
  int NumConstraints() const override { return settings_.fitness.DistanceFloor() ? 2 : 1; }
  std::vector<std::string> MetricNames() const override;
  // The height constraint, m: "violation_m"; with the distance floor also
  // "distance_shortfall_m".
  std::vector<std::string> ConstraintNames() const override;
  std::string VariableName(int i) const override { return GeneName(i); }
  // The manual gait's genome under these settings' encoding (ManualGenome).
  std::vector<double> Centre() const override { return ManualGenome(settings_.encoding); }
  Evaluation Evaluate(const std::vector<double>& x) const override;
  // Every gait setting as text (RecordedSettings(Settings())).
  std::vector<std::pair<std::string, std::string>> RecordedSettings() const override;
  // The decoded gait (GaitJson(Decode(x))).
  nlohmann::json Decoded(const std::vector<double>& x) const override;
  // The manual gait and the paper's Table 2 gait walked under these settings (distance_m,
  // sway_m, min_height_m), and eqs. (2)-(4) in metres (d_m, s_m, w, k_du, k_dl, k_su, k_sl),
  // so that a front plot can draw the weighted sum's iso-lines.
  nlohmann::json ObjectiveSpaceReferences() const override;

  // Evaluates a decoded gait directly (the manual and paper gaits need no genome).
  GaitEvaluation EvaluateGait(const sim::Gait& gait) const;
  sim::Gait Decode(const std::vector<double>& x) const;
  const GaitSettings& Settings() const { return settings_; }
  // The robot walked: instance settings.suite.instance of settings.robot.
  const sim::RobotSpec& Robot() const { return model_.spec; }
  // The manual gait's walk on the nominal robot under these settings: d_m = distance_m,
  // s_m = sway_m.
  const sim::WalkResult& ManualWalk() const { return manual_; }

 protected:
  // For RobustProblem: settings with a robust mode, walked on the nominal robot.
  struct RobustBase {};
  GaitProblem(const GaitSettings& settings, RobustBase);

 private:
  void Build(const sim::WalkResult* nominal_manual);

  GaitSettings settings_;
  // Built once from the settings, shared read-only by every evaluation and thread.
  sim::RobotModel model_;
  sim::WalkResult manual_;
};

}  // namespace gaitopt::objective
