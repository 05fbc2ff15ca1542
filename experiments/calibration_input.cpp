#include "experiments/calibration_input.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "objective/gait_encoding.hpp"
#include "objective/input_error.hpp"
#include "objective/parse.hpp"

namespace gaitopt::experiments {

namespace {

using objective::InputError;
namespace fs = std::filesystem;

const std::vector<std::string> kGaitQuantities = {"distance_m", "sway_m", "min_height_m",
                                                  "distance_ratio", "sway_ratio"};
const std::vector<std::string> kRobotQuantities = {"total_mass_kg", "standing_height_m"};

double Number(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number() || !std::isfinite(j.get<double>()))
    throw InputError(where + " = " + j.dump() + " is invalid: expected a finite number");
  return j.get<double>();
}

TargetQuantity ParseQuantity(const std::string& name, const nlohmann::json& j,
                             const std::string& where) {
  if (!j.is_object()) {
    throw InputError(where +
                     " must be an object {\"value\" or \"min\"/\"max\", \"tolerance\"[, "
                     "\"weight\"]}, got " +
                     j.dump());
  }
  TargetQuantity q;
  q.name = name;
  for (const auto& [key, v] : j.items()) {
    const std::string w = where + "." + key;
    if (key == "value") {
      q.value = Number(v, w);
    } else if (key == "min") {
      q.min = Number(v, w);
    } else if (key == "max") {
      q.max = Number(v, w);
    } else if (key == "tolerance") {
      q.tolerance = Number(v, w);
      if (!(q.tolerance > 0)) throw InputError(w + " = " + v.dump() + " is invalid: expected > 0");
    } else if (key == "weight") {
      q.weight = Number(v, w);
      if (!(q.weight >= 0)) throw InputError(w + " = " + v.dump() + " is invalid: expected >= 0");
    } else if (key != "note") {
      throw InputError(where + ": unknown field '" + key +
                       "': expected value, min, max, tolerance, weight or note");
    }
  }
  if (!j.contains("tolerance")) throw InputError(where + " has no tolerance: expected one > 0");
  if (q.value && (q.min || q.max))
    throw InputError(where + " has both a value and bounds: expected one or the other");
  if (!q.value && !q.min && !q.max) throw InputError(where + " has no value, min or max");
  if (q.min && q.max && !(*q.min < *q.max)) {
    throw InputError(where + ": min " + objective::FormatNumber(*q.min) + " >= max " +
                     objective::FormatNumber(*q.max) + ": expected an empty-free range min < max");
  }
  return q;
}

std::vector<TargetQuantity> ParseQuantities(const nlohmann::json& j,
                                            const std::vector<std::string>& allowed,
                                            const std::string& where,
                                            const std::set<std::string>& skip) {
  std::vector<TargetQuantity> out;
  for (const auto& [key, v] : j.items()) {
    if (skip.count(key)) continue;
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where + ": unknown quantity '" + key + "': expected " + list);
    }
    out.push_back(ParseQuantity(key, v, where + "." + key));
  }
  return out;
}

// The targets file's "step_check": false (off) or an object of the StepCheck fields.
objective::StepCheck ParseStepCheck(const nlohmann::json& j, const std::string& what) {
  objective::StepCheck check;
  const std::string where = what + ": step_check";
  if (j.is_boolean()) {
    check.enabled = j.get<bool>();
    return check;
  }
  if (!j.is_object()) {
    throw InputError(where + " = " + j.dump() +
                     " is invalid: expected false (off) or an object {\"divisor\", "
                     "\"tolerance\", \"weight\", \"floor_m\"}");
  }
  for (const auto& [key, v] : j.items()) {
    const std::string w = where + "." + key;
    if (key == "divisor") {
      const double d = Number(v, w);
      if (!(d >= 2 && d <= 16 && d == std::floor(d)))
        throw InputError(w + " = " + v.dump() + " is invalid: expected an integer in [2, 16]");
      check.divisor = static_cast<int>(d);
    } else if (key == "tolerance") {
      check.tolerance = Number(v, w);
      if (!(check.tolerance > 0 && check.tolerance <= 1))
        throw InputError(w + " = " + v.dump() + " is invalid: expected a fraction in (0, 1]");
    } else if (key == "weight") {
      check.weight = Number(v, w);
      if (!(check.weight >= 0))
        throw InputError(w + " = " + v.dump() + " is invalid: expected >= 0");
    } else if (key == "floor_m") {
      check.floor_m = Number(v, w);
      if (!(check.floor_m > 0))
        throw InputError(w + " = " + v.dump() + " is invalid: expected > 0 (m)");
    } else if (key != "note") {
      throw InputError(where + ": unknown field '" + key +
                       "': expected divisor, tolerance, weight, floor_m or note");
    }
  }
  return check;
}

bool IsRealSimKey(const std::string& key) {
  if (key.rfind("sim.", 0) != 0) return false;
  for (const auto& k : objective::SettingKeys())
    if (k.key == key) return k.real;
  return false;
}

}  // namespace

