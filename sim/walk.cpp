#include "sim/walk.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "sim/ode_runtime.hpp"

namespace gaitopt::sim {
namespace {

// Leg 2 lies on the +x axis, legs 1 and 3 at -120 and +120 degrees: the mirror plane of the gait
// is x-z, the lateral axis y. With this layout and the roll axes pointing outward, the manual
// gait of Table 1 walks toward +x (toward leg 2), so the walking axis is +x and distance is
// measured along it (kForwardSign = +1).
constexpr double kLegHeading[kLegs] = {-2.0943951023931957, 0.0, 2.0943951023931957};
constexpr double kForwardSign = 1.0;

// Maximum contacts per geom against the ground.
constexpr int kMaxContacts = 4;
// Beyond these a body has blown up.
constexpr double kExplosionSpeed = 50.0;     // m/s
constexpr double kExplosionDistance = 50.0;  // m

struct WorldDeleter {
  void operator()(dxWorld* w) const { dWorldDestroy(w); }
};
struct JointGroupDeleter {
  void operator()(dxJointGroup* g) const { dJointGroupDestroy(g); }
};
struct GeomDeleter {
  void operator()(dxGeom* g) const { dGeomDestroy(g); }
};

// One of the paper's 16 rigid parts as placed in the zero pose: its mass (centre of mass at the
// part's origin, in the part's frame), pose, collision shape and the ODE body it rides on.
struct PartDef {
  dMass mass;
  std::array<double, 3> pos{};
  // Rotation about the vertical axis, rad (every part is upright in the zero pose).
  double heading = 0;
  // Collision shape, owned by the Tripod once attached, and the radius of a sphere about its
  // centre that holds it, m.
  dGeomID geom = nullptr;
  double reach = 0;
  // Leg index for a foot, -1 otherwise.
  int foot_of_leg = -1;
};

// Where a part sits on its ODE body: offset of the part's origin and its rotation, both in the
// body's frame. Identity for a part that is a body of its own (the jointed model).
struct PartPlacement {
  int body = 0;
  std::array<double, 3> offset{};
  dMatrix3 rotation{};
  bool identity = true;
};

// One freshly built tripod in its own world (the per-evaluation state).
class Tripod {
 public:
  Tripod(const RobotSpec& spec, const SimSettings& settings);
  ~Tripod();
  Tripod(const Tripod&) = delete;
  Tripod& operator=(const Tripod&) = delete;

  // Commands every servo toward `targets` by eq. (1) and advances the world by one step.
  // Returns false when the stepper reports trouble.
  bool Step(const std::array<double, kJoints>& targets, double ks, double kd, bool update_servos);

  // Position of the torso plate's centre, m (in the fused model the torso body's centre of mass
  // lies below it, among the servo mounts).
  std::array<double, 3> TorsoPosition() const;
  // Rotation of the torso plate (the torso is the reference frame of its body: no offset).
  const dReal* TorsoRotation() const { return dBodyGetRotation(bodies_[0]); }
  // Checks every body for non-finite or exploding state; describes the first problem.
  Failure Check(std::string* reason) const;
  const std::array<bool, kLegs>& FootContact() const { return foot_contact_; }
  double JointAngle(int j) const { return dJointGetHingeAngle(hinges_[j]); }
  // Pose of part `part` (0..kBodies-1, BodyNames() order): position and quaternion (w, x, y, z).
  std::array<double, 7> PartPose(int part) const;
  // Number of ODE bodies in the world (16 jointed, 10 fused).
  int OdeBodyCount() const { return static_cast<int>(bodies_.size()); }

 private:
  // Creates one ODE body carrying `parts` (indices into `defs`): merged mass (dMassAdd of the
  // rotated, translated parts), centre of mass at the body origin, geoms attached with offsets.
  dBodyID AddRigidBody(const std::vector<PartDef>& defs, const std::vector<int>& parts);
  void AddFixed(dBodyID a, dBodyID b);
  dJointID AddHinge(dBodyID parent, dBodyID child, const double anchor[3], const double axis[3]);
  void Collide();

