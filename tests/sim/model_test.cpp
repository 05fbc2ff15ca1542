// The fused model (10 ODE bodies) against the literal jointed one (16 bodies, 6 fixed joints).
#include "sim/model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "objective/gait_encoding.hpp"
#include "sim/walk.hpp"

namespace gaitopt::sim {
namespace {

SimSettings WithModel(Model model) {
  SimSettings settings;
  settings.model = model;
  return settings;
}

// |a - b| within 3 % of b or 3 mm, whichever is larger.
void ExpectClose(double a, double b, const char* what) {
  EXPECT_LE(std::abs(a - b), std::max(0.03 * std::abs(b), 0.003))
      << what << ": " << a << " vs " << b;
}

void ExpectModelsAgree(const Gait& gait) {
  const WalkResult fused = SimulateWalk(RobotSpec{}, WithModel(Model::kFused), gait);
  const WalkResult jointed = SimulateWalk(RobotSpec{}, WithModel(Model::kJointed), gait);
  ASSERT_EQ(fused.failure, Failure::kNone) << fused.failure_reason;
  ASSERT_EQ(jointed.failure, Failure::kNone) << jointed.failure_reason;
  std::printf("fused %.5f m / %.5f m, jointed %.5f m / %.5f m\n", fused.distance_m, fused.sway_m,
              jointed.distance_m, jointed.sway_m);
  ExpectClose(fused.distance_m, jointed.distance_m, "distance");
  ExpectClose(fused.sway_m, jointed.sway_m, "sway");
  ExpectClose(fused.min_height_m, jointed.min_height_m, "min height");
}

TEST(Model, FusedMatchesJointedWithin3PercentOnManualGait) {
  ExpectModelsAgree(objective::ManualGait());
}

TEST(Model, FusedMatchesJointedWithin3PercentOnTable2Gait) {
  ExpectModelsAgree(objective::PaperOptimizedGait());
}

// 20 seeded random genomes within +-0.1 of the manual gait's genome (x = 0.5 everywhere):
// distance and sway agree within 3 % or 3 mm on each; prints the median and worst differences.
TEST(Model, FusedMatchesJointedOn20GenomesNearTheManualGait) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  const objective::EncodingSettings encoding;
  const RobotSpec spec;
  std::vector<double> distance_diff, sway_diff;
  for (int i = 0; i < 20; ++i) {
    std::vector<double> x(65);
    for (auto& v : x) v = 0.5 + offset(rng);
    const Gait gait = objective::Decode(x, encoding, spec.joint_limit);
    const WalkResult fused = SimulateWalk(spec, WithModel(Model::kFused), gait);
    const WalkResult jointed = SimulateWalk(spec, WithModel(Model::kJointed), gait);
    ASSERT_EQ(fused.failure, Failure::kNone) << i;
    ASSERT_EQ(jointed.failure, Failure::kNone) << i;
    ExpectClose(fused.distance_m, jointed.distance_m, "distance");
    ExpectClose(fused.sway_m, jointed.sway_m, "sway");
    distance_diff.push_back(std::abs(fused.distance_m - jointed.distance_m));
    sway_diff.push_back(std::abs(fused.sway_m - jointed.sway_m));
  }
  for (auto* d : {&distance_diff, &sway_diff}) std::sort(d->begin(), d->end());
  std::printf(
      "|fused - jointed| over 20 genomes: distance median %.2f mm, worst %.2f mm; "
      "sway median %.2f mm, worst %.2f mm\n",
      1000 * (distance_diff[9] + distance_diff[10]) / 2, 1000 * distance_diff.back(),
      1000 * (sway_diff[9] + sway_diff[10]) / 2, 1000 * sway_diff.back());
}

// Every one of the 16 named parts is recorded; a fused part keeps its place on its composite
// body: a mount stays at the same distance from the torso centre, a foot from its shin.
TEST(Model, FusedModelRecordsAll16PartsRigidlyPlaced) {
  std::vector<TrajectorySample> samples;
  WalkRecording recording;
  recording.samples = &samples;
  recording.every = 40;
  SimSettings settings = WithModel(Model::kFused);
  const WalkResult walk = SimulateWalk(RobotSpec{}, settings, objective::ManualGait(), recording);
  ASSERT_EQ(walk.failure, Failure::kNone);
  ASSERT_GT(samples.size(), 10u);
  auto dist = [](const std::array<double, 7>& a, const std::array<double, 7>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
  };
  const RobotSpec spec;
  // Zero pose: mount centre is below the vertex, a foot centre below its shin.
  const double mount_to_torso =
      std::hypot(spec.body_circumradius, spec.body_thickness / 2 + spec.mount_height / 2);
  const double foot_to_shin = spec.link3_length / 2;
  for (const auto& s : samples) {
    ASSERT_EQ(s.bodies.size(), static_cast<size_t>(kBodies));
    EXPECT_NEAR(s.bodies[0][2], 0.18, 0.03);  // torso plate centre, not the composite's CoM
    for (int leg = 0; leg < kLegs; ++leg) {
      EXPECT_NEAR(dist(s.bodies[1 + 5 * leg], s.bodies[0]), mount_to_torso, 1e-9);
      EXPECT_NEAR(dist(s.bodies[5 + 5 * leg], s.bodies[4 + 5 * leg]), foot_to_shin, 1e-9);
      // Quaternions stay unit.
      const auto& q = s.bodies[1 + 5 * leg];
      EXPECT_NEAR(q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6], 1.0, 1e-9);
    }
  }
  // The torso recorded in the trajectory is the one the measurement uses.
  EXPECT_NEAR(samples.front().bodies[0][0], walk.start_position[0], 0.01);
}

