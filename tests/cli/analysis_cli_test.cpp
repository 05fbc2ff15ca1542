// sweep, sensitivity and replay through the CLI.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using gaitopt::testing_util::ExpectUsageError;
using gaitopt::testing_util::FreshDir;
using gaitopt::testing_util::Outcome;
using gaitopt::testing_util::RunGaitopt;
using gaitopt::testing_util::Slurp;

void ExpectPngs(const std::string& dir, std::initializer_list<const char*> names) {
  for (const char* png : names) {
    ASSERT_TRUE(fs::exists(dir + "/" + png)) << png;
    EXPECT_EQ(Slurp(dir + "/" + png).substr(1, 3), "PNG") << png;
  }
}

TEST(CliSweep, TwoValueSweepWritesSweepCsvWithBothValuesAndPlots) {
  const std::string dir = FreshDir("sweep");
  const Outcome o = RunGaitopt(
      "sweep --param cmaes.sigma0 --values 0.1,0.4 --optimizers cmaes,random "
      "--objective sphere --dim 3 --budget 60 --seeds 2 --quiet --out " +
      dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string csv = Slurp(dir + "/sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "value,optimizer,runs,median,iqr,q25,q75,min,max");
  EXPECT_NE(csv.find("\n0.1,cmaes,2,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0.4,cmaes,2,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0.4,random,2,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(dir + "/1_0.1/manifest.json"));
  EXPECT_TRUE(fs::exists(dir + "/2_0.4/summary.csv"));
  // Random search ignores cmaes.sigma0: its rows are identical for both values.
  const auto row = [&](const std::string& v) {
    const auto at = csv.find("\n" + v + ",random,");
    const auto start = csv.find(",random,", at);
    return csv.substr(start, csv.find('\n', at + 1) - start);
  };
  EXPECT_EQ(row("0.1"), row("0.4"));
  ASSERT_EQ(RunGaitopt("plot " + dir).exit_code, 0);
  ExpectPngs(dir, {"sweep.png"});
}

TEST(CliSweep, RangeOfASimulationSettingResolvesEveryValue) {
  const std::string dir = FreshDir("range");
  const Outcome o = RunGaitopt(
      "sweep --param sim.step_time --range 0.1:0.15:2 --optimizers random --budget 4 "
      "--seeds 1 --quiet --set sim.settle_time=0.1 --out " +
      dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto manifest = nlohmann::json::parse(Slurp(dir + "/2_0.15/manifest.json"));
  EXPECT_EQ(manifest["config"]["objective_settings"]["sim.step_time"], "0.15");
}

TEST(CliSweep, BadKeysAndValuesAreRefused) {
  const std::string dir = FreshDir("badsweep");
  const std::string tail = " --objective sphere --dim 2 --budget 10 --seeds 1 --quiet --out " + dir;
  Outcome o = RunGaitopt("sweep --param sim.nothing --values 1,2" + tail);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("sim.friction"), std::string::npos) << o.err;  // lists the valid keys
  o = RunGaitopt("sweep --param ssga.pmutation --values 0.1,1.5 --optimizers ssga" + tail);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("'1.5' is out of range"), std::string::npos) << o.err;
  o = RunGaitopt("sweep --param ssga.pmutation --values 0.1,,0.2 --optimizers ssga" + tail);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("empty item"), std::string::npos) << o.err;
  o = RunGaitopt("sweep --param ssga.pmutation --range 0.1:0.2 --optimizers ssga" + tail);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("a:b:n"), std::string::npos) << o.err;
  o = RunGaitopt("sweep --param cmaes.sigma0 --values 0.1,0.2 --optimizers ssga" + tail);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir));
}
TEST(CliSweep, SweepValuesErrorsNameTheFlag) {
  const Outcome o = RunGaitopt(
      "sweep --param random.batch --values 2,2 --objective sphere --dim 2 --optimizers random "
      "--budget 6 --seeds 1 --quiet --out " +
      FreshDir("sweep_flag"));
  ExpectUsageError(o, "--values lists '2' twice");
}
TEST(CliSweep, SweepFreshStartsNextToAnotherSweepAndTheRefusalNamesOldAndNewValues) {
  const std::string dir = FreshDir("sweep_fresh");
  const std::string tail =
      " --objective sphere --dim 2 --optimizers random --budget 6 --seeds 1 --quiet --out " + dir;
  ASSERT_EQ(RunGaitopt("sweep --param random.batch --values 1,2" + tail).exit_code, 0);
  const Outcome refused = RunGaitopt("sweep --param random.batch --values 1,3" + tail);
  ExpectUsageError(refused, "values was [\"1\",\"2\"], now [\"1\",\"3\"]");
  const Outcome fresh = RunGaitopt("sweep --param random.batch --values 1,3 --fresh" + tail);
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  EXPECT_TRUE(fs::exists(dir + ".1/sweep.csv"));
  EXPECT_TRUE(fs::exists(dir + ".1/2_3/manifest.json"));
  EXPECT_EQ(nlohmann::json::parse(Slurp(dir + "/sweep.json"))["values"],
            nlohmann::json({"1", "2"}));  // the old sweep untouched
}
TEST(CliSweep, SweepValuesAreTrimmedAndDuplicatesRefused) {
  const std::string dir = FreshDir("sweep_values");
  const std::string tail =
      " --objective sphere --dim 2 --optimizers random --budget 4 --seeds 1 --quiet --out " + dir;
  ExpectUsageError(RunGaitopt("sweep --param random.batch --values '1, 2,1'" + tail),
                   "--values lists '1' twice");
  EXPECT_FALSE(fs::exists(dir));
  ASSERT_EQ(RunGaitopt("sweep --param random.batch --values '1, 2'" + tail).exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(Slurp(dir + "/sweep.json"))["values"],
            nlohmann::json({"1", "2"}));
  EXPECT_TRUE(fs::exists(dir + "/2_2/manifest.json"));
}

