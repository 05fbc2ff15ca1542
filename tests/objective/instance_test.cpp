// Robot instances (sim/instance.hpp) and the suite's settings: instance 0 is the nominal robot
// bit for bit, every draw stays in its documented range, the same K is the same robot.
#include "sim/instance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "objective/gait_problem.hpp"
#include "objective/gait_settings.hpp"
#include "objective/parse.hpp"

namespace gaitopt {
namespace {

using objective::GaitProblem;
using objective::GaitSettings;
using sim::RobotSpec;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

GaitSettings Fast() {
  GaitSettings s;
  s.sim.step_time = 0.1;
  s.sim.settle_time = 0.1;
  return s;
}

std::vector<double> Point(double v) { return std::vector<double>(objective::kGaitDimension, v); }

TEST(Instance, ZeroIsTheNominalSpecBitForBit) {
  const RobotSpec nominal;
  const RobotSpec zero = sim::DrawInstance(0, nominal);
  EXPECT_EQ(std::memcmp(&zero.body_circumradius, &nominal.body_circumradius,
                        offsetof(RobotSpec, joint_zero_offset) + sizeof nominal.joint_zero_offset -
                            offsetof(RobotSpec, body_circumradius)),
            0);
}

TEST(Instance, ZeroEvaluatesToTheSameBitsAsWithoutTheSetting) {
  const GaitSettings plain = Fast();
  GaitSettings with = Fast();
  ASSERT_FALSE(objective::ApplySetting(with, "objective.instance", "0"));
  ASSERT_FALSE(objective::ApplySetting(with, "objective.robust", "none"));
  const GaitProblem a(plain), b(with);
  for (double v : {0.3, 0.5, 0.7}) {
    const auto ea = a.Evaluate(Point(v)), eb = b.Evaluate(Point(v));
    EXPECT_TRUE(SameBits(ea.value, eb.value)) << v;
    EXPECT_TRUE(SameBits(ea.penalized, eb.penalized)) << v;
    EXPECT_TRUE(SameBits(ea.constraints[0], eb.constraints[0])) << v;
    for (size_t i = 0; i < ea.metrics.size(); ++i)
      EXPECT_TRUE(SameBits(ea.metrics[i], eb.metrics[i]));
  }
  EXPECT_TRUE(SameBits(a.ManualWalk().distance_m, b.ManualWalk().distance_m));
}

TEST(Instance, RecordsWithoutTheSuiteKeepTheirKeys) {
  // The suite's keys are recorded only when it is active: old records stay as they were.
  const auto text = objective::RecordedSettings(GaitSettings{});
  for (const auto& [key, value] : text) {
    EXPECT_NE(key.rfind("objective.instance", 0), 0u) << key;
    EXPECT_NE(key, "objective.robust");
  }
  GaitSettings active;
  active.suite.instance = 3;
  bool found = false;
  for (const auto& [key, value] : objective::RecordedSettings(active))
    found = found || (key == "objective.instance" && value == "3");
  EXPECT_TRUE(found);
  EXPECT_EQ(objective::RecordedSettings(active).size(), text.size() + 10);
}

TEST(Instance, EveryDrawOfAThousandStaysInsideItsDocumentedRange) {
  const RobotSpec n;
  const sim::InstanceRanges r;
  auto within = [](double v, double nominal, double spread) {
    return v >= nominal * (1 - spread) && v <= nominal * (1 + spread);
  };
  for (std::int64_t k : {std::int64_t{1}, sim::kFirstHeldOutInstance}) {
    for (std::int64_t i = k; i < k + 1000; ++i) {
      const RobotSpec s = sim::DrawInstance(i, n, r);
      SCOPED_TRACE(i);
      ASSERT_FALSE(s.Validate()) << *s.Validate();
      EXPECT_TRUE(within(s.friction, n.friction, r.friction_spread));
      EXPECT_TRUE(within(s.contact_slip, n.contact_slip, r.slip_spread));
      EXPECT_TRUE(within(s.body_mass, n.body_mass, r.mass_spread));
      EXPECT_TRUE(within(s.mount_mass, n.mount_mass, r.mass_spread));
      EXPECT_TRUE(within(s.link1_mass, n.link1_mass, r.mass_spread));
      EXPECT_TRUE(within(s.link2_mass, n.link2_mass, r.mass_spread));
      EXPECT_TRUE(within(s.link3_mass, n.link3_mass, r.mass_spread));
      EXPECT_TRUE(within(s.foot_mass, n.foot_mass, r.mass_spread));
      EXPECT_TRUE(within(s.servo_max_torque, n.servo_max_torque, r.servo_spread));
      EXPECT_TRUE(within(s.servo_max_speed, n.servo_max_speed, r.servo_spread));
      EXPECT_TRUE(within(s.velocity_filter_time_constant, n.velocity_filter_time_constant,
                         r.filter_spread));
      EXPECT_GE(s.ground_slope, 0);
      EXPECT_LE(s.ground_slope, r.max_slope);
      EXPECT_GE(s.ground_slope_direction, 0);
      EXPECT_LT(s.ground_slope_direction, 2 * M_PI);
      for (double o : s.joint_zero_offset) EXPECT_LE(std::abs(o), r.max_joint_offset);
      // What is not perturbed stays nominal.
      EXPECT_EQ(s.body_circumradius, n.body_circumradius);
      EXPECT_EQ(s.joint_limit, n.joint_limit);
      EXPECT_EQ(s.gravity, n.gravity);
    }
  }
}

TEST(Instance, TheSameNumberIsTheSameRobotOnAnyMachine) {
  // Pinned draws of instance 1: mt19937_64, the hand-made mapping and the IEEE arithmetic
  // (+, *, sqrt correctly rounded) are fully specified, so these hold on every machine.
  const RobotSpec a = sim::DrawInstance(1, RobotSpec{});
  const RobotSpec b = sim::DrawInstance(1, RobotSpec{});
  EXPECT_EQ(a.friction, b.friction);
  EXPECT_EQ(a.joint_zero_offset, b.joint_zero_offset);
  EXPECT_NE(sim::DrawInstance(2, RobotSpec{}).friction, a.friction);
  EXPECT_EQ(objective::FormatNumber(a.friction), "0.5729625657243556");
  EXPECT_EQ(objective::FormatNumber(a.ground_slope), "0.037971513041055574");
  EXPECT_EQ(objective::FormatNumber(a.joint_zero_offset[8]), "0.002041479376436768");
}

TEST(Instance, AWalkOnAnInstanceIsDeterministicAndDiffersFromTheNominal) {
  GaitSettings s = Fast();
  s.suite.instance = 5;
  const GaitProblem one(s), again(s), nominal(Fast());
  const auto e1 = one.Evaluate(Point(0.5)), e2 = again.Evaluate(Point(0.5));
  EXPECT_TRUE(SameBits(e1.value, e2.value));
  EXPECT_NE(e1.value, nominal.Evaluate(Point(0.5)).value);
  // Normalized by the nominal robot's manual gait.
  EXPECT_TRUE(SameBits(one.ManualWalk().distance_m, nominal.ManualWalk().distance_m));
  EXPECT_NE(one.Robot().friction, nominal.Robot().friction);
}

TEST(Instance, BadSuiteSettingsAreRefusedNamingTheKey) {
  auto problem = [](const std::string& key, const std::string& value) -> std::string {
    GaitSettings s;
    if (auto p = objective::ApplySetting(s, key, value)) return p->what();
    if (auto p = s.Validate()) return p->what();
    return "";
  };
  EXPECT_NE(problem("objective.robust", "median").find("objective.robust = 'median' is unknown"),
            std::string::npos);
  EXPECT_NE(problem("objective.robust", "cvar:1.5").find("objective.robust = 'cvar:1.5'"),
            std::string::npos);
  EXPECT_NE(problem("objective.robust", "cvar:0").find("(0, 1]"), std::string::npos);
  EXPECT_NE(problem("objective.instances", "0").find("objective.instances = '0' is out of range"),
            std::string::npos);
  EXPECT_NE(problem("objective.instance", "-1").find("objective.instance = '-1'"),
            std::string::npos);
  EXPECT_NE(problem("objective.instance_mass_spread", "1.2")
                .find("objective.instance_mass_spread = '1.2' is out of range: expected a number "
                      "in [0, 0.5]"),
            std::string::npos);
  EXPECT_NE(problem("objective.instance_max_slope", "1").find("non-physical"), std::string::npos);
  GaitSettings both;
  both.suite.instance = 2;
  both.suite.robust = objective::RobustMode::kMean;
  ASSERT_TRUE(both.Validate());
  EXPECT_NE(std::string(both.Validate()->what()).find("contradictory"), std::string::npos);
  EXPECT_EQ(both.Validate()->field(), "objective.instance");
  EXPECT_EQ(problem("objective.robust", "cvar:0.25"), "");
}

}  // namespace
}  // namespace gaitopt
