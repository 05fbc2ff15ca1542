#include "sim/walk.hpp"

#include <algorithm>
#include <cmath>

#include "sim/ode_runtime.hpp"
#include "sim/world.hpp"

namespace gaitopt::sim {
namespace {

// With the legs laid out as in sim/model.cpp and the roll axes pointing outward, the manual gait
// of Table 1 walks toward +x (toward leg 2), so the walking axis is +x and distance is measured
// along it (kForwardSign = +1).
constexpr double kForwardSign = 1.0;

}  // namespace

WalkResult SimulateWalk(const RobotSpec& spec, const SimSettings& settings, const Gait& gait,
                        const WalkRecording& recording) {
  return SimulateWalk(BuildRobotModel(spec, settings), gait, recording);
}

WalkResult SimulateWalk(const RobotModel& model, const Gait& gait, const WalkRecording& recording) {
  EnsureOdeReadyForThisThread();
  ResetOdeRandomStream(0);  // QuickStep's constraint shuffling starts the same every walk
  const SimSettings& settings = model.settings;
  World robot(model);
  WalkResult result;
  const int per_step = model.steps_per_gait_step;
  const int total_steps = kSteps * settings.cycles;
  const int per_control = model.steps_per_control;
  const double cos_flip = std::cos(settings.flip_tilt);
  long physics_step = 0;
  double min_up_z = 1.0;
  result.min_height_m = 1e300;

  auto record = [&](int step, const std::array<double, kJoints>& targets, bool force) {
    if (!recording.samples || (!force && physics_step % recording.every != 0)) return;
    TrajectorySample s;
    s.time_s = static_cast<double>(physics_step) * settings.dt;
    s.step = step;
    for (int b = 0; b < kBodies; ++b) s.bodies.push_back(robot.PartPose(b));
    s.target = targets;
    for (int j = 0; j < kJoints; ++j) s.angle[j] = robot.JointAngle(j);
    s.foot_contact = robot.FootContact();
    recording.samples->push_back(std::move(s));
  };

  // Advances one physics step; false (with result.failure set) when the walk must stop.
  auto advance = [&](const std::array<double, kJoints>& targets, int step) {
    const bool update_servos = physics_step % per_control == 0;
    if (!robot.Step(targets, gait.ks, gait.kd, update_servos)) {
      result.failure = Failure::kSolverError;
      result.failure_reason = "ODE stepper failed at t = " +
                              std::to_string(static_cast<double>(physics_step) * settings.dt) +
                              " s";
      return false;
    }
    ++physics_step;
    const Failure f = robot.Check(&result.failure_reason);
    if (f != Failure::kNone) {
      result.failure = f;
      result.failure_reason +=
          " at t = " + std::to_string(static_cast<double>(physics_step) * settings.dt) + " s";
      return false;
    }
    record(step, targets, false);
    return true;
  };

  // Settle in the pose of step 16 (all zeros for every encoded gait).
  record(-1, gait.angles[kSteps - 1], true);
  for (int i = 0; i < model.settle_steps; ++i) {
    if (!advance(gait.angles[kSteps - 1], -1)) return result;
  }
  result.start_position = robot.TorsoPosition();

  for (int step = 0; step < total_steps; ++step) {
    const auto& targets = gait.angles[step % kSteps];
    StepMeasure m;
    double y_min = 1e300, y_max = -1e300;
    m.min_height_m = 1e300;
    for (int i = 0; i < per_step; ++i) {
      if (!advance(targets, step)) return result;
      const std::array<double, 3> p = robot.TorsoPosition();
      y_min = std::min(y_min, p[1]);
      y_max = std::max(y_max, p[1]);
      m.min_height_m = std::min(m.min_height_m, p[2]);
      min_up_z = std::min(min_up_z, static_cast<double>(robot.TorsoRotation()[10]));
      const auto& contact = robot.FootContact();
      for (int l = 0; l < kLegs; ++l) m.foot_contact_steps[l] += contact[l] ? 1 : 0;
    }
    m.lateral_range_m = y_max - y_min;
    result.sway_m += m.lateral_range_m;
    result.min_height_m = std::min(result.min_height_m, m.min_height_m);
    result.steps.push_back(m);
  }
  result.end_position = robot.TorsoPosition();
  if (recording.samples && physics_step % recording.every != 0) {
    record(total_steps - 1, gait.angles[(total_steps - 1) % kSteps], true);
  }
  result.distance_m = kForwardSign * (result.end_position[0] - result.start_position[0]);
  result.max_tilt_rad = std::acos(std::clamp(min_up_z, -1.0, 1.0));
  result.flipped = min_up_z < cos_flip;
  return result;
}

}  // namespace gaitopt::sim
