// The robot model: everything about the simulated tripod that does not change during a walk
// (MuJoCo's mjModel). Built once per (RobotSpec, SimSettings) and shared read-only by every
// rollout and thread; a rollout owns only its world state (sim/world.hpp, MuJoCo's mjData).
#pragma once

#include <array>
#include <vector>

#include "sim/spec.hpp"

namespace gaitopt::sim {

// Number of rigid parts of the robot (and of ODE bodies in the jointed model), of ODE joints in
// the jointed model, and the part names in order.
inline constexpr int kBodies = 16;
inline constexpr int kOdeJoints = 15;
const std::array<const char*, kBodies>& BodyNames();

// A 3x3 rotation in ODE's dMatrix3 layout (3 rows of 4, the 4th column unused).
using Rotation = std::array<double, 12>;

// One ODE body in the zero pose. The mass fields are ODE's dMass, copied bit for bit.
struct BodyModel {
  // Total mass, kg.
  double mass = 0;
  // Centre of mass in the body frame (zero: at the body origin), m; the 4th entry is unused.
  std::array<double, 4> com{};
  // Inertia tensor about the centre of mass, kg*m^2, dMatrix3 layout.
  Rotation inertia{};
  // Position of the body origin (its centre of mass) and rotation, world frame.
  std::array<double, 3> position{};
  Rotation rotation{};
  // The first part the body carries (BodyNames() index): the body's name.
  int first_part = 0;
};

// Shape of a collision geom.
enum class Shape { kBox, kCylinder, kSphere };

// One collision geom, riding on a body.
struct GeomModel {
  Shape shape = Shape::kSphere;
  // Box: sides (radial, tangential, vertical); cylinder: radius, length; sphere: radius. m.
  std::array<double, 3> size{};
  // Index into RobotModel::bodies, and the part (BodyNames() index) whose shape this is.
  int body = 0;
  int part = 0;
  // False when the geom sits at its body's origin; otherwise its offset and rotation in the
  // body's frame.
  bool has_offset = false;
  std::array<double, 3> offset{};
  Rotation rotation{};
  // Radius of a sphere about the geom's centre that holds the whole geom, m: a geom whose centre
  // is higher than this above the ground cannot touch it.
  double reach = 0;
  // Leg index for a foot, -1 otherwise.
  int foot_of_leg = -1;
};

// Where one of the 16 parts sits on its ODE body: offset of the part's origin and its rotation,
// both in the body's frame; identity for a part that is a body of its own.
struct PartPlacement {
  int body = 0;
  std::array<double, 3> offset{};
  Rotation rotation{};
  bool identity = true;
};

// A joint between two bodies (indices into RobotModel::bodies), in the zero pose.
struct JointModel {
  // A fixed joint glues the two bodies as they stand; a hinge is a servo.
  bool hinge = false;
  int parent = 0, child = 0;
  // Hinge anchor and axis, world frame (unused for a fixed joint).
  std::array<double, 3> anchor{}, axis{};
};

// The const description every rollout of one (spec, settings) starts from. The order of bodies,
// geoms and joints is the order in which a world creates them (it fixes ODE's iteration order).
struct RobotModel {
  RobotSpec spec;
  SimSettings settings;
  std::vector<BodyModel> bodies;
  // In collision order: per body, its parts in the order they were merged.
  std::vector<GeomModel> geoms;
  // In creation order; the hinges among them are joints 0..kJoints-1 in order (leg * 3 + k).
  std::vector<JointModel> joints;
  std::array<PartPlacement, kBodies> parts{};
  // Contact ERP and CFM equivalent to the spec's spring and damper at settings.dt.
  double contact_erp = 0, contact_cfm = 0;
  // Per-update gain of the joint-velocity low-pass filter,
  // 1 - exp(-control_period / velocity_filter_time_constant) (1 without a filter).
  double filter_gain = 1.0;
  // Servo updates of command delay (spec.servo_delay_s / settings.control_period, rounded).
  int delay_updates = 0;
  // True when a servo has a zero offset (spec.joint_zero_offset not all zero).
  bool has_joint_offsets = false;
  // Physics steps per gait step, settling steps and physics steps per servo update.
  int steps_per_gait_step = 1, settle_steps = 0, steps_per_control = 1;
};

// Builds the model of `spec` under `settings` (fused or jointed, contact constants at dt).
// Preconditions: spec.Validate() and settings.Validate() returned nullopt.
RobotModel BuildRobotModel(const RobotSpec& spec, const SimSettings& settings);

}  // namespace gaitopt::sim
