// The servo's command delay and its gears' backlash (sim.servo_delay_s, sim.servo_backlash_rad):
// each changes the joint's answer as its definition says, is off by default (the nominal
// robot's walk is untouched), and is refused outside its range.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "objective/gait_settings.hpp"
#include "sim/instance.hpp"
#include "sim/model.hpp"
#include "sim/ode_runtime.hpp"
#include "sim/walk.hpp"
#include "sim/world.hpp"

namespace gaitopt::sim {
namespace {

// Joint 0 (leg 0's yaw: it swings the leg sideways, with little load) over a target schedule:
// the robot stands in the zero pose and every other joint holds 0. Returns the angle after each
// servo update (the default settings: one physics step per update).
std::vector<double> Joint0(const RobotSpec& spec, const std::vector<double>& schedule) {
  EnsureOdeReadyForThisThread();
  const SimSettings settings;
  const RobotModel model = BuildRobotModel(spec, settings);
  World world(model);
  std::vector<double> angle;
  for (const double target : schedule) {
    std::array<double, kJoints> targets{};
    targets[0] = target;
    EXPECT_TRUE(world.Step(targets, 10.0, 0.8, true));
    angle.push_back(world.JointAngle(0));
  }
  return angle;
}

// `n` updates of each value in turn.
std::vector<double> Hold(std::initializer_list<std::pair<double, int>> parts) {
  std::vector<double> schedule;
  for (const auto& [value, n] : parts) schedule.insert(schedule.end(), n, value);
  return schedule;
}

// The first update at which the angle reaches `level` (of a rising joint); -1 for never.
int FirstReach(const std::vector<double>& angle, double level) {
  for (size_t i = 0; i < angle.size(); ++i)
    if (angle[i] >= level) return static_cast<int>(i);
  return -1;
}

TEST(ServoDelay, ADelayedServoReachesItsTargetLaterByTheDelay) {
  // 80 updates at 0 (0.5 s), then 0.3 rad.
  const auto schedule = Hold({{0.0, 80}, {0.3, 200}});
  const auto prompt = Joint0(RobotSpec{}, schedule);
  for (const int periods : {1, 4, 8}) {
    RobotSpec delayed;
    delayed.servo_delay_s = periods * SimSettings{}.control_period;
    const auto late = Joint0(delayed, schedule);
    // Until the delayed command arrives the joint holds where it stood.
    for (int i = 80; i < 80 + periods; ++i) EXPECT_LT(std::abs(late[i]), 1e-3) << i;
    for (const double level : {0.05, 0.15, 0.25}) {
      const int a = FirstReach(prompt, level), b = FirstReach(late, level);
      ASSERT_GT(a, 80);
      EXPECT_EQ(b - a, periods) << "level " << level << ", delay " << periods << " periods";
    }
    EXPECT_NEAR(late.back(), 0.3, 2e-3);
  }
}

TEST(ServoBacklash, ThePlayLeavesADeadBandOfItsWidthAfterAReversal) {
  const double play = 0.05;
  RobotSpec worn;
  worn.servo_backlash_rad = play;
  // From 0 up to 0.3 rad, then back to 0.2: without play the joint settles at 0.3, then 0.2; with
  // it half the play behind the command each time, on the side it came from.
  const auto schedule = Hold({{0.0, 50}, {0.3, 300}, {0.2, 300}});
  const auto tight = Joint0(RobotSpec{}, schedule);
  const auto loose = Joint0(worn, schedule);
  EXPECT_NEAR(tight[349], 0.3, 2e-3);
  EXPECT_NEAR(loose[349], 0.3 - play / 2, 2e-3);
  EXPECT_NEAR(tight.back(), 0.2, 2e-3);
  EXPECT_NEAR(loose.back(), 0.2 + play / 2, 2e-3);
  // A reversal within the play moves nothing: 0.3, then 0.26 (less than the play back).
  const auto within = Joint0(worn, Hold({{0.0, 50}, {0.3, 300}, {0.26, 300}}));
  EXPECT_NEAR(within.back(), within[349], 1e-4);
  EXPECT_NEAR(within.back(), 0.3 - play / 2, 2e-3);
}

TEST(ServoEffects, OffByDefaultOnInAWalkAndRefusedOutsideTheirRanges) {
  const RobotSpec nominal;
  EXPECT_EQ(nominal.servo_delay_s, 0.0);
  EXPECT_EQ(nominal.servo_backlash_rad, 0.0);
  // Off, the keys are not in the records (those of today's settings stay as they were).
  for (const auto& [key, value] : objective::RecordedSettings(objective::GaitSettings{}))
    EXPECT_TRUE(key != "sim.servo_delay_s" && key != "sim.servo_backlash_rad") << key;
  objective::GaitSettings on;
  ASSERT_FALSE(objective::ApplySetting(on, "sim.servo_delay_s", "0.025").has_value());
  ASSERT_FALSE(objective::ApplySetting(on, "sim.servo_backlash_rad", "0.03").has_value());
  EXPECT_FALSE(on.Validate().has_value());
  int recorded = 0;
  for (const auto& [key, value] : objective::RecordedSettings(on))
    recorded += key == "sim.servo_delay_s" || key == "sim.servo_backlash_rad";
  EXPECT_EQ(recorded, 2);
  // In a walk each moves the manual gait.
  const Gait manual = [] {
    Gait g;
    for (int s = 0; s < kSteps; ++s)
      for (int j = 0; j < kJoints; ++j) g.angles[s][j] = (s % 4 < 2 ? 0.3 : -0.3) * (j % 3 == 1);
    return g;
  }();
  const WalkResult base = SimulateWalk(nominal, SimSettings{}, manual);
  RobotSpec late = nominal;
  late.servo_delay_s = 0.025;
  RobotSpec loose = nominal;
  loose.servo_backlash_rad = 0.05;
  EXPECT_NE(SimulateWalk(late, SimSettings{}, manual).distance_m, base.distance_m);
  EXPECT_NE(SimulateWalk(loose, SimSettings{}, manual).distance_m, base.distance_m);
  // Ranges, and the delay in whole control periods.
  objective::GaitSettings bad;
  EXPECT_TRUE(objective::ApplySetting(bad, "sim.servo_delay_s", "0.2").has_value());
  EXPECT_TRUE(objective::ApplySetting(bad, "sim.servo_backlash_rad", "-0.01").has_value());
  EXPECT_TRUE(objective::ApplySetting(bad, "sim.servo_backlash_rad", "0.2").has_value());
  ASSERT_FALSE(objective::ApplySetting(bad, "sim.servo_delay_s", "0.01").has_value());
  const auto problem = bad.Validate();
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->field(), "sim.servo_delay_s");
  EXPECT_NE(std::string(problem->what()).find("whole number of control periods"), std::string::npos)
      << problem->what();
}

TEST(ServoEffects, InstancesDrawTheirDelayInWholePeriodsAndTheirPlayAfterEverythingElse) {
  InstanceRanges ranges;
  ranges.max_servo_delay_s = 0.03;  // 0..4 whole periods of 6.25 ms
  ranges.max_backlash_rad = 0.04;
  ASSERT_FALSE(ranges.Validate().has_value());
  const double period = SimSettings{}.control_period;
  std::vector<int> seen(5, 0);
  for (std::int64_t k = 1; k <= 200; ++k) {
    const RobotSpec with = DrawInstance(k, RobotSpec{}, ranges, period);
    const RobotSpec without = DrawInstance(k, RobotSpec{});
    const double periods = with.servo_delay_s / period;
    ASSERT_NEAR(periods, std::round(periods), 1e-9) << k;
    ASSERT_GE(periods, -1e-9);
    ASSERT_LE(periods, 4 + 1e-9);
    ++seen[static_cast<size_t>(std::lround(periods))];
    EXPECT_GE(with.servo_backlash_rad, 0.0);
    EXPECT_LE(with.servo_backlash_rad, 0.04);
    // Drawn after everything else: the rest of the robot is the one without them, bit for bit.
    EXPECT_EQ(with.friction, without.friction);
    EXPECT_EQ(with.ground_slope_direction, without.ground_slope_direction);
    EXPECT_EQ(with.joint_zero_offset, without.joint_zero_offset);
    EXPECT_EQ(without.servo_delay_s, 0.0);
    EXPECT_EQ(without.servo_backlash_rad, 0.0);
  }
  for (int n = 0; n <= 4; ++n) EXPECT_GT(seen[static_cast<size_t>(n)], 20) << n << " periods";
  ranges.max_backlash_rad = 0.2;
  EXPECT_TRUE(ranges.Validate().has_value());
}

}  // namespace
}  // namespace gaitopt::sim
