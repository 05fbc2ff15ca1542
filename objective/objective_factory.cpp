#include "objective/objective_factory.hpp"

#include "objective/input_error.hpp"
#include "objective/registry.hpp"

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

std::vector<ReferenceLine> ReferenceLines(const std::string& objective, const Settings& recorded) {
  const ObjectiveEntry* entry = FindObjective(objective);
  if (!entry || !entry->walks || entry->objectives != 1) return {};
  const GaitSettings settings = GaitSettingsFrom(recorded, nullptr);
  if (settings.suite.Active()) return {};
  const FitnessSettings& f = settings.fitness;
  // The manual walk is the normalizer: d_a = d_m and s_a = s_m (any positive scale).
  const double manual = Fitness(DistanceFitness(1.0, 1.0, f), SwayFitness(1.0, 1.0, f), f);
  return {{"manual gait (Table 1)", manual}};
}

ObjectiveSpec ResolveObjective(const std::string& name, std::optional<int> dimension,
                               const Settings& kv, Settings* rest) {
  const ObjectiveEntry& entry = ObjectiveNamed(name);
  ObjectiveSpec spec;
  spec.name = name;
  spec.objectives = entry.objectives;
  if (entry.walks) {
    if (dimension && *dimension != entry.dimension) {
      throw InputError("dim", "", "",
                       "dim " + std::to_string(*dimension) + " does not apply to " +
                           (entry.objectives == 1 ? "the gait" : name) + ": its dimension is " +
                           std::to_string(entry.dimension));
    }
    spec.dimension = entry.dimension;
    spec.gait = GaitSettingsFrom(kv, rest);
    if (!entry.robust && spec.gait.suite.robust != RobustMode::kNone) {
      throw InputError("objective", "", "",
                       "objective " + name + " walks one robot: objective.robust = " +
                           RobustModeText(spec.gait.suite) +
                           " applies to the single-objective gait only");
    }
    spec.settings_text = RecordedSettings(spec.gait);
    return spec;
  }
  spec.dimension = dimension ? *dimension : kDefaultTestDimension;
  if (spec.dimension < entry.min_dimension || spec.dimension > 100000) {
    throw InputError("dim", "", "",
                     "dim " + std::to_string(spec.dimension) + " is out of range: expected " +
                         std::to_string(entry.min_dimension) + "..100000 for " + name);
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
  const ObjectiveEntry* entry = FindObjective(spec.name);
  if (!entry) throw InputError("objective", "", "", "objective '" + spec.name + "' is unknown");
  return entry->make(spec);
}

const char* SenseName(Sense sense) { return sense == Sense::kMaximize ? "maximize" : "minimize"; }

std::optional<Sense> ParseSense(const std::string& text) {
  if (text == "maximize") return Sense::kMaximize;
  if (text == "minimize") return Sense::kMinimize;
  return std::nullopt;
}

}  // namespace gaitopt::objective
