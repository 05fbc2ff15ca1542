// Every setting of the gait objective (robot, simulation, encoding, fitness) and their keys.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "objective/fields.hpp"
#include "objective/gait_encoding.hpp"
#include "objective/input_error.hpp"
#include "sim/instance.hpp"
#include "sim/spec.hpp"

namespace gaitopt::objective {

// Eqs. (2)-(4) of the paper, the height constraint, and the penalty rule.
struct FitnessSettings {
  // Weight of the distance fitness f_d in eq. (2); the sway fitness gets 1 - weight. [0, 1].
  double distance_weight = 0.7;
  // k_du, k_dl of eq. (3): upper and lower distance scales (multiples of d_m).
  double k_du = 4.0, k_dl = 1.0;
  // k_su, k_sl of eq. (4): upper and lower sway scales (multiples of s_m).
  double k_su = 2.0, k_sl = 0.5;
  // Lowest allowed body-centre height during the walk, m (the paper's 15 cm), [0, 1].
  double min_height = 0.15;
  // Shortest allowed distance walked, m (the distance floor), [0, 10]; 0: off (the default, the
  // paper's problem). Standing still scores exactly 1/6 under eqs. (2)-(4) (f_d = -1/3,
  // f_s = 4/3) and is feasible on every robot, so a robust objective can reward it; a floor
  // above 0 makes a gait that walks less than min_distance infeasible (a second constraint).
  double min_distance = 0.0;
  bool DistanceFloor() const { return min_distance > 0; }
  // Penalty rule for optimizers without constraint handling: penalized = f - penalty_weight *
  // violation, violation in m (flip adds 1 m). Per metre, >= 0.
  double penalty_weight = 100.0;
  // Penalized value of a failed simulation (no fitness exists), finite.
  double failure_value = -100.0;
};

// How a robust objective folds the fitness (and the constraint) over its robot instances.
enum class RobustMode {
  // No robust objective: one robot (objective.instance).
  kNone,
  // The mean over the instances.
  kMean,
  // Conditional value at risk: the mean of the worst ceil(alpha * K) instances.
  kCvar,
  // The worst instance.
  kWorst,
};

// Which robot (or robots) the gait is evaluated on: robot instances (docs: instances.md).
struct SuiteSettings {
  // Robot instance, [0, 2^31 - 1]: 0 the nominal robot, K >= 1 the robot sim::DrawInstance(K)
  // draws. Must be 0 with a robust mode.
  long long instance = 0;
  // Robust objective over instances 1..instances (kNone: off).
  RobustMode robust = RobustMode::kNone;
  // Share of the worst instances that CVaR averages, (0, 1] (robust = cvar only).
  double cvar_alpha = 1.0;
  // Number of instances K of a robust objective, [1, 10000].
  int instances = 8;
  // The instance distribution.
  sim::InstanceRanges ranges;

  // True when the settings differ from the nominal single robot (the keys are then recorded).
  bool Active() const { return instance != 0 || robust != RobustMode::kNone; }
};

// "none", "mean", "cvar:ALPHA" or "worst".
std::string RobustModeText(const SuiteSettings& suite);

// Everything an evaluation of the gait objective depends on.
struct GaitSettings {
  sim::RobotSpec robot;
  sim::SimSettings sim;
  EncodingSettings encoding;
  FitnessSettings fitness;
  SuiteSettings suite;

  // The first problem, or nullopt when valid: every key's range (SettingKeys(); the error's
  // field() names the key), then the relations between fields (ks_min < ks_max, k_du > k_dl,
  // control_period a multiple of dt, a robust mode with instance 0, ...).
  std::optional<InputError> Validate() const;
};

// One settable key ("sim.friction", "objective.angle_range", ...): a field of GaitSettings
// declared as the optimizers' options are (objective/fields.hpp). Its range is part of the
// declaration (the sim ranges come from sim::RobotSpecRanges() and its siblings), and text is
// parsed and range-checked once, when the key is set.
struct SettingKey : Field<GaitSettings> {
  // Unit of the value ("" for none).
  std::string unit;
  // Whether the value is a real number (a key a calibration can fit).
  bool real = false;
  // Whether the key is part of the records of these settings (null: always). The suite's keys
  // are recorded only when the suite is active, so records without them stay as they were.
  std::function<bool(const GaitSettings&)> recorded;
};

// All keys, in a stable order.
const std::vector<SettingKey>& SettingKeys();
// The recorded keys (SettingKey::recorded) with their values as text, in SettingKeys() order:
// what run.json and manifest.json record and what rebuilds the settings.
std::vector<std::pair<std::string, std::string>> RecordedSettings(const GaitSettings& settings);
// Applies KEY=VALUE: the error (its field() the key) for an unknown key or a value that is
// malformed or out of the key's range, nullopt when applied. Relations between keys are checked
// by GaitSettings::Validate().
std::optional<InputError> ApplySetting(GaitSettings& settings, const std::string& key,
                                       const std::string& value);

}  // namespace gaitopt::objective
