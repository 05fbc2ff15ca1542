// The two-objective gait (gait2): its objective vector, penalty and reference point, a
// multi-objective campaign's records through the CLI, and the refusals of the wrong kind.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "objective/gait2_problem.hpp"
#include "objective/gait_encoding.hpp"
#include "objective/objective_factory.hpp"

namespace gaitopt {
namespace {

using testing_util::FreshDir;
using testing_util::RunGaitopt;
using testing_util::Slurp;

const char* kFastGait = " --set sim.step_time=0.1 --set sim.settle_time=0.1";

objective::GaitSettings FastSettings() {
  return objective::GaitSettingsFrom({{"sim.step_time", "0.1"}, {"sim.settle_time", "0.1"}},
                                     nullptr);
}

TEST(Gait2, EvaluationCarriesDistanceAndSwayAndTheGaitsFitnessUnchanged) {
  const objective::GaitSettings settings = FastSettings();
  const objective::Gait2Problem two(settings);
  const objective::GaitProblem one(settings);
  EXPECT_EQ(two.NumObjectives(), 2);
  EXPECT_EQ(one.NumObjectives(), 1);
  EXPECT_EQ(two.ObjectiveNames(), (std::vector<std::string>{"distance_m", "sway_m"}));
  const std::vector<double> x = objective::ManualGenome(settings.encoding);
  const objective::Evaluation a = two.Evaluate(x), b = one.Evaluate(x);
  EXPECT_EQ(a.value, b.value);  // the eq. (2) fitness, bit for bit
  EXPECT_EQ(a.metrics, b.metrics);
  EXPECT_TRUE(b.objectives.empty());
  ASSERT_EQ(a.objectives.size(), 2u);
  EXPECT_EQ(a.objectives[0], two.ManualWalk().distance_m);
  EXPECT_EQ(a.objectives[1], two.ManualWalk().sway_m);
  EXPECT_EQ(a.penalized_objectives, a.objectives);  // feasible: no penalty
  EXPECT_EQ(two.ReferencePoint(),
            (std::vector<double>{0.0, settings.fitness.k_su * two.ManualWalk().sway_m}));
}

TEST(Gait2, InfeasibleGaitsArePenalizedOnBothObjectivesPerMetreOfViolation) {
  const objective::Gait2Problem problem(FastSettings());
  for (double v : {0.0, 1.0}) {  // the box corners: crouched or flailing gaits
    const objective::Evaluation e = problem.Evaluate(std::vector<double>(65, v));
    if (e.feasible) continue;
    ASSERT_EQ(e.penalized_objectives.size(), 2u);
    if (!e.failure.empty()) {
      EXPECT_EQ(e.penalized_objectives, (std::vector<double>{-100.0, 100.0}));
      continue;
    }
    const double penalty = 100.0 * e.constraints[0];
    EXPECT_DOUBLE_EQ(e.penalized_objectives[0], e.objectives[0] - penalty);
    EXPECT_DOUBLE_EQ(e.penalized_objectives[1], e.objectives[1] + penalty);
  }
}

// An NSGA-II campaign on gait2: the trace carries the hypervolume (non-decreasing), the manifest
// the objectives, reference point and reference gaits, and hypervolume.csv its final value.
TEST(Gait2, Nsga2CampaignRecordsTheHypervolumeAndItsSummary) {
  const std::string dir = FreshDir("gait2_campaign");
  const auto o = RunGaitopt(
      "compare --objective gait2 --optimizers pagmo.nsga2,pagmo.moead "
      "--budget 48 --seeds 2 --threads 2 --out " +
      dir + kFastGait);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string trace = Slurp(dir + "/runs/pagmo.nsga2/1/trace.csv");
  const std::string header = trace.substr(0, trace.find('\n'));
  EXPECT_EQ(header,
            "evaluation,value,penalized,best,best_feasible,feasible,distance_m,sway_m,"
            "min_height_m,hypervolume");
  std::istringstream in(trace);
  std::string line;
  std::getline(in, line);
  double last = 0;
  long rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    const double hv = std::stod(line.substr(line.rfind(',') + 1));
    EXPECT_GE(hv, last);
    last = hv;
  }
  EXPECT_EQ(rows, 48);
  EXPECT_GT(last, 0.0);  // the manual-like initial gaits walk forward and sway little
  const auto manifest = nlohmann::json::parse(Slurp(dir + "/manifest.json"));
  EXPECT_EQ(manifest["objectives"], nlohmann::json({"distance_m", "sway_m"}));
  EXPECT_EQ(manifest["reference_point"][0], 0.0);
  EXPECT_TRUE(manifest["reference_gaits"].contains("paper_table2"));
  const std::string summary = Slurp(dir + "/hypervolume.csv");
  EXPECT_EQ(summary.substr(0, summary.find('\n')), "optimizer,runs,median,iqr,q25,q75,min,max");
  EXPECT_NE(summary.find("pagmo.nsga2,2,"), std::string::npos);
  EXPECT_NE(Slurp(dir + "/hypervolume_stats.csv").find("pagmo.nsga2,pagmo.moead,2,2,"),
            std::string::npos);
  // fronts.png, with a single-objective campaign's best gaits placed on it.
  const std::string single = FreshDir("gait2_weighted");
  ASSERT_EQ(
      RunGaitopt("compare --optimizers random --budget 8 --seeds 1 --out " + single + kFastGait)
          .exit_code,
      0);
  const auto plot = RunGaitopt("plot " + dir + " --weighted " + single);
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/fronts.png"));
  EXPECT_EQ(RunGaitopt("plot " + dir + " --weighted " + dir + "/nope").exit_code, 2);
}

TEST(Gait2, WrongKindOfOptimizerIsRefusedWithExit2NamingOptimizerAndObjective) {
  const auto single = RunGaitopt("compare --objective gait2 --optimizers cmaes --budget 10 --out " +
                                 FreshDir("refused1") + kFastGait);
  EXPECT_EQ(single.exit_code, 2);
  EXPECT_NE(single.err.find("optimizer cmaes is single-objective; objective gait2"),
            std::string::npos)
      << single.err;
  const auto multi = RunGaitopt(
      "compare --objective gait --optimizers pagmo.nsga2 --budget 10 "
      "--out " +
      FreshDir("refused2") + kFastGait);
  EXPECT_EQ(multi.exit_code, 2);
  EXPECT_NE(multi.err.find("optimizer pagmo.nsga2 is multi-objective; objective gait"),
            std::string::npos)
      << multi.err;
  const auto optimize =
      RunGaitopt("optimize --objective gait2 --optimizer ssga --budget 10 --out " +
                 FreshDir("refused3") + kFastGait);
  EXPECT_EQ(optimize.exit_code, 2);
  EXPECT_NE(optimize.err.find("optimizer ssga is single-objective; objective gait2"),
            std::string::npos)
      << optimize.err;
  const auto population = RunGaitopt(
      "compare --objective gait2 --optimizers pagmo.nsga2 --set pagmo.nsga2.population=10 "
      "--budget 10 --out " +
      FreshDir("refused4") + kFastGait);
  EXPECT_EQ(population.exit_code, 2);
  EXPECT_NE(population.err.find("multiple of 4"), std::string::npos) << population.err;
}

}  // namespace
}  // namespace gaitopt
