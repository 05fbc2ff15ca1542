// The two-objective gait (gait2): its objective vector, penalty and reference point, a
// multi-objective campaign's records through the CLI, and the refusals of the wrong kind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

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
  // IGD+ against the campaign's best known front, recomputed here from the traces alone: each
  // run's feasible non-dominated points (costs -distance, sway) inside the reference box, their
  // union's front, and IGD+ by its definition.
  using Point = std::pair<double, double>;
  const auto non_dominated = [](const std::vector<Point>& points) {
    std::vector<Point> out;
    for (const Point& p : points) {
      bool dominated = false;
      for (const Point& q : points)
        dominated = dominated || (q.first <= p.first && q.second <= p.second && q != p);
      if (!dominated && std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const double reference_sway = manifest["reference_point"][1].get<double>();
  std::map<std::string, std::vector<std::vector<Point>>> fronts;
  std::vector<Point> all;
  for (const std::string optimizer : {"pagmo.nsga2", "pagmo.moead"}) {
    for (int seed : {1, 2}) {
      std::istringstream trace_rows(
          Slurp(dir + "/runs/" + optimizer + "/" + std::to_string(seed) + "/trace.csv"));
      std::getline(trace_rows, line);
      std::vector<Point> points;
      while (std::getline(trace_rows, line)) {
        std::vector<std::string> cells;
        std::stringstream cell(line);
        for (std::string c; std::getline(cell, c, ',');) cells.push_back(c);
        if (cells[5] != "1") continue;
        const Point p{-std::stod(cells[6]), std::stod(cells[7])};
        if (p.first < 0 && p.second < reference_sway) points.push_back(p);
      }
      fronts[optimizer].push_back(non_dominated(points));
      all.insert(all.end(), points.begin(), points.end());
    }
  }
  const std::vector<Point> best_known = non_dominated(all);
  ASSERT_FALSE(best_known.empty());
  std::istringstream front_csv(Slurp(dir + "/reference_front.csv"));
  std::getline(front_csv, line);
  EXPECT_EQ(line, "distance_m,sway_m");
  size_t i = 0;
  for (; std::getline(front_csv, line); ++i) {
    ASSERT_LT(i, best_known.size());
    const auto comma = line.find(',');
    EXPECT_NEAR(-std::stod(line.substr(0, comma)), best_known[i].first, 1e-12);
    EXPECT_NEAR(std::stod(line.substr(comma + 1)), best_known[i].second, 1e-12);
  }
  EXPECT_EQ(i, best_known.size());
  const auto igd_plus = [&](const std::vector<Point>& front) {
    double sum = 0;
    for (const Point& z : best_known) {
      double nearest = 1e300;
      for (const Point& a : front)
        nearest = std::min(nearest, std::hypot(std::max(a.first - z.first, 0.0),
                                               std::max(a.second - z.second, 0.0)));
      sum += nearest;
    }
    return sum / static_cast<double>(best_known.size());
  };
  const std::string igd = Slurp(dir + "/igd_plus.csv");
  EXPECT_EQ(igd.substr(0, igd.find('\n')), "optimizer,runs,median,iqr,q25,q75,min,max");
  for (const auto& [optimizer, runs] : fronts) {
    const auto at = igd.find(optimizer + ",2,");
    ASSERT_NE(at, std::string::npos) << igd;
    std::vector<std::string> cells;
    std::stringstream row(igd.substr(at, igd.find('\n', at) - at));
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    const double a = igd_plus(runs[0]), b = igd_plus(runs[1]);
    EXPECT_NEAR(std::stod(cells[6]), std::min(a, b), 1e-9) << optimizer;
    EXPECT_NEAR(std::stod(cells[7]), std::max(a, b), 1e-9) << optimizer;
  }
  EXPECT_NE(Slurp(dir + "/igd_plus_stats.csv").find("pagmo.nsga2,pagmo.moead,2,2,"),
            std::string::npos);
  // summarize rewrites every two-objective summary from the records.
  for (const char* file : {"hypervolume.csv", "igd_plus.csv", "reference_front.csv"})
    std::filesystem::remove(dir + "/" + file);
  ASSERT_EQ(RunGaitopt("summarize " + dir).exit_code, 0);
  EXPECT_EQ(Slurp(dir + "/igd_plus.csv"), igd);
  EXPECT_EQ(Slurp(dir + "/hypervolume.csv"), summary);
  EXPECT_TRUE(std::filesystem::exists(dir + "/reference_front.csv"));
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

// evaluate --objective gait2: the two objectives beside the fitness, in JSON and in text; what
// gait2 cannot be is refused with exit 2.
TEST(Gait2, EvaluateGivesTheObjectiveVector) {
  const auto json =
      RunGaitopt("evaluate --objective gait2 --manual --json" + std::string(kFastGait));
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j["objectives"].size(), 2u);
  EXPECT_EQ(j["objectives"][0], j["distance_m"]);
  EXPECT_EQ(j["objectives"][1], j["sway_m"]);
  EXPECT_EQ(j["penalized_objectives"], j["objectives"]);  // the manual gait is feasible
  const auto single = RunGaitopt("evaluate --manual --json" + std::string(kFastGait));
  ASSERT_EQ(single.exit_code, 0);
  EXPECT_FALSE(nlohmann::json::parse(single.out).contains("objectives"));
  EXPECT_EQ(nlohmann::json::parse(single.out)["fitness"], j["fitness"]);
  const auto text = RunGaitopt("evaluate --objective gait2 --manual" + std::string(kFastGait));
  EXPECT_NE(text.out.find("objective 1   distance_m = "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("objective 2   sway_m = "), std::string::npos) << text.out;
  const auto bad = RunGaitopt("evaluate --objective sphere --manual");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--objective 'sphere' is not a gait objective"), std::string::npos)
      << bad.err;
  // Robust: the objectives are the folds over the instances (worst: the shortest distance).
  const auto robust = RunGaitopt(
      "evaluate --objective gait2 --manual --json --set objective.robust=worst "
      "--set objective.instances=3" +
      std::string(kFastGait));
  ASSERT_EQ(robust.exit_code, 0) << robust.err;
  const auto r = nlohmann::json::parse(robust.out);
  ASSERT_EQ(r["objectives"].size(), 2u);
  EXPECT_LE(r["objectives"][0].get<double>(), r["distance_m"].get<double>());  // worst <= mean
  EXPECT_GE(r["objectives"][1].get<double>(), r["sway_m"].get<double>());
}

// A front of robust gaits: NSGA-II on gait2 with objective.robust = worst over 2 instances
// spends the exact budget, records the folded objectives beside the instances' mean distance
// and sway, and each row's hypervolume is that of the trace's own feasible folded points.
TEST(Gait2, RobustFrontCampaignSpendsTheExactBudgetAndItsHypervolumeIsTheTracesOwn) {
  const std::string dir = FreshDir("gait2_robust");
  const auto o = RunGaitopt(
      "compare --objective gait2 --optimizers pagmo.nsga2 --budget 32 --seeds 1 --threads 2 "
      "--set objective.robust=worst --set objective.instances=2 --out " +
      dir + kFastGait);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto manifest = nlohmann::json::parse(Slurp(dir + "/manifest.json"));
  EXPECT_EQ(manifest["objectives"], nlohmann::json({"robust_distance_m", "robust_sway_m"}));
  EXPECT_TRUE(manifest["reference_gaits"]["manual"].contains("robust_distance_m"));
  const double reference_sway = manifest["reference_point"][1].get<double>();
  std::istringstream trace(Slurp(dir + "/runs/pagmo.nsga2/1/trace.csv"));
  std::string line;
  std::getline(trace, line);
  EXPECT_EQ(line,
            "evaluation,value,penalized,best,best_feasible,feasible,distance_m,sway_m,"
            "min_height_m,robust_distance_m,robust_sway_m,hypervolume");
  std::vector<std::pair<double, double>> front;  // feasible costs (-distance, sway) in the box
  long rows = 0;
  double last = 0;
  while (std::getline(trace, line)) {
    ++rows;
    std::vector<std::string> cells;
    std::stringstream cell(line);
    for (std::string c; std::getline(cell, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 12u) << line;
    if (cells[5] == "1") {
      const double mean_distance = std::stod(cells[6]), mean_sway = std::stod(cells[7]);
      const double distance = std::stod(cells[9]), sway = std::stod(cells[10]);
      EXPECT_LE(distance, mean_distance + 1e-15);
      EXPECT_GE(sway, mean_sway - 1e-15);
      if (distance > 0 && sway < reference_sway) front.emplace_back(-distance, sway);
    }
    // The hypervolume of the points so far: slices between the sorted non-dominated costs.
    std::vector<std::pair<double, double>> points = front, nd;
    std::sort(points.begin(), points.end());
    for (const auto& p : points)
      if (nd.empty() || p.second < nd.back().second) nd.push_back(p);
    double hv = 0;
    for (size_t i = 0; i < nd.size(); ++i) {
      const double next = i + 1 < nd.size() ? nd[i + 1].first : 0.0;
      hv += (next - nd[i].first) * (reference_sway - nd[i].second);
    }
    const double recorded = std::stod(cells[11]);
    EXPECT_NEAR(recorded, hv, 1e-12 * std::max(1.0, hv)) << "row " << rows;
    EXPECT_GE(recorded, last);
    last = recorded;
  }
  EXPECT_EQ(rows, 32);
  EXPECT_GT(last, 0.0);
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
