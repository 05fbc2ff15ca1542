#include "sim/model.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>

namespace gaitopt::sim {
namespace {

// Leg 2 lies on the +x axis, legs 1 and 3 at -120 and +120 degrees: the mirror plane of the gait
// is x-z, the lateral axis y (see walk.cpp for the walking axis).
constexpr double kLegHeading[kLegs] = {-2.0943951023931957, 0.0, 2.0943951023931957};

// Part indices in BodyNames() order.
constexpr int kTorsoPart = 0;
constexpr int PartIndex(int leg, int k) { return 1 + leg * 5 + k; }  // k: mount, l1, l2, l3, foot

// One of the paper's 16 rigid parts as placed in the zero pose: its mass (centre of mass at the
// part's origin, in the part's frame), pose and collision shape.
struct PartDef {
  dMass mass;
  std::array<double, 3> pos{};
  // Rotation about the vertical axis, rad (every part is upright in the zero pose).
  double heading = 0;
  Shape shape = Shape::kSphere;
  std::array<double, 3> size{};
  double reach = 0;
  int foot_of_leg = -1;
};

Rotation AboutVertical(double angle) {
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 0, 1, angle);
  Rotation out;
  std::copy(r, r + 12, out.begin());
  return out;
}

// The 16 parts in the zero pose.
std::vector<PartDef> PartsInZeroPose(const RobotSpec& spec) {
  std::vector<PartDef> defs(kBodies);
  const double r = spec.body_circumradius;
  const double z_body = spec.StandingHeight();
  {
    // Torso: equilateral triangle plate (side a = r*sqrt(3)); polar moment m*a^2/12 about its
    // centroid. Collision shape: a cylinder of the triangle's inradius r/2.
    const double a = r * std::sqrt(3.0);
    const double m = spec.body_mass;
    const double t = spec.body_thickness;
    PartDef& torso = defs[kTorsoPart];
    dMassSetParameters(&torso.mass, m, 0, 0, 0, m * a * a / 24 + m * t * t / 12,
                       m * a * a / 24 + m * t * t / 12, m * a * a / 12, 0, 0, 0);
    torso.pos = {0, 0, z_body};
    torso.shape = Shape::kCylinder;
    torso.size = {r / 2, t, 0};
    torso.reach = std::hypot(r / 2, t / 2);
  }
  for (int leg = 0; leg < kLegs; ++leg) {
    const double h = kLegHeading[leg];
    const double vx = r * std::cos(h), vy = r * std::sin(h);
    double z = z_body - spec.body_thickness / 2;
    // Box part of the leg with its centre `len/2` below z, sides (radial, tangential, len).
    auto leg_box = [&](int k, double mass_kg, double side_r, double side_t, double len) {
      PartDef& part = defs[PartIndex(leg, k)];
      dMassSetBoxTotal(&part.mass, mass_kg, side_r, side_t, len);
      part.pos = {vx, vy, z - len / 2};
      part.heading = h;
      part.shape = Shape::kBox;
      part.size = {side_r, side_t, len};
      part.reach = std::sqrt(side_r * side_r + side_t * side_t + len * len) / 2;
      z -= len;
    };
    leg_box(0, spec.mount_mass, 0.03, 0.04, spec.mount_height);
    leg_box(1, spec.link1_mass, 0.03, 0.03, spec.link1_length);
    leg_box(2, spec.link2_mass, 0.025, 0.03, spec.link2_length);
    leg_box(3, spec.link3_mass, 0.02, 0.02, spec.link3_length);
    PartDef& foot = defs[PartIndex(leg, 4)];
    dMassSetSphereTotal(&foot.mass, spec.foot_mass, spec.foot_radius);
    foot.pos = {vx, vy, z};
    foot.heading = h;
    foot.shape = Shape::kSphere;
    foot.size = {spec.foot_radius, 0, 0};
    foot.reach = spec.foot_radius;
    foot.foot_of_leg = leg;
  }
  return defs;
}

// Appends one body carrying `parts` (indices into `defs`): merged mass (dMassAdd of the rotated,
// translated parts), centre of mass at the body origin, geoms placed with offsets. Returns its
// index.
int AddRigidBody(const std::vector<PartDef>& defs, const std::vector<int>& parts,
                 RobotModel& model) {
  // The body's frame: the first part's pose; the others are expressed in it.
  const PartDef& ref = defs[parts[0]];
  const double c = std::cos(ref.heading), s = std::sin(ref.heading);
  dMass total = ref.mass;
  if (parts.size() > 1) dMassSetZero(&total);
  std::vector<std::array<double, 3>> local(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    const PartDef& part = defs[parts[i]];
    // Position relative to the reference part, rotated into its frame (R_z(-heading)).
    const double dx = part.pos[0] - ref.pos[0], dy = part.pos[1] - ref.pos[1];
    local[i] = {c * dx + s * dy, -s * dx + c * dy, part.pos[2] - ref.pos[2]};
    if (parts.size() > 1) {
      dMass m = part.mass;
      dMatrix3 rel;
      dRFromAxisAndAngle(rel, 0, 0, 1, part.heading - ref.heading);
      dMassRotate(&m, rel);
      dMassTranslate(&m, local[i][0], local[i][1], local[i][2]);
      dMassAdd(&total, &m);
    }
  }
  // ODE needs the centre of mass at the body origin: move the body there.
  const std::array<double, 3> com = {total.c[0], total.c[1], total.c[2]};
  if (parts.size() > 1) dMassTranslate(&total, -com[0], -com[1], -com[2]);

  BodyModel body;
  body.mass = total.mass;
  std::copy(total.c, total.c + 4, body.com.begin());
  std::copy(total.I, total.I + 12, body.inertia.begin());
  body.position = {ref.pos[0] + c * com[0] - s * com[1], ref.pos[1] + s * com[0] + c * com[1],
                   ref.pos[2] + com[2]};
  body.rotation = AboutVertical(ref.heading);
  body.first_part = parts[0];
  const int body_index = static_cast<int>(model.bodies.size());
  model.bodies.push_back(body);

  for (size_t i = 0; i < parts.size(); ++i) {
    const PartDef& part = defs[parts[i]];
    PartPlacement& place = model.parts[parts[i]];
    place.body = body_index;
    place.identity = parts.size() == 1;
    place.offset = {local[i][0] - com[0], local[i][1] - com[1], local[i][2] - com[2]};
    place.rotation = AboutVertical(part.heading - ref.heading);
    GeomModel geom;
    geom.shape = part.shape;
    geom.size = part.size;
    geom.body = body_index;
    geom.part = parts[i];
    geom.has_offset = !place.identity;
    geom.offset = place.offset;
    geom.rotation = place.rotation;
    geom.reach = part.reach;
    geom.foot_of_leg = part.foot_of_leg;
    model.geoms.push_back(geom);
  }
  return body_index;
}

}  // namespace

