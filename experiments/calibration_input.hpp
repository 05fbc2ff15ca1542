// The calibrate command's input as values: the targets file, the fitted settings (--fit) and
// the split of the other settings into fixed ones and optimizer options.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "objective/calibration_problem.hpp"
#include "objective/objective_factory.hpp"
#include "optimizers/optimizer.hpp"

namespace gaitopt::experiments {

using objective::CalibrationProblem;
using objective::FitParameter;
using objective::kFailedCalibrationLoss;
using objective::StepCheck;
using objective::TargetGait;
using objective::TargetQuantity;
using objective::Targets;

// Parses a targets file's JSON (schema: docs/calibration.md); genome paths are
// taken relative to `base_dir`. Throws objective::InputError naming `what` and the bad entry.
Targets ParseTargets(const nlohmann::json& j, const std::string& what, const std::string& base_dir);
// Reads and parses a targets file. Throws objective::InputError.
Targets ReadTargets(const std::string& path);

// Parses "KEY:lo:hi[:log]". Throws objective::InputError on unknown or non-real keys, keys not
// starting with "sim.", lo >= hi, non-positive lo with log.
FitParameter ParseFitParameter(const std::string& text);

// The settings given to calibrate (--set/--config), split: sim.* and objective.* are fixed
// settings of the robot, every other key an optimizer option (NAME.KEY), each in order.
struct CalibrationSettings {
  objective::Settings fixed;
  optimizers::OptionValues optimizer_settings;
};
CalibrationSettings SplitCalibrationSettings(const objective::Settings& settings);

}  // namespace gaitopt::experiments
