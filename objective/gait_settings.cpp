#include "objective/gait_settings.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "objective/parse.hpp"

namespace gaitopt::objective {

std::optional<std::string> FitnessSettings::Validate() const {
  std::ostringstream out;
  if (!(distance_weight >= 0 && distance_weight <= 1)) {
    out << "objective.distance_weight = " << distance_weight << " is out of range: expected [0, 1]";
  } else if (!(std::isfinite(k_du) && std::isfinite(k_dl) && k_du > k_dl)) {
    out << "objective.k_du = " << k_du << ", objective.k_dl = " << k_dl
        << " are invalid: expected finite k_du > k_dl";
  } else if (!(std::isfinite(k_su) && std::isfinite(k_sl) && k_su > k_sl)) {
    out << "objective.k_su = " << k_su << ", objective.k_sl = " << k_sl
        << " are invalid: expected finite k_su > k_sl";
  } else if (!(min_height >= 0 && min_height <= 1)) {
    out << "objective.min_height = " << min_height << " m is out of range: expected [0, 1]";
  } else if (!(std::isfinite(penalty_weight) && penalty_weight >= 0)) {
    out << "objective.penalty_weight = " << penalty_weight << " is out of range: expected >= 0";
  } else if (!std::isfinite(failure_value)) {
    out << "objective.failure_value = " << failure_value << " is invalid: expected a finite number";
  } else {
    return std::nullopt;
  }
  return out.str();
}

std::optional<std::string> SuiteSettings::Validate() const {
  std::ostringstream out;
  if (instance < 0 || instance > std::numeric_limits<int>::max()) {
    out << "objective.instance = " << instance << " is out of range: expected an integer in [0, "
        << std::numeric_limits<int>::max() << "]";
  } else if (!(cvar_alpha > 0 && cvar_alpha <= 1)) {
    out << "objective.robust = cvar:" << cvar_alpha
        << ": alpha is out of range: expected cvar:ALPHA with ALPHA in (0, 1]";
  } else if (instances < 1 || instances > 10000) {
    out << "objective.instances = " << instances
        << " is out of range: expected an integer in [1, 10000]";
  } else if (instance != 0 && robust != RobustMode::kNone) {
    out << "objective.instance = " << instance
        << " with objective.robust = " << RobustModeText(*this)
        << " is contradictory: a robust objective runs over instances 1..objective.instances; "
           "expected objective.instance = 0";
  } else if (auto p = ranges.Validate()) {
    out << "objective.instance_" << *p << " (a wider range gives a non-physical robot)";
  } else {
    return std::nullopt;
  }
  return out.str();
}

std::string RobustModeText(const SuiteSettings& suite) {
  switch (suite.robust) {
    case RobustMode::kNone:
      return "none";
    case RobustMode::kMean:
      return "mean";
    case RobustMode::kCvar:
      return "cvar:" + FormatNumber(suite.cvar_alpha);
    case RobustMode::kWorst:
      return "worst";
  }
  return "none";
}

std::optional<std::string> GaitSettings::Validate() const {
  if (auto p = robot.Validate()) return "sim." + *p;
  if (auto p = sim.Validate()) return "sim." + *p;
  if (auto p = encoding.Validate()) return "objective." + *p;
  if (auto p = fitness.Validate()) return p;
  return suite.Validate();
}

namespace {

// A key bound to a double member reached by `access`.
SettingKey Real(std::string key, std::string unit, std::string description,
                std::function<double&(GaitSettings&)> access) {
  SettingKey k;
  k.key = key;
  k.unit = std::move(unit);
  k.description = std::move(description);
  k.get = [access](const GaitSettings& s) {
    return FormatNumber(access(const_cast<GaitSettings&>(s)));
  };
  k.set = [access, key](GaitSettings& s, const std::string& text) -> std::optional<std::string> {
    const auto v = ParseReal(text);
    if (!v) return key + " = '" + text + "' is not a number: expected a finite real number";
    access(s) = *v;
    return std::nullopt;
  };
  return k;
}

// A key bound to an int member.
SettingKey Integer(std::string key, std::string unit, std::string description,
                   std::function<int&(GaitSettings&)> access) {
  SettingKey k;
  k.key = key;
  k.unit = std::move(unit);
  k.description = std::move(description);
  k.get = [access](const GaitSettings& s) {
    return std::to_string(access(const_cast<GaitSettings&>(s)));
  };
  k.set = [access, key](GaitSettings& s, const std::string& text) -> std::optional<std::string> {
    const auto v = ParseInteger(text);
    if (!v) return key + " = '" + text + "' is not an integer: expected a whole number";
    constexpr long long kMin = std::numeric_limits<int>::min();
    constexpr long long kMax = std::numeric_limits<int>::max();
    if (*v < kMin || *v > kMax) {
      return key + " = " + text + " is out of range: expected an integer in [" +
             std::to_string(kMin) + ", " + std::to_string(kMax) + "]";
    }
    access(s) = static_cast<int>(*v);
    return std::nullopt;
  };
  return k;
}

std::vector<SettingKey> BuildKeys() {
  std::vector<SettingKey> keys;
#define GAITOPT_REAL(prefix, group, field, unit, text) \
  keys.push_back(                                      \
      Real(prefix #field, unit, text, [](GaitSettings& s) -> double& { return s.group.field; }))
  GAITOPT_REAL("sim.", robot, body_circumradius, "m", "body centre to leg attachment");
  GAITOPT_REAL("sim.", robot, body_thickness, "m", "body plate thickness");
  GAITOPT_REAL("sim.", robot, body_mass, "kg", "body plate mass");
  GAITOPT_REAL("sim.", robot, mount_height, "m", "yaw-servo mount height");
  GAITOPT_REAL("sim.", robot, mount_mass, "kg", "yaw-servo mount mass");
  GAITOPT_REAL("sim.", robot, link1_length, "m", "yaw link length");
  GAITOPT_REAL("sim.", robot, link1_mass, "kg", "yaw link mass");
  GAITOPT_REAL("sim.", robot, link2_length, "m", "thigh length");
  GAITOPT_REAL("sim.", robot, link2_mass, "kg", "thigh mass");
  GAITOPT_REAL("sim.", robot, link3_length, "m", "shin length");
  GAITOPT_REAL("sim.", robot, link3_mass, "kg", "shin mass");
  GAITOPT_REAL("sim.", robot, knee_axis_sign, "", "knee axis sense relative to joint 2 (+1 or -1)");
  GAITOPT_REAL("sim.", robot, foot_radius, "m", "spherical foot radius");
  GAITOPT_REAL("sim.", robot, foot_mass, "kg", "foot mass");
  GAITOPT_REAL("sim.", robot, servo_max_torque, "N*m", "servo stall torque (motor FMax)");
  GAITOPT_REAL("sim.", robot, servo_max_speed, "rad/s", "servo no-load speed (velocity clamp)");
  GAITOPT_REAL("sim.", robot, velocity_filter_time_constant, "s",
               "low-pass on the velocity of eq. (1)'s D term");
  GAITOPT_REAL("sim.", robot, joint_limit, "rad", "hinge stops +-limit");
  GAITOPT_REAL("sim.", robot, friction, "", "Coulomb friction foot/ground");
  GAITOPT_REAL("sim.", robot, contact_slip, "m/(N*s)", "force-dependent contact slip");
  GAITOPT_REAL("sim.", robot, contact_stiffness, "N/m", "contact spring");
  GAITOPT_REAL("sim.", robot, contact_damping, "N*s/m", "contact damper");
  GAITOPT_REAL("sim.", robot, gravity, "m/s^2", "gravity");
  GAITOPT_REAL("sim.", sim, dt, "s", "physics time step");
  GAITOPT_REAL("sim.", sim, control_period, "s", "servo loop period (multiple of dt)");
  keys.push_back(Integer("sim.quickstep_iterations", "", "QuickStep iterations (solver=quickstep)",
                         [](GaitSettings& s) -> int& { return s.sim.quickstep_iterations; }));
  {
    SettingKey k;
    k.key = "sim.solver";
    k.description = "ODE stepper: exact (dWorldStep) or quickstep (dWorldQuickStep)";
    k.get = [](const GaitSettings& s) {
      return std::string(s.sim.solver == sim::Solver::kExact ? "exact" : "quickstep");
    };
    k.set = [](GaitSettings& s, const std::string& text) -> std::optional<std::string> {
      if (text == "exact") {
        s.sim.solver = sim::Solver::kExact;
      } else if (text == "quickstep") {
        s.sim.solver = sim::Solver::kQuickStep;
      } else {
        return "sim.solver = '" + text + "' is unknown: expected exact or quickstep";
      }
      return std::nullopt;
    };
    keys.push_back(k);
  }
  {
    SettingKey k;
    k.key = "sim.model";
    k.description = "rigid-body model: fused (10 bodies) or jointed (16 bodies, 6 fixed joints)";
    k.get = [](const GaitSettings& s) {
      return std::string(s.sim.model == sim::Model::kFused ? "fused" : "jointed");
    };
    k.set = [](GaitSettings& s, const std::string& text) -> std::optional<std::string> {
      if (text == "fused") {
        s.sim.model = sim::Model::kFused;
      } else if (text == "jointed") {
        s.sim.model = sim::Model::kJointed;
      } else {
        return "sim.model = '" + text + "' is unknown: expected fused or jointed";
      }
      return std::nullopt;
    };
    keys.push_back(k);
  }
  GAITOPT_REAL("sim.", sim, quickstep_sor, "", "QuickStep over-relaxation W (solver=quickstep)");
  GAITOPT_REAL("sim.", sim, step_time, "s", "duration of each gait step");
  GAITOPT_REAL("sim.", sim, settle_time, "s", "settling time in the zero pose");
  keys.push_back(Integer("sim.cycles", "", "gait cycles measured",
                         [](GaitSettings& s) -> int& { return s.sim.cycles; }));
  GAITOPT_REAL("sim.", sim, flip_tilt, "rad", "tilt counted as a flip");
  GAITOPT_REAL("objective.", encoding, ks_min, "1/s", "ks at x[0] = 0");
  GAITOPT_REAL("objective.", encoding, ks_max, "1/s", "ks at x[0] = 1");
  GAITOPT_REAL("objective.", encoding, kd_min, "", "kd at x[1] = 0");
  GAITOPT_REAL("objective.", encoding, kd_max, "", "kd at x[1] = 1");
  GAITOPT_REAL("objective.", encoding, angle_range, "rad", "largest angle adjustment");
  GAITOPT_REAL("objective.", fitness, distance_weight, "", "weight of f_d in eq. (2)");
  GAITOPT_REAL("objective.", fitness, k_du, "", "eq. (3) upper scale");
  GAITOPT_REAL("objective.", fitness, k_dl, "", "eq. (3) lower scale");
  GAITOPT_REAL("objective.", fitness, k_su, "", "eq. (4) upper scale");
  GAITOPT_REAL("objective.", fitness, k_sl, "", "eq. (4) lower scale");
  GAITOPT_REAL("objective.", fitness, min_height, "m", "lowest allowed body height");
  GAITOPT_REAL("objective.", fitness, penalty_weight, "1/m", "penalty per metre of violation");
  GAITOPT_REAL("objective.", fitness, failure_value, "", "penalized value of a failed simulation");
  // The suite's keys: recorded only when the suite is active.
  const auto suite_active = [](const GaitSettings& s) { return s.suite.Active(); };
  {
    SettingKey k;
    k.key = "objective.instance";
    k.description = "robot instance: 0 nominal, K >= 1 a drawn robot (README Robot instances)";
    k.get = [](const GaitSettings& s) { return std::to_string(s.suite.instance); };
    k.set = [](GaitSettings& s, const std::string& text) -> std::optional<std::string> {
      const auto v = ParseInteger(text);
      if (!v) return "objective.instance = '" + text + "' is not an integer: expected 0, 1, 2, ...";
      s.suite.instance = *v;
      return std::nullopt;
    };
    k.recorded = suite_active;
    keys.push_back(k);
  }
  {
    SettingKey k;
    k.key = "objective.robust";
    k.description = "robust objective over instances 1..K: none, mean, cvar:ALPHA or worst";
    k.get = [](const GaitSettings& s) { return RobustModeText(s.suite); };
    k.set = [](GaitSettings& s, const std::string& text) -> std::optional<std::string> {
      s.suite.cvar_alpha = 1.0;
      if (text == "none") {
        s.suite.robust = RobustMode::kNone;
      } else if (text == "mean") {
        s.suite.robust = RobustMode::kMean;
      } else if (text == "worst") {
        s.suite.robust = RobustMode::kWorst;
      } else if (text.rfind("cvar:", 0) == 0) {
        const auto alpha = ParseReal(text.substr(5));
        if (!alpha) {
          return "objective.robust = '" + text +
                 "': alpha is not a number: expected cvar:ALPHA with ALPHA in (0, 1]";
        }
        s.suite.robust = RobustMode::kCvar;
        s.suite.cvar_alpha = *alpha;
      } else {
        return "objective.robust = '" + text +
               "' is unknown: expected none, mean, cvar:ALPHA (0 < ALPHA <= 1) or worst";
      }
      return std::nullopt;
    };
    k.recorded = suite_active;
    keys.push_back(k);
  }
  keys.push_back(Integer("objective.instances", "", "robot instances K of a robust objective",
                         [](GaitSettings& s) -> int& { return s.suite.instances; }));
  keys.back().recorded = suite_active;
#define GAITOPT_RANGE(field, unit, text)                                                 \
  keys.push_back(Real("objective.instance_" #field, unit, text,                          \
                      [](GaitSettings& s) -> double& { return s.suite.ranges.field; })); \
  keys.back().recorded = suite_active
  GAITOPT_RANGE(friction_spread, "", "instances: relative spread of the ground friction");
  GAITOPT_RANGE(slip_spread, "", "instances: relative spread of the contact slip");
  GAITOPT_RANGE(mass_spread, "", "instances: relative spread of each part mass");
  GAITOPT_RANGE(servo_spread, "", "instances: relative spread of servo torque and speed");
  GAITOPT_RANGE(filter_spread, "", "instances: relative spread of the servo velocity filter");
  GAITOPT_RANGE(max_slope, "rad", "instances: largest ground slope");
  GAITOPT_RANGE(max_joint_offset, "rad", "instances: largest servo zero offset");
#undef GAITOPT_RANGE
#undef GAITOPT_REAL
  return keys;
}

}  // namespace

const std::vector<SettingKey>& SettingKeys() {
  static const std::vector<SettingKey> keys = BuildKeys();
  return keys;
}

std::vector<std::pair<std::string, std::string>> RecordedSettings(const GaitSettings& settings) {
  std::vector<std::pair<std::string, std::string>> text;
  for (const auto& k : SettingKeys())
    if (!k.recorded || k.recorded(settings)) text.emplace_back(k.key, k.get(settings));
  return text;
}

std::optional<std::string> ApplySetting(GaitSettings& settings, const std::string& key,
                                        const std::string& value) {
  for (const auto& k : SettingKeys()) {
    if (k.key == key) return k.set(settings, value);
  }
  std::string known;
  for (const auto& k : SettingKeys()) known += (known.empty() ? "" : ", ") + k.key;
  std::vector<std::string> keys;
  for (const auto& k : SettingKeys()) keys.push_back(k.key);
  return "unknown setting '" + key + "'" + DidYouMean(key, keys) + ": expected one of " + known;
}

}  // namespace gaitopt::objective
