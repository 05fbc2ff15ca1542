// The default robot (sim/spec.hpp) against the paper's measurements (section 6): the rules a
// robot must meet to be the default, asserted on whatever robot is the default; and
// data/robot_ax12a.json, a complete --config of the previous default robot.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "objective/gait_encoding.hpp"
#include "objective/gait_problem.hpp"
#include "objective/gait_settings.hpp"
#include "objective/objective_factory.hpp"
#include "objective/parse.hpp"
#include "sim/walk.hpp"

namespace gaitopt {
namespace {

struct PaperGaits {
  sim::WalkResult manual, table2;
  double table2_fitness = 0;
};

PaperGaits WalkPaperGaits(const objective::GaitSettings& s) {
  PaperGaits g;
  g.manual = sim::SimulateWalk(s.robot, s.sim, objective::ManualGait());
  g.table2 = sim::SimulateWalk(s.robot, s.sim, objective::PaperOptimizedGait());
  EXPECT_EQ(g.manual.failure, sim::Failure::kNone) << g.manual.failure_reason;
  EXPECT_EQ(g.table2.failure, sim::Failure::kNone) << g.table2.failure_reason;
  // Eqs. (2)-(4), normalized by the manual gait under the same settings.
  g.table2_fitness = objective::Fitness(
      objective::DistanceFitness(g.table2.distance_m, g.manual.distance_m, s.fitness),
      objective::SwayFitness(g.table2.sway_m, g.manual.sway_m, s.fitness), s.fitness);
  std::printf("manual %.4f m / sway %.4f m, Table 2 %.4f m / sway %.4f m, fitness %.4f\n",
              g.manual.distance_m, g.manual.sway_m, g.table2.distance_m, g.table2.sway_m,
              g.table2_fitness);
  return g;
}

// The adoption rules (docs/calibration.md; the step-size rule is also
// tests/sim/sim_accuracy_test.cpp, the fused/jointed rule tests/sim/model_test.cpp), each true when
// it holds: the manual gait walks the paper's 8.6 cm within 25 %; Table 2 walks at least 1.8 times
// as far with less sway, so it beats the manual gait (fitness > 0.2, the manual gait's own value
// by eqs. (2)-(4)); both bodies stay above 15 cm; and both gaits' distance and sway agree within
// 5 % with the exact solver at dt/4.
struct AdoptionRules {
  bool manual_distance = false, distance_ratio = false, sway_ratio = false, fitness = false,
       height = false, step = false;
};

AdoptionRules CheckAdoptionRules(const objective::GaitSettings& s) {
  const PaperGaits g = WalkPaperGaits(s);
  objective::GaitSettings fine = s;
  fine.sim.solver = sim::Solver::kExact;
  fine.sim.dt = s.sim.dt / 4;
  const PaperGaits f = WalkPaperGaits(fine);
  auto within5 = [](double a, double b) { return std::abs(a - b) < 0.05 * std::abs(b); };
  AdoptionRules r;
  r.manual_distance = std::abs(g.manual.distance_m - 0.086) <= 0.25 * 0.086;
  r.distance_ratio = g.table2.distance_m >= 1.8 * g.manual.distance_m;
  r.sway_ratio = g.table2.sway_m < g.manual.sway_m;
  r.fitness = g.table2_fitness > 0.2;
  r.height = g.manual.min_height_m >= 0.15 && g.table2.min_height_m >= 0.15 && !g.manual.flipped &&
             !g.table2.flipped;
  r.step = within5(g.manual.distance_m, f.manual.distance_m) &&
           within5(g.manual.sway_m, f.manual.sway_m) &&
           within5(g.table2.distance_m, f.table2.distance_m) &&
           within5(g.table2.sway_m, f.table2.sway_m);
  return r;
}

// The acceptance rule of a default robot. Disabled while no calibrated robot meets all the rules
// (docs/calibration.md: every run and the closest one); enable it with the robot that does.
TEST(DefaultRobot, DISABLED_ReproducesThePaperDirectionTable2BeatsTable1) {
  const AdoptionRules r = CheckAdoptionRules(objective::GaitSettings{});
  EXPECT_TRUE(r.manual_distance);
  EXPECT_TRUE(r.distance_ratio);
  EXPECT_TRUE(r.sway_ratio);
  EXPECT_TRUE(r.fitness);
  EXPECT_TRUE(r.height);
  EXPECT_TRUE(r.step);
}

// Where the default robot stands against the rules today: it walks the manual gait like the
// paper's robot and holds at dt/4, but Table 2 neither walks 1.8 times as far (1.06) nor sways
// less (1.22 times the manual gait's), so it does not beat the manual gait (0.171). A default that
// changes this fails here: then enable the test above (or say why not).
TEST(DefaultRobot, MeetsTheStepAndDistanceRulesButNotThePaperDirection) {
  const AdoptionRules r = CheckAdoptionRules(objective::GaitSettings{});
  EXPECT_TRUE(r.manual_distance);
  EXPECT_TRUE(r.height);
  EXPECT_TRUE(r.step);
  EXPECT_FALSE(r.distance_ratio);
  EXPECT_FALSE(r.sway_ratio);
  EXPECT_FALSE(r.fitness);
}

// The paper's robot: about 1 kg, about 20 cm high (section 2).
TEST(DefaultRobot, WeighsAboutOneKilogramAndStandsAboutTwentyCentimetres) {
  const sim::RobotSpec robot;
  EXPECT_NEAR(robot.TotalMass(), 1.0, 0.15);
  EXPECT_NEAR(robot.StandingHeight(), 0.20, 0.02);
}

objective::Settings ConfigFile(const std::string& name) {
  std::ifstream in(std::string(GAITOPT_SOURCE_DIR) + "/data/" + name);
  objective::Settings kv;
  const auto config = nlohmann::json::parse(in);
  for (const auto& [k, v] : config.items())
    kv.emplace_back(k, objective::FormatNumber(v.get<double>()));
  return kv;
}

// Every sim.* setting that describes the robot, the ground or the gait's timing (all but how the
// walk is stepped and measured) is in data/robot_ax12a.json, so it rebuilds that robot on top of
// any default; and it is the robot that walked the manual gait 9.33 cm with 15.1 cm of sway and
// Table 2 9.88 cm with 18.4 cm (fitness 0.171), the numbers the README quotes for it.
TEST(RobotAx12a, IsACompleteConfigOfThePreviousDefaultRobot) {
  const objective::Settings kv = ConfigFile("robot_ax12a.json");
  std::set<std::string> keys;
  for (const auto& [k, v] : kv) keys.insert(k);
  const std::set<std::string> stepping = {"sim.dt",
                                          "sim.control_period",
                                          "sim.solver",
                                          "sim.model",
                                          "sim.quickstep_iterations",
                                          "sim.quickstep_sor",
                                          "sim.cycles",
                                          "sim.flip_tilt"};
  for (const auto& k : objective::SettingKeys()) {
    if (k.key.rfind("sim.", 0) != 0 || stepping.count(k.key)) continue;
    EXPECT_TRUE(keys.count(k.key)) << k.key << " is missing from data/robot_ax12a.json";
  }
  const PaperGaits g = WalkPaperGaits(objective::GaitSettingsFrom(kv, nullptr));
  EXPECT_NEAR(g.manual.distance_m, 0.0933, 0.0005);
  EXPECT_NEAR(g.manual.sway_m, 0.151, 0.001);
  EXPECT_NEAR(g.table2.distance_m, 0.0988, 0.0005);
  EXPECT_NEAR(g.table2.sway_m, 0.184, 0.001);
  EXPECT_NEAR(g.table2_fitness, 0.171, 0.001);
}

}  // namespace
}  // namespace gaitopt
