// System identification: fit sim.* settings so that simulated walks match measured ones. The
// calibration is itself a Problem on [0,1]^k, minimized by any registered optimizer and recorded
// like any run (trace.csv, best.json, run.json) plus calibration.json and fit.csv.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "objective/objective_factory.hpp"
#include "objective/problem.hpp"
#include "optimizers/optimizer.hpp"

namespace gaitopt::results {

// One measured quantity: a value with a tolerance, or bounds (min and/or max) that cost nothing
// inside. error = (simulated - value) / tolerance, or the excess beyond a bound / tolerance (0
// inside); the loss adds weight * error^2.
struct TargetQuantity {
  // "distance_m", "sway_m", "min_height_m" for a gait; "total_mass_kg", "standing_height_m" for
  // the robot.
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

// A targets file, parsed.
struct Targets {
  std::vector<TargetGait> gaits;
  // Constraints on the robot itself (no simulation needed).
  std::vector<TargetQuantity> robot;
  // The file as read (recorded in the output folder).
  nlohmann::json source;
};

// Parses a targets file's JSON (schema in the README's Calibration section); genome paths are
// taken relative to `base_dir`. Throws objective::InputError naming `what` and the bad entry.
Targets ParseTargets(const nlohmann::json& j, const std::string& what, const std::string& base_dir);
// Reads and parses a targets file. Throws objective::InputError.
Targets ReadTargets(const std::string& path);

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

// Parses "KEY:lo:hi[:log]". Throws objective::InputError on unknown or non-real keys, keys not
// starting with "sim.", lo >= hi, non-positive lo with log.
FitParameter ParseFitParameter(const std::string& text);

// The calibration loss on [0,1]^k (minimized). Metrics: every simulated quantity
// ("manual.distance_m", ..., "robot.total_mass_kg") then, when a manual gait is among the
// targets, the eq. (2) fitness of every other gait ("paper-optimized.fitness").
class CalibrationProblem : public objective::Problem {
 public:
  // Throws objective::InputError when a range end makes the settings invalid.
  CalibrationProblem(objective::GaitSettings base, std::vector<FitParameter> fit, Targets targets);

  std::string Name() const override { return "calibration"; }
  int Dimension() const override { return static_cast<int>(fit_.size()); }
  objective::Sense GetSense() const override { return objective::Sense::kMinimize; }
  std::vector<std::string> MetricNames() const override;
  std::string VariableName(int i) const override { return fit_.at(i).key; }
  // The base settings' position in the box: the calibration starts from today's robot.
  std::vector<double> Centre() const override;
  objective::Evaluation Evaluate(const std::vector<double>& x) const override;

  // The settings at x.
  objective::GaitSettings SettingsAt(const std::vector<double>& x) const;
  // The simulated value of each target quantity at x, in target order (gaits, then robot);
  // NaN for a failed walk. `failure` gets the reason ("" when none).
  std::vector<double> Simulate(const std::vector<double>& x, std::string* failure) const;
  const std::vector<FitParameter>& Fit() const { return fit_; }
  const Targets& GetTargets() const { return targets_; }

 private:
  objective::GaitSettings base_;
  std::vector<FitParameter> fit_;
  Targets targets_;
};

// Loss of a failed walk (finite, above any loss a walking robot reaches in practice).
inline constexpr double kFailedCalibrationLoss = 1e6;

// One calibration: the calibrate command's options as values.
struct CalibrateSpec {
  std::string targets_path;
  std::vector<FitParameter> fit;
  // A registry name or A>B chain (default cmaes).
  std::string optimizer = "cmaes";
  long budget = 0;
  std::uint64_t seed = 1;
  int threads = 1;
  // Fixed settings (sim.* and objective.*) as given, applied before the fitted ones.
  objective::Settings fixed;
  optimizers::OptionValues optimizer_settings;
  // New folder (or the folder of the same calibration, which is then resumed).
  std::string out;
  std::vector<std::string> command;

  // The first problem in words, or nullopt.
  std::optional<std::string> Validate() const;
};

// One row of fit.csv.
struct FitRow {
  std::string gait, quantity, target;
  double tolerance = 0, simulated = 0, error = 0, weight = 1;
};

struct CalibrateOutcome {
  std::string optimizer;
  optimizers::RunResult result;
  // The fitted values (key, value) and the whole calibrated configuration (--config format).
  std::vector<std::pair<std::string, double>> fitted;
  nlohmann::json calibration;
  std::vector<FitRow> rows;
  // Fitness (eq. 2) of each non-manual gait at the fit, when a manual gait is among the targets.
  std::vector<std::pair<std::string, double>> fitness;
  // True when `out` already held this calibration, complete: nothing was run or written.
  bool already_complete = false;
};

// fit.csv text: gait,quantity,target,tolerance,simulated,error,weight.
std::string FitCsv(const std::vector<FitRow>& rows);

// Validates, reads the targets, runs the optimizer under the exact budget and records the run
// with RecordRun, then writes targets.json, fit.csv and calibration.json (last). A folder that
// holds the same calibration complete is reported as such (nothing rerun); one that holds the
// same calibration incomplete is redone; any other non-empty folder is refused. Throws
// objective::InputError on bad input (nothing written).
CalibrateOutcome RunCalibrate(const CalibrateSpec& spec);

}  // namespace gaitopt::results