  const RobotSpec& spec_;
  const SimSettings& settings_;
  std::unique_ptr<dxWorld, WorldDeleter> world_;
  dThreadingImplementationID threading_ = nullptr;
  std::unique_ptr<dxJointGroup, JointGroupDeleter> contacts_;
  std::unique_ptr<dxGeom, GeomDeleter> ground_;
  std::vector<dBodyID> bodies_;
  // Name of each ODE body: the name of the first part it carries.
  std::vector<int> body_first_part_;
  std::array<PartPlacement, kBodies> placement_{};
  std::vector<std::unique_ptr<dxGeom, GeomDeleter>> geoms_;
  std::vector<int> geom_foot_;  // leg index for foot geoms, -1 otherwise
  // Radius of a sphere about each geom's centre that holds the whole geom, m: a geom whose centre
  // is higher than this above the ground cannot touch it, and is not collided.
  std::vector<double> geom_reach_;
  std::array<dJointID, kJoints> hinges_{};
  std::array<bool, kLegs> foot_contact_{};
  // Contact ERP/CFM equivalent to the spec's spring and damper at this time step.
  double contact_erp_ = 0, contact_cfm_ = 0;
  // Filtered joint velocity seen by the derivative term, and the filter's per-update gain
  // 1 - exp(-control_period / velocity_filter_time_constant).
  std::array<double, kJoints> filtered_rate_{};
  double filter_gain_ = 1.0;
};

// Part indices in BodyNames() order.
constexpr int kTorsoPart = 0;
constexpr int PartIndex(int leg, int k) { return 1 + leg * 5 + k; }  // k: mount, l1, l2, l3, foot

Tripod::Tripod(const RobotSpec& spec, const SimSettings& settings)
    : spec_(spec), settings_(settings) {
  world_.reset(dWorldCreate());
  dWorldID w = world_.get();
  // Each world gets its own stepping implementation: in ODE 0.16 every world shares one global
  // implementation by default, and two worlds stepped at once from two threads trip its
  // assertions (threading_impl_templates.h).
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(w, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetGravity(w, 0, 0, -spec.gravity);
  dWorldSetERP(w, 0.2);
  dWorldSetCFM(w, 1e-5);
  dWorldSetQuickStepNumIterations(w, settings.quickstep_iterations);
  dWorldSetQuickStepW(w, settings.quickstep_sor);
  dWorldSetContactSurfaceLayer(w, 0.0005);
  dWorldSetAutoDisableFlag(w, 0);
  // A spring k and damper c act like ERP = dt k / (dt k + c), CFM = 1 / (dt k + c) (ODE manual,
  // "How do I simulate springs"), so the contact stays the same physical spring at any dt.
  const double dtk = settings.dt * spec.contact_stiffness;
  contact_erp_ = dtk / (dtk + spec.contact_damping);
  contact_cfm_ = 1.0 / (dtk + spec.contact_damping);
  contacts_.reset(dJointGroupCreate(0));
  if (spec.velocity_filter_time_constant > 0) {
    filter_gain_ = 1.0 - std::exp(-settings.control_period / spec.velocity_filter_time_constant);
  }
  ground_.reset(dCreatePlane(nullptr, 0, 0, 1, 0));

  // The 16 parts in the zero pose.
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
    torso.geom = dCreateCylinder(nullptr, r / 2, t);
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
      part.geom = dCreateBox(nullptr, side_r, side_t, len);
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
    foot.geom = dCreateSphere(nullptr, spec.foot_radius);
    foot.reach = spec.foot_radius;
    foot.foot_of_leg = leg;
  }

  // Rigid bodies: the jointed model gives every part its own body and glues torso-mount and
  // shin-foot with fixed joints; the fused model makes each glued group one composite body, the
  // rigid assembly that the fixed joints only approximate.
  const bool fused = settings.model == Model::kFused;
  dBodyID torso = AddRigidBody(
      defs, fused ? std::vector<int>{kTorsoPart, PartIndex(0, 0), PartIndex(1, 0), PartIndex(2, 0)}
                  : std::vector<int>{kTorsoPart});
  for (int leg = 0; leg < kLegs; ++leg) {
    const int mount_part = PartIndex(leg, 0);
    dBodyID mount = torso;
    if (!fused) {
      mount = AddRigidBody(defs, {mount_part});
      AddFixed(torso, mount);
    }
    dBodyID link1 = AddRigidBody(defs, {PartIndex(leg, 1)});
    dBodyID link2 = AddRigidBody(defs, {PartIndex(leg, 2)});
    dBodyID link3 = fused ? AddRigidBody(defs, {PartIndex(leg, 3), PartIndex(leg, 4)})
                          : AddRigidBody(defs, {PartIndex(leg, 3)});
    if (!fused) {
      dBodyID foot = AddRigidBody(defs, {PartIndex(leg, 4)});
      AddFixed(link3, foot);
    }

    // Hinges after every body of the leg is placed: the zero angle is the pose at axis time.
    // Anchors: the top of link 1, 2 and 3 on the leg's vertical line.
    const double h = kLegHeading[leg];
    const double radial[3] = {std::cos(h), std::sin(h), 0};
    const double vertical[3] = {0, 0, 1};
    const double vx = r * radial[0], vy = r * radial[1];
    const double z_yaw = z_body - spec.body_thickness / 2 - spec.mount_height;
    const double yaw_anchor[3] = {vx, vy, z_yaw};
    const double roll1_anchor[3] = {vx, vy, z_yaw - spec.link1_length};
    const double roll2_anchor[3] = {vx, vy, z_yaw - spec.link1_length - spec.link2_length};
    hinges_[leg * 3 + 0] = AddHinge(mount, link1, yaw_anchor, vertical);
    hinges_[leg * 3 + 1] = AddHinge(link1, link2, roll1_anchor, radial);
    const double knee_axis[3] = {spec.knee_axis_sign * radial[0], spec.knee_axis_sign * radial[1],
                                 0};
    hinges_[leg * 3 + 2] = AddHinge(link2, link3, roll2_anchor, knee_axis);
  }
}

Tripod::~Tripod() {
  // Detach the world's threading implementation before destroying either.
  dWorldSetStepThreadingImplementation(world_.get(), nullptr, nullptr);
  contacts_.reset();
  geoms_.clear();
  ground_.reset();
  world_.reset();  // destroys bodies and joints
  dThreadingFreeImplementation(threading_);
}

dBodyID Tripod::AddRigidBody(const std::vector<PartDef>& defs, const std::vector<int>& parts) {
  // The body's frame: the first part's pose; the others are expressed in it.
  const PartDef& ref = defs[parts[0]];
  dMatrix3 ref_rot;
  dRFromAxisAndAngle(ref_rot, 0, 0, 1, ref.heading);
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
  // dBodySetMass needs the centre of mass at the body origin: move the body there.
  const std::array<double, 3> com = {total.c[0], total.c[1], total.c[2]};
  if (parts.size() > 1) dMassTranslate(&total, -com[0], -com[1], -com[2]);

  dBodyID body = dBodyCreate(world_.get());
  dBodySetMass(body, &total);
  dBodySetPosition(body, ref.pos[0] + c * com[0] - s * com[1], ref.pos[1] + s * com[0] + c * com[1],
                   ref.pos[2] + com[2]);
  dBodySetRotation(body, ref_rot);
  const int body_index = static_cast<int>(bodies_.size());
  bodies_.push_back(body);
  body_first_part_.push_back(parts[0]);

  for (size_t i = 0; i < parts.size(); ++i) {
    const PartDef& part = defs[parts[i]];
    PartPlacement& place = placement_[parts[i]];
    place.body = body_index;
    place.identity = parts.size() == 1;
    place.offset = {local[i][0] - com[0], local[i][1] - com[1], local[i][2] - com[2]};
    dRFromAxisAndAngle(place.rotation, 0, 0, 1, part.heading - ref.heading);
    dGeomSetBody(part.geom, body);
    if (!place.identity) {
      dGeomSetOffsetPosition(part.geom, place.offset[0], place.offset[1], place.offset[2]);
      dGeomSetOffsetRotation(part.geom, place.rotation);
    }
    geoms_.emplace_back(part.geom);
    geom_foot_.push_back(part.foot_of_leg);
    geom_reach_.push_back(part.reach);
  }
  return body;
}

std::array<double, 3> Tripod::TorsoPosition() const {
  const PartPlacement& place = placement_[kTorsoPart];
  if (place.identity) {
    const dReal* p = dBodyGetPosition(bodies_[place.body]);
    return {p[0], p[1], p[2]};
  }
  dVector3 p;
  dBodyGetRelPointPos(bodies_[place.body], place.offset[0], place.offset[1], place.offset[2], p);
  return {p[0], p[1], p[2]};
}

std::array<double, 7> Tripod::PartPose(int part) const {
  const PartPlacement& place = placement_[part];
  dBodyID body = bodies_[place.body];
  if (place.identity) {
    const dReal* p = dBodyGetPosition(body);
    const dReal* q = dBodyGetQuaternion(body);
    return {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
  }
  dVector3 p;
  dBodyGetRelPointPos(body, place.offset[0], place.offset[1], place.offset[2], p);
  dMatrix3 world_rot;
  dMultiply0_333(world_rot, dBodyGetRotation(body), place.rotation);
  dQuaternion q;
  dQfromR(q, world_rot);
  return {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
}

void Tripod::AddFixed(dBodyID a, dBodyID b) {
  dJointID j = dJointCreateFixed(world_.get(), nullptr);
  dJointAttach(j, a, b);
  dJointSetFixed(j);
}

dJointID Tripod::AddHinge(dBodyID parent, dBodyID child, const double anchor[3],
                          const double axis[3]) {
  dJointID j = dJointCreateHinge(world_.get(), nullptr);
  dJointAttach(j, parent, child);
  dJointSetHingeAnchor(j, anchor[0], anchor[1], anchor[2]);
  dJointSetHingeAxis(j, axis[0], axis[1], axis[2]);
  dJointSetHingeParam(j, dParamLoStop, -spec_.joint_limit);
  dJointSetHingeParam(j, dParamHiStop, spec_.joint_limit);
  dJointSetHingeParam(j, dParamFMax, spec_.servo_max_torque);
  dJointSetHingeParam(j, dParamVel, 0);
  return j;
}

void Tripod::Collide() {
  dJointGroupEmpty(contacts_.get());
  foot_contact_.fill(false);
  dContactGeom found[kMaxContacts];
  // Only robot-ground pairs: robot parts never collide with each other (they are one rigid
  // assembly around each joint), so no space or broad phase is needed for 16 geoms. A geom whose
  // bounding sphere is above the ground cannot touch it: it is skipped, which gives the same
  // contacts (most geoms are high above the floor in every step of a walk).
  for (size_t g = 0; g < geoms_.size(); ++g) {
    if (dGeomGetPosition(geoms_[g].get())[2] > geom_reach_[g]) continue;
    const int n =
        dCollide(geoms_[g].get(), ground_.get(), kMaxContacts, found, sizeof(dContactGeom));
    if (n > 0 && geom_foot_[g] >= 0) foot_contact_[geom_foot_[g]] = true;
    for (int i = 0; i < n; ++i) {
      dContact contact{};
      contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      if (spec_.contact_slip > 0) {
        contact.surface.mode |= dContactSlip1 | dContactSlip2 | dContactFDir1;
        contact.surface.slip1 = contact.surface.slip2 = spec_.contact_slip;
        // Fixed world-aligned friction directions (x), so both slip directions are defined.
        contact.fdir1[0] = 1;
        contact.fdir1[1] = 0;
        contact.fdir1[2] = 0;
      }
      contact.surface.mu = spec_.friction;
      contact.surface.soft_erp = contact_erp_;
      contact.surface.soft_cfm = contact_cfm_;
      contact.geom = found[i];
      dJointID cj = dJointCreateContact(world_.get(), contacts_.get(), &contact);
      dJointAttach(cj, dGeomGetBody(geoms_[g].get()), nullptr);
    }
  }
}

bool Tripod::Step(const std::array<double, kJoints>& targets, double ks, double kd,
                  bool update_servos) {
  const double vmax = spec_.servo_max_speed;
  for (int j = 0; update_servos && j < kJoints; ++j) {
    const double angle = dJointGetHingeAngle(hinges_[j]);
    const double rate = dJointGetHingeAngleRate(hinges_[j]);
    // Eq. (1): V = ks (theta_d - theta) - kd dtheta/dt, limited by the servo's speed; the
    // servo's torque limit is the motor's FMax.
    filtered_rate_[j] += filter_gain_ * (rate - filtered_rate_[j]);
    const double v = ks * (targets[j] - angle) - kd * filtered_rate_[j];
    dJointSetHingeParam(hinges_[j], dParamVel, std::clamp(v, -vmax, vmax));
  }
  Collide();
  const int ok = settings_.solver == Solver::kQuickStep
                     ? dWorldQuickStep(world_.get(), settings_.dt)
                     : dWorldStep(world_.get(), settings_.dt);
  return ok != 0;
}

Failure Tripod::Check(std::string* reason) const {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const dReal* p = dBodyGetPosition(bodies_[i]);
    const dReal* v = dBodyGetLinearVel(bodies_[i]);
    const dReal* q = dBodyGetQuaternion(bodies_[i]);
    bool finite = true;
    for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(p[k]) && std::isfinite(v[k]);
    for (int k = 0; k < 4; ++k) finite = finite && std::isfinite(q[k]);
    if (!finite) {
      *reason = std::string("non-finite state of body ") + BodyNames()[body_first_part_[i]];
      return Failure::kNonFinite;
    }
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double dist = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (speed > kExplosionSpeed || dist > kExplosionDistance) {
      std::ostringstream out;
      out << "body " << BodyNames()[body_first_part_[i]] << " exploded (speed " << speed
          << " m/s, distance " << dist << " m)";
      *reason = out.str();
      return Failure::kExplosion;
    }
  }
  return Failure::kNone;
}

}  // namespace

const char* FailureName(Failure failure) {
  switch (failure) {
    case Failure::kNone:
      return "none";
    case Failure::kNonFinite:
      return "non_finite";
    case Failure::kExplosion:
      return "explosion";
    case Failure::kSolverError:
      return "solver_error";
  }
  return "unknown";
}

const std::array<const char*, kBodies>& BodyNames() {
  static const std::array<const char*, kBodies> names = {
      "torso",      "leg1.mount", "leg1.link1", "leg1.link2", "leg1.link3", "leg1.foot",
      "leg2.mount", "leg2.link1", "leg2.link2", "leg2.link3", "leg2.foot",  "leg3.mount",
      "leg3.link1", "leg3.link2", "leg3.link3", "leg3.foot"};
  return names;
}

WalkResult SimulateWalk(const RobotSpec& spec, const SimSettings& settings, const Gait& gait,
                        const WalkRecording& recording) {
  EnsureOdeReadyForThisThread();
  ResetOdeRandomStream(0);  // QuickStep's constraint shuffling starts the same every walk
  Tripod robot(spec, settings);
  WalkResult result;
  const int per_step = settings.PhysicsStepsPerGaitStep();
  const int total_steps = kSteps * settings.cycles;
  const int per_control = settings.PhysicsStepsPerControl();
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
  for (int i = 0; i < settings.SettleSteps(); ++i) {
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
