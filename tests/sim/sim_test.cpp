#include <gtest/gtest.h>

#include <climits>
#include <cmath>

#include "objective/gait_encoding.hpp"
#include "objective/gait_problem.hpp"
#include "objective/gait_settings.hpp"
#include "sim/ode_runtime.hpp"
#include "sim/walk.hpp"

namespace gaitopt::sim {
namespace {

TEST(Robot, DefaultSpecIsAbout1KgAndStands19To20cmHigh) {
  const RobotSpec spec;
  EXPECT_FALSE(spec.Validate().has_value());
  EXPECT_NEAR(spec.TotalMass(), 1.0, 0.1);
  EXPECT_GE(spec.StandingHeight(), 0.19);
  EXPECT_LE(spec.StandingHeight(), 0.20);
}

TEST(Robot, StandsStillWithZeroTargetsFor10Seconds) {
  const RobotSpec spec;
  SimSettings settings;
  settings.step_time = 10.0 / kSteps;  // one cycle of 16 all-zero steps = 10 s
  const WalkResult walk = SimulateWalk(spec, settings, Gait{});
  ASSERT_EQ(walk.failure, Failure::kNone) << walk.failure_reason;
  EXPECT_FALSE(walk.flipped);
  EXPECT_NEAR(walk.min_height_m, spec.StandingHeight(), 0.01);
  EXPECT_NEAR(walk.end_position[2], spec.StandingHeight(), 0.01);
  EXPECT_LT(std::abs(walk.distance_m), 1e-3);
  EXPECT_LT(walk.sway_m, 1e-3);
}

TEST(Robot, ManualGaitWalksForwardAndStaysAbove15cm) {
  const WalkResult walk = SimulateWalk(RobotSpec{}, SimSettings{}, objective::ManualGait());
  ASSERT_EQ(walk.failure, Failure::kNone) << walk.failure_reason;
  EXPECT_GT(walk.distance_m, 0.02);
  EXPECT_GT(walk.min_height_m, 0.15);
  EXPECT_FALSE(walk.flipped);
  EXPECT_EQ(walk.steps.size(), static_cast<size_t>(kSteps));
  double sway = 0;
  for (const auto& s : walk.steps) sway += s.lateral_range_m;
  EXPECT_DOUBLE_EQ(sway, walk.sway_m);
  // The walk is along the mirror axis: the lateral drift is small next to the distance.
  EXPECT_LT(std::abs(walk.end_position[1] - walk.start_position[1]), 0.5 * walk.distance_m);
}

TEST(Robot, MirroredGaitWalksTheMirrorImage) {
  // Mirroring every step (legs 1 and 3 swapped, angles negated) must mirror the walk through
  // the x-z plane: same distance and sway, opposite lateral drift.
  Gait mirrored = objective::ManualGait();
  for (auto& step : mirrored.angles) step = objective::MirrorStep(step);
  const WalkResult a = SimulateWalk(RobotSpec{}, SimSettings{}, objective::ManualGait());
  const WalkResult b = SimulateWalk(RobotSpec{}, SimSettings{}, mirrored);
  ASSERT_EQ(b.failure, Failure::kNone);
  EXPECT_NEAR(a.distance_m, b.distance_m, 0.02 * a.distance_m);
  EXPECT_NEAR(a.sway_m, b.sway_m, 0.05 * a.sway_m);
  EXPECT_NEAR(a.end_position[1], -b.end_position[1], 0.005);
  EXPECT_NEAR(a.min_height_m, b.min_height_m, 1e-3);
}

TEST(Robot, DerivativeOnlyControllerWithKdAbove1DoesNotBuzzForward) {
  // Without the velocity filter, V_k = -kd w_k with w_k = V_(k-1) diverges for kd > 1: the
  // joints chatter at full speed and the robot vibrates forward (an optimizer found 73 cm).
  Gait gait = objective::ManualGait();
  gait.ks = 0;
  gait.kd = 1.6;
  const WalkResult walk = SimulateWalk(RobotSpec{}, SimSettings{}, gait);
  ASSERT_EQ(walk.failure, Failure::kNone);
  EXPECT_LT(std::abs(walk.distance_m), 1e-3);
  EXPECT_LT(walk.sway_m, 1e-3);
  RobotSpec unfiltered;
  unfiltered.velocity_filter_time_constant = 0;
  EXPECT_GT(std::abs(SimulateWalk(unfiltered, SimSettings{}, gait).sway_m), 0.01);
}

TEST(Robot, QuickStepRandomStreamIsThreadLocal) { EXPECT_TRUE(OdeRandomIsThreadLocal()); }

TEST(Robot, ToppledGaitIsInfeasibleWithAReasonNotACrash) {
  // Legs 1 and 2 fold toward each other (hip and knee at opposite stops): the robot tips over.
  Gait gait;
  for (int s = 0; s < kSteps - 1; ++s) {
    gait.angles[s][1] = gait.angles[s][5] = 1.04;
    gait.angles[s][2] = gait.angles[s][4] = -1.04;
  }
  const objective::GaitProblem problem{objective::GaitSettings{}};
  const objective::GaitEvaluation e = problem.EvaluateGait(gait);
  EXPECT_EQ(e.walk.failure, Failure::kNone);
  EXPECT_FALSE(e.feasible);
  EXPECT_GT(e.violation, 0);
  EXPECT_LT(e.penalized, e.fitness);
  EXPECT_TRUE(e.walk.flipped);
  EXPECT_GT(e.walk.max_tilt_rad, 1.5);
}

TEST(Robot, FallingGenomeIsInfeasibleWithAReason) {
  // With a wide angle range (objective.angle_range = 2 rad) a genome can encode the toppling
  // gait above for steps 1-7 (their mirror images play in steps 9-15).
  objective::GaitSettings settings;
  settings.encoding.angle_range = 2.0;
  const objective::GaitProblem problem(settings);
  Gait topple;
  for (int s = 0; s < 7; ++s) {
    topple.angles[s][1] = topple.angles[s][5] = 1.04;
    topple.angles[s][2] = topple.angles[s][4] = -1.04;
  }
  const std::vector<double> x = objective::Encode(topple, settings.encoding);
  const objective::Evaluation e = problem.Evaluate(x);
  EXPECT_TRUE(e.failure.empty());
  EXPECT_FALSE(e.feasible);
  EXPECT_GT(e.constraints.at(0), 0);
  EXPECT_FALSE(e.infeasible_reason.empty());
  EXPECT_LT(e.penalized, e.value);
  std::printf("falling genome: %s\n", e.infeasible_reason.c_str());
}

TEST(Robot, ExplodingSimulationIsAFailureValueWithAReason) {
  RobotSpec spec;
  spec.servo_max_torque = 1e9;
  spec.servo_max_speed = 1e9;
  spec.contact_stiffness = 1e12;
  SimSettings settings;
  settings.dt = 0.02;
  settings.control_period = 0.02;
  Gait gait = objective::ManualGait();
  gait.ks = 1e6;
  gait.kd = 1.6;  // the discrete derivative loop V_k = ... - kd V_{k-1} diverges for kd > 1
  const WalkResult walk = SimulateWalk(spec, settings, gait);
  EXPECT_NE(walk.failure, Failure::kNone);
  EXPECT_FALSE(walk.failure_reason.empty());
}

TEST(Robot, SettingsValidationNamesTheBadValue) {
  SimSettings s;
  s.dt = 0;
  ASSERT_TRUE(s.Validate().has_value());
  EXPECT_NE(s.Validate()->find("dt = 0"), std::string::npos);
  s = SimSettings{};
  s.step_time = -1;
  EXPECT_NE(s.Validate()->find("step_time"), std::string::npos);
  s = SimSettings{};
  s.control_period = 0.007;  // not a multiple of 6.25 ms
  EXPECT_NE(s.Validate()->find("multiple"), std::string::npos);
  RobotSpec r;
  r.friction = -0.1;
  EXPECT_NE(r.Validate()->find("friction"), std::string::npos);
}

TEST(Robot, TimeStepBelow10MicrosecondsIsRefusedWithTheRange) {
  SimSettings s;
  s.dt = 1e-6;
  s.control_period = 1e-4;  // a whole multiple of dt: only dt itself is wrong
  ASSERT_TRUE(s.Validate().has_value());
  EXPECT_NE(s.Validate()->find("dt = 1e-06"), std::string::npos) << *s.Validate();
  EXPECT_NE(s.Validate()->find("[1e-05, 0.02] s"), std::string::npos) << *s.Validate();
  s.dt = kMinDt;
  s.control_period = 1e-4;
  EXPECT_FALSE(s.Validate().has_value()) << *s.Validate();
}

TEST(Robot, StepCountsSaturateInsteadOfOverflowing) {
  SimSettings s;  // step_time 0.25 s, settle_time 0.2 s, control_period 6.25 ms
  s.dt = 1e-12;   // step_time / dt = 2.5e11: wraps to a wrong count through an int
  EXPECT_EQ(s.PhysicsStepsPerGaitStep(), INT_MAX);
  EXPECT_EQ(s.SettleSteps(), INT_MAX);
  EXPECT_EQ(s.PhysicsStepsPerControl(), INT_MAX);
  s.dt = 1e-300;  // beyond the range of lround's long
  EXPECT_EQ(s.PhysicsStepsPerGaitStep(), INT_MAX);
  EXPECT_EQ(s.SettleSteps(), INT_MAX);
  s.dt = std::nan("");
  EXPECT_EQ(s.PhysicsStepsPerGaitStep(), 1);
  EXPECT_EQ(s.SettleSteps(), 0);
  s = SimSettings{};
  EXPECT_EQ(s.PhysicsStepsPerGaitStep(), 40);
  EXPECT_EQ(s.SettleSteps(), 32);
  EXPECT_EQ(s.PhysicsStepsPerControl(), 1);
}

TEST(Settings, IntegerSettingBeyondIntRangeIsRefusedNamingKeyAndValue) {
  objective::GaitSettings settings;
  // 2^32 + 1: a narrowing cast made it 1, a valid cycle count.
  const auto problem = objective::ApplySetting(settings, "sim.cycles", "4294967297");
  ASSERT_TRUE(problem.has_value());
  // The key's range is part of its declaration: the text is refused when it is parsed.
  EXPECT_EQ(std::string(problem->what()),
            "sim.cycles = '4294967297' is out of range: expected an integer in [1, 100]");
  EXPECT_EQ(problem->field(), "sim.cycles");
  EXPECT_EQ(problem->value(), "4294967297");
  EXPECT_EQ(problem->expected(), "integer in [1, 100]");
  EXPECT_EQ(settings.sim.cycles, 1);
  const auto low = objective::ApplySetting(settings, "sim.quickstep_iterations", "-2147483649");
  ASSERT_TRUE(low.has_value());
  EXPECT_NE(std::string(low->what()).find("sim.quickstep_iterations = '-2147483649'"),
            std::string::npos)
      << *low;
  EXPECT_EQ(settings.sim.quickstep_iterations, 20);
  EXPECT_TRUE(objective::ApplySetting(settings, "sim.cycles", "2147483647").has_value());
  EXPECT_FALSE(objective::ApplySetting(settings, "sim.cycles", "100").has_value());
  EXPECT_EQ(settings.sim.cycles, 100);
  // A value set in C++ outside the range is found by Validate(), naming the key.
  settings.sim.cycles = INT_MAX;
  ASSERT_TRUE(settings.Validate());
  EXPECT_EQ(settings.Validate()->field(), "sim.cycles");
}

}  // namespace
}  // namespace gaitopt::sim
