// gaitopt calibrate: a known answer recovered from simulated targets, the loss, the records,
// resume, and bad input refused with exit 2 and nothing written.
#include "experiments/calibrate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "objective/gait_encoding.hpp"
#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "objective/parse.hpp"
#include "sim/walk.hpp"

namespace {

namespace fs = std::filesystem;
namespace experiments = gaitopt::experiments;
namespace objective = gaitopt::objective;
using gaitopt::objective::InputError;
using gaitopt::testing_util::FreshDir;
using gaitopt::testing_util::RunGaitopt;
using gaitopt::testing_util::Slurp;
using gaitopt::testing_util::WriteTemp;

// The settings of the known answer: today's robot with a lower friction.
constexpr double kTrueFriction = 0.35;

// Targets made by simulating the manual and Table 2 gaits at sim.friction = kTrueFriction.
nlohmann::json SimulatedTargets() {
  objective::GaitSettings s;
  s.robot.friction = kTrueFriction;
  nlohmann::json gaits = nlohmann::json::array();
  for (const auto& [label, gait] :
       {std::pair{"manual", objective::ManualGait()},
        std::pair{"paper-optimized", objective::PaperOptimizedGait()}}) {
    const auto w = gaitopt::sim::SimulateWalk(s.robot, s.sim, gait);
    gaits.push_back({{"gait", label},
                     {"distance_m", {{"value", w.distance_m}, {"tolerance", 0.001}}},
                     {"sway_m", {{"value", w.sway_m}, {"tolerance", 0.003}}}});
  }
  // Made at the simulation's own step, so the step check is off: the known answer is exact.
  return {{"gaits", gaits},
          {"robot", {{"total_mass_kg", {{"min", 0.9}, {"max", 1.1}, {"tolerance", 0.05}}}}},
          {"step_check", false}};
}

// The settings of a --config file (a JSON object of numbers) on today's robot.
objective::GaitSettings SettingsOfConfig(const std::string& path) {
  objective::Settings kv;
  const auto config = nlohmann::json::parse(Slurp(path));
  for (const auto& [k, v] : config.items())
    kv.emplace_back(k, objective::FormatNumber(v.get<double>()));
  return objective::GaitSettingsFrom(kv, nullptr);
}

// The loss of `settings` against data/paper_targets.json, with its step check on or off.
double PaperLoss(const objective::GaitSettings& settings, bool step_check,
                 std::vector<std::string>* names = nullptr) {
  auto j =
      nlohmann::json::parse(Slurp(std::string(GAITOPT_SOURCE_DIR) + "/data/paper_targets.json"));
  if (!step_check) j["step_check"] = false;
  const experiments::Targets t = experiments::ParseTargets(j, "paper targets", ".");
  // sim.gravity is fitted over a range that holds today's 9.81, at its own position: x = Centre().
  const experiments::CalibrationProblem p(settings,
                                          {experiments::ParseFitParameter("sim.gravity:9:11")}, t);
  if (names) *names = p.MetricNames();
  const auto e = p.Evaluate(p.Centre());
  EXPECT_TRUE(e.failure.empty()) << e.failure;
  return e.value;
}

experiments::CalibrateSpec KnownAnswerSpec(const std::string& targets, const std::string& out) {
  experiments::CalibrateSpec spec;
  spec.targets_path = targets;
  // Starts from today's 0.5 (the box position of the default), not from the answer.
  spec.fit = {experiments::ParseFitParameter("sim.friction:0.2:1:log")};
  spec.budget = 40;
  spec.seed = 3;
  spec.threads = 2;
  spec.out = out;
  spec.command = {"calibrate_test"};
  return spec;
}

TEST(Calibrate, RecoversAKnownFrictionWithinFivePercentFromTodaysRobot) {
  const std::string targets = WriteTemp("known_targets.json", SimulatedTargets().dump());
  const std::string out = FreshDir("calib_known");
  const experiments::CalibrateOutcome o = experiments::RunCalibrate(KnownAnswerSpec(targets, out));
  ASSERT_EQ(o.fitted.size(), 1u);
  EXPECT_EQ(o.fitted[0].first, "sim.friction");
  EXPECT_NEAR(o.fitted[0].second, kTrueFriction, 0.05 * kTrueFriction);
  // Every quantity within about a tolerance (1 mm, 3 mm) of the truth.
  EXPECT_LT(o.result.best.value, 4.0);
  EXPECT_EQ(o.result.evaluations, 40);

  // The records: calibration.json loads as --config, fit.csv has one row per quantity.
  const auto calibration = nlohmann::json::parse(Slurp(out + "/calibration.json"));
  EXPECT_DOUBLE_EQ(calibration.at("sim.friction").get<double>(), o.fitted[0].second);
  const std::string csv = Slurp(out + "/fit.csv");
  EXPECT_EQ(csv.rfind("gait,quantity,target,tolerance,simulated,error,weight\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);  // header + 4 walk + 1 robot
  EXPECT_NE(csv.find("robot,total_mass_kg,0.9..1.1,0.05,0.97"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0,1\n"), std::string::npos) << csv;  // inside the bound: no error
  for (const char* f : {"trace.csv", "best.json", "run.json", "targets.json"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const std::string trace = Slurp(out + "/trace.csv");
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 41);

  // The same calibration again: already complete, nothing rerun or rewritten.
  const auto before = fs::last_write_time(out + "/fit.csv");
  const experiments::CalibrateOutcome again =
      experiments::RunCalibrate(KnownAnswerSpec(targets, out));
  EXPECT_TRUE(again.already_complete);
  EXPECT_EQ(again.calibration, calibration);
  EXPECT_EQ(fs::last_write_time(out + "/fit.csv"), before);
  // A different calibration into the same folder is refused.
  auto other = KnownAnswerSpec(targets, out);
  other.seed = 4;
  EXPECT_THROW(experiments::RunCalibrate(other), InputError);
}

TEST(Calibrate, LossIsTheWeightedSumOfSquaredErrorsInTolerances) {
  nlohmann::json j = {{"gaits",
                       {{{"gait", "manual"},
                         {"distance_m", {{"value", 0.05}, {"tolerance", 0.01}, {"weight", 2}}},
                         {"min_height_m", {{"min", 0.5}, {"tolerance", 0.1}}}}}},
                      {"robot", {{"standing_height_m", {{"max", 0.1}, {"tolerance", 0.01}}}}},
                      {"step_check", false}};
  const experiments::Targets t = experiments::ParseTargets(j, "targets", ".");
  objective::GaitSettings base;
  const experiments::CalibrationProblem p(
      base, {experiments::ParseFitParameter("sim.friction:0.4:0.6")}, t);
  EXPECT_DOUBLE_EQ(p.Centre()[0], 0.5);  // today's friction 0.5
  const auto e = p.Evaluate({0.5});
  ASSERT_EQ(e.metrics.size(), 3u);
  const double d = (e.metrics[0] - 0.05) / 0.01, h = (e.metrics[1] - 0.5) / 0.1,
               s = (base.robot.StandingHeight() - 0.1) / 0.01;
  EXPECT_DOUBLE_EQ(e.metrics[2], base.robot.StandingHeight());
  EXPECT_NEAR(e.value, 2 * d * d + h * h + s * s, 1e-9 * e.value);
  // A bound that holds costs nothing.
  EXPECT_EQ(t.gaits[0].quantities[1].Error(0.6), 0.0);
  EXPECT_DOUBLE_EQ(t.gaits[0].quantities[1].Error(0.3), -2.0);
}

TEST(Calibrate, StepCheckErrorIsZeroWhenTheStepsAgreeAndOneAtTheTolerance) {
  const objective::StepCheck check;  // dt/4, 5 %, floor 1 cm
  EXPECT_EQ(check.StepText(), "dt/4");
  EXPECT_EQ(check.Error(0.0933, 0.0933), 0.0);
  EXPECT_NEAR(check.Error(0.105, 0.1), 1.0, 1e-12);    // 5 % above the reference
  EXPECT_NEAR(check.Error(0.09, 0.1), -2.0, 1e-12);    // 10 % below
  EXPECT_NEAR(check.Error(0.0015, 0.001), 1.0, 1e-9);  // below the floor: 5 % of 1 cm
  EXPECT_DOUBLE_EQ(check.AbsoluteTolerance(-0.2), 0.01);
  EXPECT_TRUE(std::isnan(check.Error(0.1, std::nan(""))));
}

// The step check's term is the loss with it minus the loss without it. Today's robot agrees with
// itself at dt/4 within 3.2 % (four terms below 0.64^2 each); the robot of
// data/robot_calibrated.json walks the manual gait 9.1 cm at dt and -17.5 cm at dt/4 (a step-size
// artifact), which costs
// ((9.1 + 17.5) / 17.5 / 5 %)^2 = 900 on the manual distance alone.
TEST(Calibrate, StepCheckTermIsSmallOnAStepIndependentRobotAndLargeOnTheArtifactRobot) {
  const objective::GaitSettings today =
      SettingsOfConfig(std::string(GAITOPT_SOURCE_DIR) + "/data/robot_ax12a.json");
  std::vector<std::string> names;
  const double today_term = PaperLoss(today, true, &names) - PaperLoss(today, false);
  EXPECT_GE(today_term, 0.0);
  EXPECT_LT(today_term, 4 * 0.64 * 0.64);
  EXPECT_NE(std::find(names.begin(), names.end(), "manual.distance_m@dt/4"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "paper-optimized.sway_m@dt"), names.end());

  const objective::GaitSettings artifact =
      SettingsOfConfig(std::string(GAITOPT_SOURCE_DIR) + "/data/robot_calibrated.json");
  const double artifact_term = PaperLoss(artifact, true) - PaperLoss(artifact, false);
  EXPECT_GT(artifact_term, 500.0);
}

TEST(Calibrate, RatiosAreToTheManualGaitWalkedUnderTheSameSettings) {
  const nlohmann::json j = {
      {"gaits",
       {{{"gait", "paper-optimized"},
         {"distance_ratio", {{"value", 2.2}, {"tolerance", 0.2}}},
         {"sway_ratio", {{"max", 1}, {"tolerance", 0.1}}}},
        {{"gait", "manual"}, {"distance_m", {{"value", 0.086}, {"tolerance", 0.01}}}}}},
      {"step_check", false}};
  const experiments::CalibrationProblem p(objective::GaitSettings{},
                                          {experiments::ParseFitParameter("sim.friction:0.4:0.6")},
                                          experiments::ParseTargets(j, "t", "."));
  const auto e = p.Evaluate({0.5});
  const objective::GaitSettings s;
  const auto m = gaitopt::sim::SimulateWalk(s.robot, s.sim, objective::ManualGait());
  const auto t2 = gaitopt::sim::SimulateWalk(s.robot, s.sim, objective::PaperOptimizedGait());
  ASSERT_EQ(e.metrics.size(), 4u);  // two ratios, the manual distance, Table 2's fitness
  EXPECT_DOUBLE_EQ(e.metrics[0], t2.distance_m / m.distance_m);
  EXPECT_DOUBLE_EQ(e.metrics[1], t2.sway_m / m.sway_m);
  EXPECT_DOUBLE_EQ(e.metrics[2], m.distance_m);
  const double d = (e.metrics[0] - 2.2) / 0.2, sw = std::max(0.0, e.metrics[1] - 1) / 0.1,
               md = (e.metrics[2] - 0.086) / 0.01;
  EXPECT_NEAR(e.value, d * d + sw * sw + md * md, 1e-9 * e.value);
}

TEST(Calibrate, LogRangesMapTheUnitIntervalGeometrically) {
  const auto p = experiments::ParseFitParameter("sim.contact_stiffness:1e4:1e6:log");
  EXPECT_TRUE(p.log);
  EXPECT_DOUBLE_EQ(p.At(0), 1e4);
  EXPECT_NEAR(p.At(0.5), 1e5, 1e-6);
  EXPECT_DOUBLE_EQ(p.At(1), 1e6);
  EXPECT_NEAR(p.Position(1e5), 0.5, 1e-12);
}

TEST(Calibrate, BadFitParametersAreRefusedByName) {
  EXPECT_THROW(experiments::ParseFitParameter("sim.frictio:0.1:1"), InputError);
  EXPECT_THROW(experiments::ParseFitParameter("sim.solver:0:1"), InputError);
  EXPECT_THROW(experiments::ParseFitParameter("sim.cycles:1:3"), InputError);
  EXPECT_THROW(experiments::ParseFitParameter("objective.k_du:1:3"), InputError);
  EXPECT_THROW(experiments::ParseFitParameter("sim.friction:0.5:0.5"), InputError);
  EXPECT_THROW(experiments::ParseFitParameter("sim.friction:0:1:log"), InputError);
  EXPECT_THROW(experiments::ParseFitParameter("sim.friction:0.1"), InputError);
  EXPECT_THROW(experiments::ParseFitParameter("sim.friction:a:1"), InputError);
  try {
    experiments::ParseFitParameter("sim.friction:0.8:0.2");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is empty: expected lo < hi"), std::string::npos);
  }
  // A range end the robot cannot have.
  const experiments::Targets t = experiments::ParseTargets(
      {{"gaits", {{{"gait", "manual"}, {"distance_m", {{"value", 0.1}, {"tolerance", 0.01}}}}}}},
      "t", ".");
  EXPECT_THROW(
      experiments::CalibrationProblem(objective::GaitSettings{},
                                      {experiments::ParseFitParameter("sim.friction:-1:1")}, t),
      InputError);
}

TEST(Calibrate, BadTargetsAreRefusedByName) {
  auto refused = [](const nlohmann::json& j, const std::string& words) {
    try {
      experiments::ParseTargets(j, "t", ".");
      ADD_FAILURE() << j.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused({{"gaits", nlohmann::json::array()}}, "is empty");
  refused({{"gait", "manual"}}, "must be a JSON object with a list \"gaits\"");
  refused({{"gaits", {{{"gait", "walk"}, {"distance_m", {{"value", 1}, {"tolerance", 1}}}}}}},
          "neither manual, paper-optimized nor a readable genome file");
  refused({{"gaits", {{{"gait", "manual"}, {"speed", {{"value", 1}, {"tolerance", 1}}}}}}},
          "unknown quantity 'speed'");
  refused({{"gaits", {{{"gait", "manual"}, {"distance_m", {{"value", 1}}}}}}}, "no tolerance");
  refused({{"gaits", {{{"gait", "manual"}, {"distance_m", {{"value", 1}, {"tolerance", 0}}}}}}},
          "expected > 0");
  refused(
      {{"gaits", {{{"gait", "manual"}, {"sway_m", {{"min", 2}, {"max", 1}, {"tolerance", 1}}}}}}},
      "min 2 >= max 1");
  refused({{"gaits", {{{"gait", "manual"}}}}}, "measures nothing");
  refused({{"gaits", {{{"gait", "manual"}, {"sway_m", {{"value", "x"}, {"tolerance", 1}}}}}}},
          "expected a finite number");
  const nlohmann::json manual = {
      {{"gait", "manual"}, {"distance_m", {{"value", 1}, {"tolerance", 1}}}}};
  refused({{"gaits", {{{"gait", "manual"}, {"sway_ratio", {{"value", 1}, {"tolerance", 1}}}}}}},
          "ratio to itself is 1");
  refused({{"gaits",
            {{{"gait", "paper-optimized"}, {"distance_ratio", {{"value", 2}, {"tolerance", 1}}}}}}},
          "gaits[0].distance_ratio is relative to the manual gait");
  refused({{"gaits", manual}, {"step_check", {{"divisor", 1}}}},
          "step_check.divisor = 1 is invalid: expected an integer in [2, 16]");
  refused({{"gaits", manual}, {"step_check", {{"divisor", 2.5}}}}, "step_check.divisor = 2.5");
  refused({{"gaits", manual}, {"step_check", {{"tolerance", 0}}}},
          "step_check.tolerance = 0 is invalid: expected a fraction in (0, 1]");
  refused({{"gaits", manual}, {"step_check", {{"weight", -1}}}}, "step_check.weight = -1");
  refused({{"gaits", manual}, {"step_check", {{"floor_m", 0}}}}, "step_check.floor_m = 0");
  refused({{"gaits", manual}, {"step_check", {{"divisr", 4}}}}, "unknown field 'divisr'");
  refused({{"gaits", manual}, {"step_check", "on"}}, "step_check = \"on\" is invalid");
}

TEST(Calibrate, StepCheckDefaultsOnAndIsConfigurable) {
  const nlohmann::json manual = {
      {{"gait", "manual"}, {"distance_m", {{"value", 1}, {"tolerance", 1}}}}};
  const auto fallback = experiments::ParseTargets({{"gaits", manual}}, "t", ".").step_check;
  EXPECT_TRUE(fallback.enabled);
  EXPECT_EQ(fallback.divisor, 4);
  EXPECT_DOUBLE_EQ(fallback.tolerance, 0.05);
  const auto set =
      experiments::ParseTargets(
          {{"gaits", manual}, {"step_check", {{"divisor", 8}, {"tolerance", 0.1}, {"weight", 2}}}},
          "t", ".")
          .step_check;
  EXPECT_EQ(set.divisor, 8);
  EXPECT_DOUBLE_EQ(set.tolerance, 0.1);
  EXPECT_DOUBLE_EQ(set.weight, 2);
  EXPECT_FALSE(experiments::ParseTargets({{"gaits", manual}, {"step_check", false}}, "t", ".")
                   .step_check.enabled);
  // A reference step below the smallest step the simulation allows is refused.
  objective::GaitSettings fine;
  fine.sim.dt = 2e-5;
  fine.sim.control_period = 2e-5;
  EXPECT_THROW(
      experiments::CalibrationProblem(fine, {experiments::ParseFitParameter("sim.friction:0.2:1")},
                                      experiments::ParseTargets({{"gaits", manual}}, "t", ".")),
      InputError);
}

// With the step check on, fit.csv has one row per gait and checked quantity (the value at dt
// against the one at dt/4) and calibration_spec.json records the check.
TEST(Calibrate, StepCheckIsRecordedInFitCsvAndTheSpec) {
  const nlohmann::json targets = {
      {"gaits", {{{"gait", "manual"}, {"distance_m", {{"value", 0.09}, {"tolerance", 0.01}}}}}},
      {"step_check", {{"divisor", 4}, {"tolerance", 0.05}}}};
  experiments::CalibrateSpec spec =
      KnownAnswerSpec(WriteTemp("step_targets.json", targets.dump()), FreshDir("calib_step"));
  spec.fit = {experiments::ParseFitParameter("sim.friction:0.45:0.55")};
  spec.budget = 2;
  const experiments::CalibrateOutcome o = experiments::RunCalibrate(spec);
  ASSERT_EQ(o.rows.size(), 3u);
  EXPECT_EQ(o.rows[1].quantity, "distance_m@dt/4");
  EXPECT_EQ(o.rows[2].quantity, "sway_m@dt/4");
  for (const auto& r : {o.rows[1], o.rows[2]}) {
    EXPECT_NEAR(r.error, (r.simulated - std::stod(r.target)) / r.tolerance, 1e-6) << r.quantity;
    EXPECT_NEAR(r.tolerance, 0.05 * std::max(std::abs(std::stod(r.target)), 0.01), 1e-9);
  }
  // The loss is the three rows' weighted squared errors.
  double loss = 0;
  for (const auto& r : o.rows) loss += r.weight * r.error * r.error;
  EXPECT_NEAR(o.result.best.value, loss, 1e-6 * loss);
  const std::string csv = Slurp(spec.out + "/fit.csv");
  EXPECT_NE(csv.find("\nmanual,distance_m@dt/4,"), std::string::npos) << csv;
  const auto recorded = nlohmann::json::parse(Slurp(spec.out + "/calibration_spec.json"));
  EXPECT_EQ(recorded.at("step_check").at("divisor"), 4);
}

TEST(Calibrate, SettingsSplitIntoFixedRobotSettingsAndOptimizerOptionsInOrder) {
  const auto split = experiments::SplitCalibrationSettings({{"sim.friction", "0.4"},
                                                            {"cmaes.sigma0", "0.2"},
                                                            {"objective.angle_range", "0.2"},
                                                            {"chain.split", "0.5"}});
  const objective::Settings fixed = {{"sim.friction", "0.4"}, {"objective.angle_range", "0.2"}};
  const objective::Settings options = {{"cmaes.sigma0", "0.2"}, {"chain.split", "0.5"}};
  EXPECT_EQ(split.fixed, fixed);
  EXPECT_EQ(split.optimizer_settings, options);
}

TEST(CalibrateCli, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const std::string good = std::string(GAITOPT_SOURCE_DIR) + "/data/paper_targets.json";
  const std::string bad_json = WriteTemp("bad_targets.json", "{\"gaits\": [");
  const std::string bad_step = WriteTemp(
      "bad_step_targets.json",
      "{\"gaits\": [{\"gait\": \"manual\", \"distance_m\": {\"value\": 0.1, \"tolerance\": "
      "0.01}}], \"step_check\": {\"divisor\": 0.5}}");
  const std::string out = FreshDir("calib_cli_bad");
  struct Case {
    std::string args, words;
  };
  for (const Case& c : std::vector<Case>{
           {"--targets " + bad_json + " --fit sim.friction:0.2:1", "is not valid JSON"},
           {"--targets /nonexistent.json --fit sim.friction:0.2:1", "cannot be read"},
           {"--targets " + good + " --fit sim.nope:0.2:1", "unknown setting 'sim.nope'"},
           {"--targets " + good + " --fit sim.friction:1:0.2", "is empty"},
           {"--targets " + good + " --fit sim.friction:0.2:1 --set sim.dt=-1", "sim.dt"},
           {"--targets " + good + " --fit sim.friction:0.2:1 --optimizer nope", "nope"},
           {"--targets " + bad_step + " --fit sim.friction:0.2:1",
            "step_check.divisor = 0.5 is invalid"},
       }) {
    const auto o = RunGaitopt("calibrate " + c.args + " --budget 5 --out " + out);
    EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.err;
    EXPECT_NE(o.err.find(c.words), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

TEST(CalibrateCli, ShippedPaperTargetsParse) {
  const experiments::Targets t =
      experiments::ReadTargets(std::string(GAITOPT_SOURCE_DIR) + "/data/paper_targets.json");
  ASSERT_EQ(t.gaits.size(), 2u);
  EXPECT_EQ(t.gaits[0].label, "manual");
  EXPECT_EQ(t.gaits[1].label, "paper-optimized");
  EXPECT_EQ(t.gaits[1].quantities.size(), 5u);  // distance, sway, height and the two ratios
  EXPECT_EQ(t.robot.size(), 2u);
  EXPECT_TRUE(t.step_check.enabled);
  EXPECT_EQ(t.step_check.divisor, 4);
  const experiments::Targets v = experiments::ReadTargets(std::string(GAITOPT_SOURCE_DIR) +
                                                          "/data/paper_targets_sway_ratio.json");
  for (const auto& g : v.gaits) {
    for (const auto& q : g.quantities) EXPECT_EQ(q.weight, q.name == "sway_m" ? 0.0 : 1.0);
  }
  EXPECT_DOUBLE_EQ(v.step_check.tolerance, 0.03);
}

}  // namespace