const std::array<const char*, kBodies>& BodyNames() {
  static const std::array<const char*, kBodies> names = {
      "torso",      "leg1.mount", "leg1.link1", "leg1.link2", "leg1.link3", "leg1.foot",
      "leg2.mount", "leg2.link1", "leg2.link2", "leg2.link3", "leg2.foot",  "leg3.mount",
      "leg3.link1", "leg3.link2", "leg3.link3", "leg3.foot"};
  return names;
}

RobotModel BuildRobotModel(const RobotSpec& spec, const SimSettings& settings) {
  RobotModel model;
  model.spec = spec;
  model.settings = settings;
  // A spring k and damper c act like ERP = dt k / (dt k + c), CFM = 1 / (dt k + c) (ODE manual,
  // "How do I simulate springs"), so the contact stays the same physical spring at any dt.
  const double dtk = settings.dt * spec.contact_stiffness;
  model.contact_erp = dtk / (dtk + spec.contact_damping);
  model.contact_cfm = 1.0 / (dtk + spec.contact_damping);
  if (spec.velocity_filter_time_constant > 0) {
    model.filter_gain =
        1.0 - std::exp(-settings.control_period / spec.velocity_filter_time_constant);
  }
  for (double offset : spec.joint_zero_offset) model.has_joint_offsets |= offset != 0;
  model.delay_updates = static_cast<int>(std::lround(spec.servo_delay_s / settings.control_period));
  model.steps_per_gait_step = settings.PhysicsStepsPerGaitStep();
  model.settle_steps = settings.SettleSteps();
  model.steps_per_control = settings.PhysicsStepsPerControl();

  // Rigid bodies: the jointed model gives every part its own body and glues torso-mount and
  // shin-foot with fixed joints; the fused model makes each glued group one composite body, the
  // rigid assembly that the fixed joints only approximate.
  const std::vector<PartDef> defs = PartsInZeroPose(spec);
  const bool fused = settings.model == Model::kFused;
  const int torso = AddRigidBody(
      defs,
      fused ? std::vector<int>{kTorsoPart, PartIndex(0, 0), PartIndex(1, 0), PartIndex(2, 0)}
            : std::vector<int>{kTorsoPart},
      model);
  const double r = spec.body_circumradius;
  const double z_body = spec.StandingHeight();
  for (int leg = 0; leg < kLegs; ++leg) {
    int mount = torso;
    if (!fused) {
      mount = AddRigidBody(defs, {PartIndex(leg, 0)}, model);
      model.joints.push_back({false, torso, mount, {}, {}});
    }
    const int link1 = AddRigidBody(defs, {PartIndex(leg, 1)}, model);
    const int link2 = AddRigidBody(defs, {PartIndex(leg, 2)}, model);
    const int link3 = fused ? AddRigidBody(defs, {PartIndex(leg, 3), PartIndex(leg, 4)}, model)
                            : AddRigidBody(defs, {PartIndex(leg, 3)}, model);
    if (!fused) {
      const int foot = AddRigidBody(defs, {PartIndex(leg, 4)}, model);
      model.joints.push_back({false, link3, foot, {}, {}});
    }

    // Hinges after every body of the leg is placed: the zero angle is the pose at axis time.
    // Anchors: the top of link 1, 2 and 3 on the leg's vertical line.
    const double h = kLegHeading[leg];
    const std::array<double, 3> radial = {std::cos(h), std::sin(h), 0};
    const double vx = r * radial[0], vy = r * radial[1];
    const double z_yaw = z_body - spec.body_thickness / 2 - spec.mount_height;
    const double z_roll1 = z_yaw - spec.link1_length;
    const double z_roll2 = z_yaw - spec.link1_length - spec.link2_length;
    const std::array<double, 3> knee_axis = {spec.knee_axis_sign * radial[0],
                                             spec.knee_axis_sign * radial[1], 0};
    model.joints.push_back({true, mount, link1, {vx, vy, z_yaw}, {0, 0, 1}});
    model.joints.push_back({true, link1, link2, {vx, vy, z_roll1}, radial});
    model.joints.push_back({true, link2, link3, {vx, vy, z_roll2}, knee_axis});
  }
  return model;
}

}  // namespace gaitopt::sim
