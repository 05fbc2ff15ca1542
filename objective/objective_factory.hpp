// The objective factory: what a run is evaluated on, from its name and KEY=VALUE settings.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "objective/calibration_problem.hpp"
#include "objective/gait_problem.hpp"
#include "objective/gait_settings.hpp"
#include "objective/problem.hpp"
#include "objective/registry.hpp"
#include "objective/robust_problem.hpp"

namespace gaitopt::objective {

// Gait settings from the defaults and the pairs whose key starts with "sim." or "objective.";
// other keys are appended to `rest` (or refused when rest is null). Validated; throws
// InputError naming the bad key or value.
GaitSettings GaitSettingsFrom(const Settings& kv, Settings* rest);

// Resolves `name` ("gait", "gait2" (two objectives, Gait2Problem), "sphere", "ellipsoid",
// "rosenbrock", "rastrigin", "sleep"), the dimension of a test function (default 10; the gait is
// always 65) and the settings; the settings that are not the objective's (optimizer keys) are
// appended to `rest`. Throws InputError on bad input.
ObjectiveSpec ResolveObjective(const std::string& name, std::optional<int> dimension,
                               const Settings& kv, Settings* rest);

// Builds the Problem of a resolved spec (simulating the manual gait once for the gait; a
// CalibrationProblem for "calibration"). Throws InputError when the gait settings leave no d_m,
// s_m to normalize by.
std::unique_ptr<Problem> MakeProblem(const ObjectiveSpec& spec);
// A value a figure draws as a horizontal line beside the runs' curves.
struct ReferenceLine {
  std::string label;
  double value = 0;
};
// The reference lines of a campaign on `objective` with its recorded settings: for the
// single-objective gait on the robot the manual gait normalizes (objective.instance 0, no robust
// mode), the manual gait's eq. (2) value (d = d_m, s = s_m: 0.2 at the paper's weights and
// scales, another value when objective.distance_weight or the k's differ); none otherwise (another
// robot, a robust fold, two objectives, a test function), since no record holds its value there.
// Throws InputError for settings that do not parse.
std::vector<ReferenceLine> ReferenceLines(const std::string& objective, const Settings& recorded);

// "maximize" or "minimize" (as recorded in the files).
const char* SenseName(Sense sense);
// The inverse of SenseName; nullopt for any other text.
std::optional<Sense> ParseSense(const std::string& text);

}  // namespace gaitopt::objective