// The const model holds the robot's structure: 10 bodies and 9 hinges fused, 16 bodies and 9
// hinges + 6 fixed joints jointed; 16 geoms, 3 of them feet, and the spec's total mass.
TEST(Model, BuiltModelHasTheBodiesJointsAndMassOfTheSpec) {
  const RobotSpec spec;
  for (const Model kind : {Model::kFused, Model::kJointed}) {
    const RobotModel model = BuildRobotModel(spec, WithModel(kind));
    const bool fused = kind == Model::kFused;
    EXPECT_EQ(model.bodies.size(), fused ? 10u : static_cast<size_t>(kBodies));
    EXPECT_EQ(model.joints.size(), fused ? 9u : static_cast<size_t>(kOdeJoints));
    EXPECT_EQ(std::count_if(model.joints.begin(), model.joints.end(),
                            [](const JointModel& j) { return j.hinge; }),
              kJoints);
    EXPECT_EQ(model.geoms.size(), static_cast<size_t>(kBodies));
    EXPECT_EQ(std::count_if(model.geoms.begin(), model.geoms.end(),
                            [](const GeomModel& g) { return g.foot_of_leg >= 0; }),
              kLegs);
    double mass = 0;
    for (const BodyModel& b : model.bodies) {
      mass += b.mass;
      // ODE needs each body's centre of mass at its origin.
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.com[k], 0, 1e-15);
    }
    EXPECT_NEAR(mass, spec.TotalMass(), 1e-12);
    EXPECT_EQ(model.steps_per_gait_step, 40);
    EXPECT_EQ(model.settle_steps, 32);
  }
}

// One model, built once and walked many times (also from two threads in
// tests/objective/determinism_test.cpp), gives bit for bit the walks of a model built per walk.
TEST(Model, SharedModelWalksBitIdenticallyToAModelBuiltPerWalk) {
  for (const Model kind : {Model::kFused, Model::kJointed}) {
    const SimSettings settings = WithModel(kind);
    const RobotModel model = BuildRobotModel(RobotSpec{}, settings);
    for (const Gait& gait : {objective::ManualGait(), objective::PaperOptimizedGait()}) {
      for (int repeat = 0; repeat < 2; ++repeat) {
        const WalkResult shared = SimulateWalk(model, gait);
        const WalkResult fresh = SimulateWalk(RobotSpec{}, settings, gait);
        ASSERT_EQ(shared.failure, Failure::kNone);
        EXPECT_EQ(std::memcmp(&shared.distance_m, &fresh.distance_m, sizeof(double)), 0);
        EXPECT_EQ(std::memcmp(&shared.sway_m, &fresh.sway_m, sizeof(double)), 0);
        EXPECT_EQ(shared.end_position, fresh.end_position);
        EXPECT_EQ(shared.max_tilt_rad, fresh.max_tilt_rad);
      }
    }
  }
}

}  // namespace
}  // namespace gaitopt::sim
