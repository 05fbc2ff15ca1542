// Gait playback on the simulated tripod and the measurements of one walk.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sim/failure.hpp"
#include "sim/model.hpp"
#include "sim/spec.hpp"

namespace gaitopt::sim {

// Measurements of one gait step.
struct StepMeasure {
  // max - min of the body centre's lateral (y) position during the step, m.
  double lateral_range_m = 0;
  // Lowest body-centre height during the step, m.
  double min_height_m = 0;
  // Physics steps in which each foot touched the ground during the step.
  std::array<int, kLegs> foot_contact_steps{};
};

// The measured walk.
struct WalkResult {
  // Forward displacement of the body centre along the walking axis (+x) over the cycles, m.
  double distance_m = 0;
  // Accumulated side sway: sum over the steps of their lateral range, m.
  double sway_m = 0;
  // Lowest body-centre height during the measured cycles, m.
  double min_height_m = 0;
  // Largest tilt of the body's up axis from vertical during the measured cycles, rad.
  double max_tilt_rad = 0;
  // True when the tilt exceeded SimSettings::flip_tilt.
  bool flipped = false;
  // Body-centre position after settling and at the end, m.
  std::array<double, 3> start_position{};
  std::array<double, 3> end_position{};
  // Failure status; the measurements above are meaningless unless failure == kNone.
  Failure failure = Failure::kNone;
  // Human-readable detail of the failure (time, body), empty when none.
  std::string failure_reason;
  // Per gait step (16 x cycles).
  std::vector<StepMeasure> steps;
};

// One recorded sample of the whole robot, for replay.
struct TrajectorySample {
  double time_s = 0;
  // Gait step index (0-based, counting through cycles) or -1 while settling.
  int step = -1;
  // Per body (kBodies): position (m) and quaternion (w, x, y, z).
  std::vector<std::array<double, 7>> bodies;
  // Per joint: target and measured angle, rad.
  std::array<double, kJoints> target{};
  std::array<double, kJoints> angle{};
  // Per foot: touching the ground.
  std::array<bool, kLegs> foot_contact{};
};

// Options for SimulateWalk beyond the physics.
struct WalkRecording {
  // When non-null, one sample per `every` physics steps (and the last) is appended here.
  std::vector<TrajectorySample>* samples = nullptr;
  // Sampling period in physics steps, >= 1.
  int every = 10;
};

// Simulates settling in the zero pose, then `model.settings.cycles` cycles of the gait, and
// measures the walk. A pure function of its arguments: builds a fresh world from the model (which
// it only reads, so one model serves any number of threads at once), reseeds the solver's random
// stream, and never throws on a physical failure (reported in the result). Thread-safe.
WalkResult SimulateWalk(const RobotModel& model, const Gait& gait,
                        const WalkRecording& recording = {});

// The same walk with a model built for this call: BuildRobotModel(spec, settings). Bit-identical
// to the overload above. Preconditions: spec.Validate() and settings.Validate() returned nullopt.
WalkResult SimulateWalk(const RobotSpec& spec, const SimSettings& settings, const Gait& gait,
                        const WalkRecording& recording = {});

}  // namespace gaitopt::sim