TEST(CliReplay, ManualGaitEndsWhereEvaluateSaysToTheLastBit) {
  const std::string dir = FreshDir("replay");
  ASSERT_EQ(RunGaitopt("replay --manual --out " + dir).exit_code, 0);
  const auto replay = nlohmann::json::parse(Slurp(dir + "/replay.json"));
  const Outcome e = RunGaitopt("evaluate --manual --json");
  ASSERT_EQ(e.exit_code, 0);
  const auto eval = nlohmann::json::parse(e.out);
  EXPECT_EQ(replay["distance_m"].get<double>(), eval["distance_m"].get<double>());
  EXPECT_EQ(replay["sway_m"].get<double>(), eval["sway_m"].get<double>());
  const std::string traj = Slurp(dir + "/trajectory.csv");
  EXPECT_EQ(traj.substr(0, 27), "time_s,step,torso.x,torso.y");
  EXPECT_NE(traj.find("joint9.target,joint9.angle\n"), std::string::npos);
  const std::string steps = Slurp(dir + "/steps.csv");
  EXPECT_EQ(std::count(steps.begin(), steps.end(), '\n'), 17);  // header + 16 steps
  ASSERT_EQ(RunGaitopt("plot " + dir).exit_code, 0);
  ExpectPngs(dir, {"gait.png", "path.png", "joints.png"});
}