Targets ParseTargets(const nlohmann::json& j, const std::string& what,
                     const std::string& base_dir) {
  if (!j.is_object() || !j.contains("gaits") || !j["gaits"].is_array()) {
    throw InputError(what +
                     " must be a JSON object with a list \"gaits\" (and optionally "
                     "\"robot\")");
  }
  for (const auto& [key, v] : j.items()) {
    if (key != "gaits" && key != "robot" && key != "step_check" && key != "note") {
      throw InputError(what + ": unknown field '" + key +
                       "': expected gaits, robot, step_check or note");
    }
  }
  Targets t;
  t.source = j;
  std::set<std::string> labels;
  for (size_t i = 0; i < j["gaits"].size(); ++i) {
    const auto& g = j["gaits"][i];
    const std::string where = what + ": gaits[" + std::to_string(i) + "]";
    if (!g.is_object() || !g.contains("gait") || !g["gait"].is_string()) {
      throw InputError(where +
                       " must be an object with \"gait\": \"manual\", \"paper-optimized\""
                       " or a genome file");
    }
    TargetGait gait;
    gait.label = g["gait"].get<std::string>();
    if (gait.label == "manual") {
      gait.table = objective::ManualGait();
    } else if (gait.label == "paper-optimized") {
      gait.table = objective::PaperOptimizedGait();
    } else {
      fs::path path(gait.label);
      if (path.is_relative()) path = fs::path(base_dir) / path;
      std::ifstream in(path);
      if (!in) {
        throw InputError(where + ": gait '" + gait.label +
                         "' is neither manual, paper-optimized nor a readable genome file");
      }
      nlohmann::json genome;
      try {
        genome = nlohmann::json::parse(in);
        gait.genome = genome.at("x").get<std::vector<double>>();
      } catch (const nlohmann::json::exception&) {
        throw InputError(where + ": genome file '" + path.string() +
                         "' must hold {\"x\": [65 numbers in [0, 1]]}");
      }
      if (static_cast<int>(gait.genome.size()) != objective::kGaitDimension)
        throw InputError(where + ": genome file '" + path.string() + "' has " +
                         std::to_string(gait.genome.size()) + " values: expected 65");
      for (double v : gait.genome) {
        if (!(v >= 0 && v <= 1))
          throw InputError(where + ": genome file '" + path.string() +
                           "' holds a value outside [0, 1]");
      }
    }
    if (!labels.insert(gait.label).second)
      throw InputError(where + ": gait '" + gait.label + "' is listed twice");
    gait.quantities = ParseQuantities(g, kGaitQuantities, where, {"gait", "note"});
    if (gait.quantities.empty())
      throw InputError(where +
                       " measures nothing: expected distance_m, sway_m, min_height_m, "
                       "distance_ratio or sway_ratio");
    t.gaits.push_back(std::move(gait));
  }
  if (t.gaits.empty()) throw InputError(what + ": \"gaits\" is empty: expected at least one gait");
  // A ratio is to the manual gait: it needs the manual gait among the targets, and another gait.
  for (size_t i = 0; i < t.gaits.size(); ++i) {
    for (const auto& q : t.gaits[i].quantities) {
      if (q.name != "distance_ratio" && q.name != "sway_ratio") continue;
      const std::string where = what + ": gaits[" + std::to_string(i) + "]." + q.name;
      if (t.gaits[i].label == "manual")
        throw InputError(where + ": the manual gait's ratio to itself is 1: expected another gait");
      if (!labels.count("manual"))
        throw InputError(where + " is relative to the manual gait: expected a gait \"manual\" too");
    }
  }
  if (j.contains("robot")) {
    if (!j["robot"].is_object()) throw InputError(what + ": \"robot\" must be an object");
    t.robot = ParseQuantities(j["robot"], kRobotQuantities, what + ": robot", {"note"});
  }
  if (j.contains("step_check")) t.step_check = ParseStepCheck(j["step_check"], what);
  return t;
}

Targets ReadTargets(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("targets", "", "", "targets '" + path + "' cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("targets", "", "", "targets '" + path + "' is not valid JSON: " + e.what());
  }
  return ParseTargets(j, "targets file " + path, fs::path(path).parent_path().string());
}

FitParameter ParseFitParameter(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, ':')) parts.push_back(part);
  if (parts.size() < 3 || parts.size() > 4 || (parts.size() == 4 && parts[3] != "log")) {
    throw InputError("fit", "", "",
                     "fit '" + text + "' is malformed: expected KEY:lo:hi or KEY:lo:hi:log");
  }
  FitParameter p;
  p.key = parts[0];
  objective::GaitSettings scratch;
  const bool known = std::any_of(objective::SettingKeys().begin(), objective::SettingKeys().end(),
                                 [&](const objective::SettingKey& k) { return k.key == p.key; });
  if (!known)
    throw InputError(std::string("fit: ") + objective::ApplySetting(scratch, p.key, "0.5")->what());
  if (!IsRealSimKey(p.key)) {
    throw InputError("fit", "", "",
                     "fit '" + text + "': '" + p.key +
                         "' cannot be fitted: expected a real-valued sim.* setting");
  }
  const auto lo = objective::ParseReal(parts[1]), hi = objective::ParseReal(parts[2]);
  if (!lo || !hi) {
    throw InputError("fit", "", "",
                     "fit '" + text + "': range ends must be finite numbers, got '" + parts[1] +
                         "' and '" + parts[2] + "'");
  }
  p.lo = *lo;
  p.hi = *hi;
  p.log = parts.size() == 4;
  if (!(p.lo < p.hi)) {
    throw InputError("fit", "", "",
                     "fit '" + text + "': the range " + parts[1] + ".." + parts[2] +
                         " is empty: expected lo < hi");
  }
  if (p.log && !(p.lo > 0)) {
    throw InputError("fit", "", "",
                     "fit '" + text + "': a log range needs lo > 0, got " + parts[1]);
  }
  return p;
}

CalibrationSettings SplitCalibrationSettings(const objective::Settings& settings) {
  CalibrationSettings split;
  for (const auto& [k, v] : settings) {
    if (k.rfind("sim.", 0) == 0 || k.rfind("objective.", 0) == 0) {
      split.fixed.emplace_back(k, v);
    } else {
      split.optimizer_settings.emplace_back(k, v);
    }
  }
  return split;
}

}  // namespace gaitopt::experiments
