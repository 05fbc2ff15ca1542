#include "objective/objective_factory.hpp"

#include "objective/gait2_problem.hpp"
#include "objective/input_error.hpp"
#include "objective/robust_problem.hpp"
#include "objective/test_functions.hpp"

namespace gaitopt::objective {

namespace {

bool IsObjectiveKey(const std::string& key) {
  return key.rfind("sim.", 0) == 0 || key.rfind("objective.", 0) == 0;
}

}  // namespace

GaitSettings GaitSettingsFrom(const Settings& kv, Settings* rest) {
  GaitSettings settings;
  for (const auto& [key, value] : kv) {
    if (!IsObjectiveKey(key) && rest) {
      rest->emplace_back(key, value);
      continue;
    }
    if (auto problem = ApplySetting(settings, key, value)) throw InputError(*problem);
  }
  if (auto problem = settings.Validate()) throw InputError(*problem);
  return settings;
}

ObjectiveSpec ResolveObjective(const std::string& name, std::optional<int> dimension,
                               const Settings& kv, Settings* rest) {
  ObjectiveSpec spec;
  spec.name = name;
  if (name == "gait" || name == "gait2") {
    if (dimension && *dimension != kGaitDimension) {
      throw InputError("dim " + std::to_string(*dimension) + " does not apply to " +
                       (name == "gait" ? "the gait" : name) + ": its dimension is 65");
    }
    spec.dimension = kGaitDimension;
    spec.objectives = name == "gait2" ? 2 : 1;
    spec.gait = GaitSettingsFrom(kv, rest);
    if (name == "gait2" && spec.gait.suite.robust != RobustMode::kNone) {
      throw InputError(
          "objective gait2 walks one robot: objective.robust = " + RobustModeText(spec.gait.suite) +
          " applies to the single-objective gait only");
    }
    spec.settings_text = RecordedSettings(spec.gait);
    return spec;
  }
  const auto function = ParseTestFunction(name);
  if (!function) {
    throw InputError(
        "objective '" + name +
        "' is unknown: expected gait, gait2, sphere, ellipsoid, rosenbrock, rastrigin or sleep");
  }
  spec.dimension = dimension ? *dimension : 10;
  const int min_dim = *function == TestFunction::kRosenbrock ? 2 : 1;
  if (spec.dimension < min_dim || spec.dimension > 100000) {
    throw InputError("dim " + std::to_string(spec.dimension) + " is out of range: expected " +
                     std::to_string(min_dim) + "..100000 for " + name);
  }
  for (const auto& [key, value] : kv) {
    if (IsObjectiveKey(key)) {
      GaitSettings scratch;  // names an unknown key with the list of valid ones
      if (auto problem = ApplySetting(scratch, key, value)) throw InputError(*problem);
      throw InputError("setting '" + key + "' applies to the gait, not to " + name);
    }
    if (!rest) throw InputError("setting '" + key + "' does not apply to " + name);
    rest->emplace_back(key, value);
  }
  return spec;
}

std::unique_ptr<Problem> MakeProblem(const ObjectiveSpec& spec) {
  if (spec.name == "gait") return MakeGaitObjective(spec.gait);
  if (spec.name == "calibration") {
    if (!spec.calibration) throw InputError("objective calibration without its fit and targets");
    return std::make_unique<CalibrationProblem>(spec.gait, spec.calibration->fit,
                                                spec.calibration->targets);
  }
  if (spec.name == "gait2") {
    try {
      return std::make_unique<Gait2Problem>(spec.gait);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }
  const auto function = ParseTestFunction(spec.name);
  if (!function) throw InputError("objective '" + spec.name + "' is unknown");
  return std::make_unique<TestProblem>(*function, spec.dimension);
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

const char* SenseName(Sense sense) { return sense == Sense::kMaximize ? "maximize" : "minimize"; }

std::optional<Sense> ParseSense(const std::string& text) {
  if (text == "maximize") return Sense::kMaximize;
  if (text == "minimize") return Sense::kMinimize;
  return std::nullopt;
}

}  // namespace gaitopt::objective