TEST(CliReplay, MissingGenomeOrRunFolderIsRefused) {
  Outcome o = RunGaitopt("replay --genome /nonexistent.json --out " + FreshDir("r1"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("/nonexistent.json"), std::string::npos);
  o = RunGaitopt("replay --run /nonexistent_run --out " + FreshDir("r2"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("--run '/nonexistent_run' does not exist: expected a run folder"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(o.err.find("best.json"), std::string::npos) << o.err;
  // An existing folder without a run's files is told apart from a missing one.
  const std::string empty = FreshDir("r3");
  std::filesystem::create_directories(empty);
  o = RunGaitopt("sensitivity --run " + empty + " --method oat --params ks --out " +
                 FreshDir("r4"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("holds no best.json: expected a run folder"), std::string::npos) << o.err;
}

// Reads a PNG's tEXt chunks (keyword -> text); matplotlib writes its metadata there.
std::map<std::string, std::string> PngText(const std::string& path) {
  const std::string png = Slurp(path);
  std::map<std::string, std::string> text;
  size_t at = 8;  // signature
  while (at + 12 <= png.size()) {
    const auto byte = [&](size_t i) { return static_cast<unsigned char>(png[i]); };
    const size_t length = (size_t{byte(at)} << 24) | (size_t{byte(at + 1)} << 16) |
                          (size_t{byte(at + 2)} << 8) | byte(at + 3);
    const std::string type = png.substr(at + 4, 4);
    if (type == "tEXt") {
      const std::string data = png.substr(at + 8, length);
      const size_t nul = data.find('\0');
      if (nul != std::string::npos) text[data.substr(0, nul)] = data.substr(nul + 1);
    }
    at += 12 + length;
  }
  return text;
}

TEST(CliReplay, MultiCycleGaitFigureTitlesTheCycleItDrawsAndTheWholeWalk) {
  const std::string dir = FreshDir("replay_cycles");
  ASSERT_EQ(RunGaitopt("replay --manual --set sim.cycles=2 --out " + dir).exit_code, 0);
  const auto replay = nlohmann::json::parse(Slurp(dir + "/replay.json"));
  ASSERT_EQ(RunGaitopt("plot " + dir).exit_code, 0);
  const auto text = PngText(dir + "/gait.png");
  ASSERT_EQ(text.count("Title"), 1u);
  const std::string& title = text.at("Title");
  EXPECT_EQ(text.at("Description"), "panels: steps 1-16 of 32");
  char whole[96];
  std::snprintf(whole, sizeof whole, "whole walk of 32 steps: distance %.1f cm",
                100 * replay["distance_m"].get<double>());
  EXPECT_NE(title.find("first of 2 cycles drawn (steps 1-16): distance "), std::string::npos)
      << title;
  EXPECT_NE(title.find(whole), std::string::npos) << title;
  // One cycle: the title's distance is the walk's, which the 16 panels cover.
  const std::string one = FreshDir("replay_one");
  ASSERT_EQ(RunGaitopt("replay --manual --out " + one).exit_code, 0);
  ASSERT_EQ(RunGaitopt("plot " + one).exit_code, 0);
  EXPECT_EQ(PngText(one + "/gait.png").at("Description"), "panels: steps 1-16 of 16");
}

TEST(CliSensitivity, OatOnTheGaitNamesParametersAndPlots) {
  const std::string dir = FreshDir("oat");
  const Outcome o = RunGaitopt(
      "sensitivity --manual --method oat --params ks,step3.joint5 --points 3 --threads 2 "
      "--set sim.step_time=0.1 --set sim.settle_time=0.1 --out " +
      dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string csv = Slurp(dir + "/sensitivity.csv");
  EXPECT_NE(csv.find("\nks,0,0.5,0.2"), std::string::npos) << csv;  // the manual gait itself
  EXPECT_NE(csv.find("\nstep3.joint5,24,1,"), std::string::npos) << csv;
  ASSERT_EQ(RunGaitopt("plot " + dir).exit_code, 0);
  ExpectPngs(dir, {"sensitivity_heatmap.png", "sensitivity_ranking.png"});
}

TEST(CliSensitivity, MorrisWritesEffectsAndPlots) {
  const std::string dir = FreshDir("morris");
  const Outcome o = RunGaitopt(
      "sensitivity --objective ellipsoid --dim 4 --method morris --trajectories 6 --out " + dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string csv = Slurp(dir + "/morris.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "parameter,index,mu_star,mu,sigma");
  ASSERT_EQ(RunGaitopt("plot " + dir).exit_code, 0);
  ExpectPngs(dir, {"morris.png"});
  const Outcome bad = RunGaitopt("sensitivity --objective sphere --method oat --params x99 --out " +
                                 FreshDir("bad"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("x99"), std::string::npos);
}

}  // namespace
