#include "sim/spec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gaitopt::sim {
namespace {

// Checks lo < value <= hi (or lo <= value when lo_inclusive) and describes a violation.
std::optional<std::string> Check(const char* name, double value, double lo, double hi,
                                 bool lo_inclusive, const char* unit) {
  const bool ok = std::isfinite(value) && (lo_inclusive ? value >= lo : value > lo) && value <= hi;
  if (ok) return std::nullopt;
  std::ostringstream out;
  out << name << " = " << value << " is out of range: expected " << (lo_inclusive ? "[" : "(") << lo
      << ", " << hi << "]" << (unit[0] ? " " : "") << unit;
  return out.str();
}

// duration / dt rounded to the nearest whole number of steps, saturated to [0, INT_MAX] (0 for
// NaN): lround of a ratio beyond the range of long is undefined, and a narrowing cast of one
// beyond int wraps.
int StepCount(double duration, double dt) {
  const double steps = std::round(duration / dt);
  if (!(steps > 0)) return 0;
  if (steps >= static_cast<double>(std::numeric_limits<int>::max())) {
    return std::numeric_limits<int>::max();
  }
  return static_cast<int>(steps);
}

}  // namespace

std::optional<std::string> RobotSpec::Validate() const {
  constexpr double kInf = 1e300;
  const struct {
    const char* name;
    double value, lo, hi;
    bool lo_inclusive;
    const char* unit;
  } checks[] = {
      {"body_circumradius", body_circumradius, 0.02, 0.5, false, "m"},
      {"body_thickness", body_thickness, 0.0, 0.1, false, "m"},
      {"body_mass", body_mass, 0.0, kInf, false, "kg"},
      {"mount_height", mount_height, 0.0, 0.2, false, "m"},
      {"mount_mass", mount_mass, 0.0, kInf, false, "kg"},
      {"link1_length", link1_length, 0.0, 0.2, false, "m"},
      {"link1_mass", link1_mass, 0.0, kInf, false, "kg"},
      {"link2_length", link2_length, 0.0, 0.3, false, "m"},
      {"link2_mass", link2_mass, 0.0, kInf, false, "kg"},
      {"link3_length", link3_length, 0.0, 0.3, false, "m"},
      {"link3_mass", link3_mass, 0.0, kInf, false, "kg"},
      {"knee_axis_sign", knee_axis_sign, -1.0, 1.0, true, ""},
      {"foot_radius", foot_radius, 0.0, 0.05, false, "m"},
      {"foot_mass", foot_mass, 0.0, kInf, false, "kg"},
      {"servo_max_torque", servo_max_torque, 0.0, kInf, false, "N*m"},
      {"servo_max_speed", servo_max_speed, 0.0, kInf, false, "rad/s"},
      {"velocity_filter_time_constant", velocity_filter_time_constant, 0.0, 1.0, true, "s"},
      {"joint_limit", joint_limit, 0.0, M_PI, false, "rad"},
      {"friction", friction, 0.0, kInf, true, ""},
      {"contact_slip", contact_slip, 0.0, kInf, true, "m/(N*s)"},
      {"contact_stiffness", contact_stiffness, 0.0, kInf, false, "N/m"},
      {"contact_damping", contact_damping, 0.0, kInf, true, "N*s/m"},
      {"gravity", gravity, 0.0, kInf, false, "m/s^2"},
      {"ground_slope", ground_slope, 0.0, M_PI / 6, true, "rad"},
      {"ground_slope_direction", ground_slope_direction, -kInf, kInf, true, "rad"},
  };
  for (const auto& c : checks) {
    if (auto problem = Check(c.name, c.value, c.lo, c.hi, c.lo_inclusive, c.unit)) return problem;
  }
  for (int j = 0; j < kJoints; ++j) {
    const std::string name = "joint_zero_offset[" + std::to_string(j) + "]";
    if (auto problem = Check(name.c_str(), joint_zero_offset[j], -0.2, 0.2, true, "rad"))
      return problem;
  }
  if (knee_axis_sign != 1.0 && knee_axis_sign != -1.0) {
    return "knee_axis_sign = " + std::to_string(knee_axis_sign) + " is invalid: expected 1 or -1";
  }
  return std::nullopt;
}

double RobotSpec::TotalMass() const {
  return body_mass + kLegs * (mount_mass + link1_mass + link2_mass + link3_mass + foot_mass);
}

double RobotSpec::StandingHeight() const {
  return body_thickness / 2 + mount_height + link1_length + link2_length + link3_length +
         foot_radius;
}

std::optional<std::string> SimSettings::Validate() const {
  if (auto p = Check("dt", dt, kMinDt, 0.02, true, "s")) return p;
  if (quickstep_iterations < 1 || quickstep_iterations > 1000) {
    return "quickstep_iterations = " + std::to_string(quickstep_iterations) +
           " is out of range: expected an integer in [1, 1000]";
  }
  if (!(quickstep_sor > 0 && quickstep_sor < 2)) {
    std::ostringstream out;
    out << "quickstep_sor = " << quickstep_sor << " is out of range: expected (0, 2)";
    return out.str();
  }
  if (auto p = Check("step_time", step_time, 0.0, 10.0, false, "s")) return p;
  if (auto p = Check("settle_time", settle_time, 0.0, 10.0, true, "s")) return p;
  if (cycles < 1 || cycles > 100) {
    return "cycles = " + std::to_string(cycles) +
           " is out of range: expected an integer in [1, 100]";
  }
  if (auto p = Check("flip_tilt", flip_tilt, 0.0, M_PI, false, "rad")) return p;
  if (auto p = Check("control_period", control_period, 0.0, 0.05, false, "s")) return p;
  {
    const double ratio = control_period / dt;
    if (ratio < 1 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio) {
      std::ostringstream out;
      out << "control_period = " << control_period << " s is not a whole multiple of dt = " << dt
          << " s: expected control_period = n * dt, n >= 1";
      return out.str();
    }
  }
  if (step_time < dt) {
    return "step_time = " + std::to_string(step_time) +
           " s is shorter than dt = " + std::to_string(dt) + " s: expected step_time >= dt";
  }
  return std::nullopt;
}

int SimSettings::PhysicsStepsPerGaitStep() const { return std::max(1, StepCount(step_time, dt)); }

int SimSettings::PhysicsStepsPerControl() const {
  return std::max(1, StepCount(control_period, dt));
}

int SimSettings::SettleSteps() const { return StepCount(settle_time, dt); }

}  // namespace gaitopt::sim
