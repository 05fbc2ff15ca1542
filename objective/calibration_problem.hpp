// System identification as a Problem: the loss of sim.* settings against measured walks, on
// [0,1]^k (one coordinate per fitted setting). What is measured (Targets) and what is fitted
// (FitParameter) are plain values; results/calibration_input parses them from files and text.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "objective/gait_settings.hpp"
#include "objective/problem.hpp"
#include "sim/spec.hpp"

namespace gaitopt::objective {

// One measured quantity: a value with a tolerance, or bounds (min and/or max) that cost nothing
// inside. error = (simulated - value) / tolerance, or the excess beyond a bound / tolerance (0
// inside); the loss adds weight * error^2.
struct TargetQuantity {
  // "distance_m", "sway_m", "min_height_m" for a gait, and for a gait other than the manual one
  // (when the manual gait is a target) "distance_ratio" and "sway_ratio", its distance and sway
  // over the manual gait's; "total_mass_kg", "standing_height_m" for the robot.
  std::string name;
  std::optional<double> value, min, max;
  // Scale of the error, > 0, in the quantity's unit.
  double tolerance = 1;
  // >= 0.
  double weight = 1;

  // "0.086", ">= 0.15", "0.85..1.15".
  std::string TargetText() const;
  // Signed error in tolerances (0 inside bounds).
  double Error(double simulated) const;
};

// One gait walked by the robot, with what was measured of it.
struct TargetGait {
  // "manual", "paper-optimized", or the genome file's path as given.
  std::string label;
  // For manual and paper-optimized: the paper's table; for a genome file: decoded at each
  // evaluation (the decoding depends on sim.joint_limit).
  std::optional<sim::Gait> table;
  std::vector<double> genome;
  std::vector<TargetQuantity> quantities;
};

// The step-size check: every target gait is walked a second time at dt / divisor with the exact
// solver (the servo loop keeps its period, as in tests/sim_accuracy_test.cpp), and the relative
// disagreement of its distance and sway costs weight * (relative difference / tolerance)^2, so a
// fit that only works at the simulation's step (a discretization artifact) pays for it.
struct StepCheck {
  // Off: no reference walks, no term (a fit of simulated targets made at the same step).
  bool enabled = true;
  // The reference step is dt / divisor, an integer in [2, 16] (4: the accuracy test's step).
  int divisor = 4;
  // Relative disagreement worth one unit of error, (0, 1] (0.05: the accuracy test's 5 %).
  double tolerance = 0.05;
  // Weight of each of the two terms per gait, >= 0.
  double weight = 1;
  // Smallest reference magnitude the difference is taken relative to, m, > 0: a gait that walks
  // 1 mm at dt / divisor would otherwise make any difference huge.
  double floor_m = 0.01;

  // Error in tolerances of a quantity simulated as `at_dt` at the step and `at_fine` at
  // dt / divisor: (at_dt - at_fine) / (tolerance * max(|at_fine|, floor_m)).
  double Error(double at_dt, double at_fine) const;
  // The absolute tolerance of that error, in the quantity's unit.
  double AbsoluteTolerance(double at_fine) const;
  // "dt/4".
  std::string StepText() const;
};

// A targets file, parsed.
struct Targets {
  std::vector<TargetGait> gaits;
  // Constraints on the robot itself (no simulation needed).
  std::vector<TargetQuantity> robot;
  // The step-size check (the file's "step_check"; on with these defaults when absent).
  StepCheck step_check;
  // The file as read (recorded in the output folder).
  nlohmann::json source;
};

// One fitted setting: a real sim.* key over [lo, hi], linear or log-scaled.
struct FitParameter {
  std::string key;
  double lo = 0, hi = 1;
  bool log = false;

  // The setting's value at u in [0, 1].
  double At(double u) const;
  // The u in [0, 1] of a value (clamped).
  double Position(double value) const;
  // "KEY:lo:hi[:log]".
  std::string Text() const;
};

// The quantities the step check compares, in metric order.
inline const std::vector<std::string> kStepCheckedQuantities = {"distance_m", "sway_m"};

// The calibration loss on [0,1]^k (minimized). Metrics: every simulated quantity
// ("manual.distance_m", ..., "robot.total_mass_kg"); with the step check, for every gait and
// checked quantity its value at dt then at dt / divisor ("manual.distance_m@dt",
// "manual.distance_m@dt/4", "manual.sway_m@dt", ...); then, when a manual gait is among the
// targets, the eq. (2) fitness of every other gait ("paper-optimized.fitness").
class CalibrationProblem : public Problem {
 public:
  // Throws objective::InputError when a range end makes the settings invalid.
  CalibrationProblem(GaitSettings base, std::vector<FitParameter> fit, Targets targets);

  std::string Name() const override { return "calibration"; }
  int Dimension() const override { return static_cast<int>(fit_.size()); }
  Sense GetSense() const override { return Sense::kMinimize; }
  std::vector<std::string> MetricNames() const override;
  std::string VariableName(int i) const override { return fit_.at(i).key; }
  // The base settings' position in the box: the calibration starts from today's robot.
  std::vector<double> Centre() const override;
  Evaluation Evaluate(const std::vector<double>& x) const override;

  // The settings at x.
  GaitSettings SettingsAt(const std::vector<double>& x) const;
  // The step check's reference settings for `s`: the exact solver at s.sim.dt / divisor.
  GaitSettings ReferenceSettings(const GaitSettings& s) const;
  // The simulated value of each target quantity at x, in target order (gaits, then robot);
  // NaN for a failed walk. `failure` gets the reason ("" when none).
  std::vector<double> Simulate(const std::vector<double>& x, std::string* failure) const;
  const std::vector<FitParameter>& Fit() const { return fit_; }
  const Targets& GetTargets() const { return targets_; }

 private:
  GaitSettings base_;
  std::vector<FitParameter> fit_;
  Targets targets_;
};

// What is fitted and what is measured, as JSON that CalibrationFromJson reads back exactly
// (genomes and gait tables included, so no file is read again): how another process (an MPI
// rank) rebuilds a calibration.
nlohmann::json CalibrationJson(const std::vector<FitParameter>& fit, const Targets& targets);
// The inverse of CalibrationJson; throws InputError naming what is missing or damaged.
std::pair<std::vector<FitParameter>, Targets> CalibrationFromJson(const nlohmann::json& j);

// Loss of a failed walk (finite, above any loss a walking robot reaches in practice).
inline constexpr double kFailedCalibrationLoss = 1e6;

}  // namespace gaitopt::objective
