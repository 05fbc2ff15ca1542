// The plot data (results/plot_data): what the figures draw, read by the library alone. A small
// sphere campaign with a chain (its folder named with '+') and an external run: the optimizers
// come in the ranked table's order, each run's trace ends at run.json's best, the external run
// is merged, the chain's runs are found; a sweep's series are sweep.csv's; every folder kind is
// named and a folder of none is refused, naming it and the kinds expected.
#include "results/plot_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "experiments/campaign.hpp"
#include "experiments/external_run.hpp"
#include "experiments/sweep.hpp"
#include "experiments/transfer.hpp"
#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "results/manifest.hpp"
#include "results/ranked_table.hpp"
#include "results/run_folder.hpp"

namespace {

namespace fs = std::filesystem;
using gaitopt::objective::InputError;
using gaitopt::testing_util::FreshDir;
using gaitopt::testing_util::Slurp;
using Json = nlohmann::json;
namespace results = gaitopt::results;
namespace experiments = gaitopt::experiments;
namespace objective = gaitopt::objective;

constexpr long kBudget = 20;

experiments::CampaignSpec SphereCampaign(const std::string& out) {
  experiments::CampaignSpec spec;
  spec.optimizers = {"random", "cmaes", "ssga>ceres"};
  spec.budget = kBudget;
  spec.seeds = 2;
  spec.objective = "sphere";
  spec.dimension = 2;
  spec.out = out;
  spec.threads = 1;
  spec.command = {"plot_data_test"};
  return spec;
}

// The campaign, made once for the tests of this file, with an external run "mine" (seed 1).
const std::string& Campaign() {
  static const std::string dir = [] {
    const experiments::CampaignSpec spec = SphereCampaign(FreshDir("plot_data"));
    experiments::RunCampaign(spec);
    const auto problem = objective::MakeProblem(experiments::ResolveCampaign(spec).objective);
    experiments::ExternalRun run(spec.out, "mine", 1, *problem, kBudget);
    for (int i = 0; i < kBudget; ++i)
      run.Budgeted().Evaluate(std::vector<double>{0.9 - 0.02 * i, 0.5});
    run.Record({}, {"plot_data_test"});
    return spec.out;
  }();
  return dir;
}

// The names of the ranked table's rows, top to bottom (the second word of each row).
std::vector<std::string> TableOrder(const std::string& table) {
  std::istringstream lines(table);
  std::string line;
  std::getline(lines, line);  // the header
  std::vector<std::string> names;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string rank, name;
    if (words >> rank >> name) names.push_back(name);
  }
  return names;
}

// The message of the InputError that `call` throws ("" when it throws none).
template <typename Call>
std::string Refusal(Call call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlotData, CampaignOptimizersComeInTheRankedTablesOrder) {
  const Json data = results::PlotData(Campaign());
  EXPECT_EQ(data["kind"], "campaign");
  EXPECT_EQ(data["version"], 1);
  EXPECT_EQ(data["objective"], "sphere");
  EXPECT_EQ(data["budget"], kBudget);
  EXPECT_EQ(data["seeds"], 2);
  EXPECT_EQ(data["maximize"], false);
  EXPECT_EQ(data["objectives"], 1);
  EXPECT_EQ(data["runs_recorded"], 6);  // the external run is not one of the 3 x 2 configured
  EXPECT_EQ(data["runs_expected"], 6);
  const results::ReportSpec spec = results::ReadReportSpec(Campaign());
  EXPECT_EQ(data["targets"], Json(spec.targets));
  const auto runs = results::ReadRuns(Campaign(), spec);
  std::vector<std::string> order;
  for (const auto& o : data["optimizers"]) order.push_back(o["name"]);
  const std::vector<std::string> table = TableOrder(results::RankedTable(spec, runs));
  ASSERT_EQ(table.size(), 4u) << results::RankedTable(spec, runs);
  EXPECT_EQ(order, table);
  // Each optimizer's median is its ranked table row's, best first.
  for (size_t i = 1; i < data["optimizers"].size(); ++i)
    EXPECT_LE(data["optimizers"][i - 1]["median"].get<double>(),
              data["optimizers"][i]["median"].get<double>());
}

TEST(PlotData, EachTraceEndsAtRunJsonsBestAndImprovesOnlyAtItsPoints) {
  const Json data = results::PlotData(Campaign());
  size_t runs = 0;
  for (const auto& optimizer : data["optimizers"]) {
    for (const auto& run : optimizer["runs"]) {
      ++runs;
      const std::string folder = run["folder"];
      const Json recorded = Json::parse(Slurp(folder + "/run.json"));
      EXPECT_EQ(recorded["optimizer"], optimizer["name"]) << folder;
      EXPECT_EQ(recorded["seed"], run["seed"]) << folder;
      EXPECT_EQ(run["evaluations"], recorded["evaluations"]) << folder;
      const Json& trace = run["trace"];
      ASSERT_FALSE(trace.empty()) << folder;
      EXPECT_EQ(trace.back()[1], recorded["best_feasible_value"]) << folder;
      EXPECT_EQ(run["best"], recorded["best_feasible_value"]) << folder;
      // Evaluations ascending within the run, each point better than the one before (minimized).
      for (size_t i = 1; i < trace.size(); ++i) {
        EXPECT_GT(trace[i][0].get<long>(), trace[i - 1][0].get<long>()) << folder;
        EXPECT_LT(trace[i][1].get<double>(), trace[i - 1][1].get<double>()) << folder;
      }
      EXPECT_GE(trace.front()[0].get<long>(), 1) << folder;
      EXPECT_LE(trace.back()[0].get<long>(), run["evaluations"].get<long>()) << folder;
    }
  }
  EXPECT_EQ(runs, 7u);
}

TEST(PlotData, TheExternalRunIsMergedAndTheChainsPlusFolderIsFound) {
  const Json data = results::PlotData(Campaign());
  const Json* mine = nullptr;
  const Json* chain = nullptr;
  for (const auto& o : data["optimizers"]) {
    if (o["name"] == "mine") mine = &o;
    if (o["name"] == "ssga>ceres") chain = &o;
    if (o["name"] != "mine") {
      EXPECT_EQ(o["external"], false) << o["name"];
    }
  }
  ASSERT_NE(mine, nullptr) << data.dump();
  EXPECT_EQ((*mine)["external"], true);
  ASSERT_EQ((*mine)["runs"].size(), 1u);
  EXPECT_EQ((*mine)["runs"][0]["seed"], 1);
  EXPECT_EQ((*mine)["runs"][0]["evaluations"], kBudget);
  ASSERT_NE(chain, nullptr) << data.dump();
  ASSERT_EQ((*chain)["runs"].size(), 2u);
  for (const auto& run : (*chain)["runs"]) {
    const std::string folder = run["folder"];
    EXPECT_NE(folder.find("/runs/ssga+ceres/"), std::string::npos) << folder;
    EXPECT_TRUE(fs::exists(folder + "/trace.csv")) << folder;
  }
}

TEST(PlotData, OnlyDrawsTheNamedOptimizersInRankOrderAndRefusesOneWithoutRuns) {
  results::PlotDataOptions options;
  options.only = {"mine", "random"};
  const Json data = results::PlotData(Campaign(), options);
  EXPECT_EQ(data["subset"], true);
  EXPECT_EQ(data["optimizers_with_runs"], 4);
  std::vector<std::string> all, some;
  const Json every = results::PlotData(Campaign());
  for (const auto& o : every["optimizers"])
    if (o["name"] == "mine" || o["name"] == "random") all.push_back(o["name"]);
  for (const auto& o : data["optimizers"]) some.push_back(o["name"]);
  EXPECT_EQ(some, all);
  options.only = {"random", "xnes"};
  const std::string refused = Refusal([&] { results::PlotData(Campaign(), options); });
  EXPECT_NE(refused.find("optimizers item 'xnes' has no finished runs in " + Campaign() +
                         ": expected some of random, cmaes, ssga>ceres, mine"),
            std::string::npos)
      << refused;
}

TEST(PlotData, ADamagedTraceIsRefusedNamingTheFile) {
  const std::string dir = FreshDir("plot_data_damaged");
  fs::copy(Campaign(), dir, fs::copy_options::recursive);
  const std::string trace = dir + "/runs/ssga+ceres/2/trace.csv";
  std::ofstream(trace, std::ios::app) << "21,0.5";  // half a row
  const std::string refused = Refusal([&] { results::PlotData(dir); });
  EXPECT_NE(refused.find(trace), std::string::npos) << refused;
  fs::remove_all(dir);
}

TEST(PlotData, SweepSeriesAreSweepCsvsAndEachCampaignIsIncluded) {
  experiments::SweepSpec spec;
  spec.param = "random.batch";
  spec.values = {"1", "4"};
  spec.campaign = SphereCampaign(FreshDir("plot_data_sweep"));
  spec.campaign.optimizers = {"random"};
  spec.campaign.seeds = 1;
  experiments::RunSweep(spec);
  const Json data = results::PlotData(spec.campaign.out);
  EXPECT_EQ(data["kind"], "sweep");
  EXPECT_EQ(data["param"], "random.batch");
  EXPECT_EQ(data["numbers"], Json::array({1.0, 4.0}));
  EXPECT_EQ(data["maximize"], false);
  ASSERT_EQ(data["series"].size(), 1u);
  const Json& points = data["series"][0]["points"];
  ASSERT_EQ(points.size(), 2u);
  ASSERT_EQ(data["campaigns"].size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const Json& campaign = data["campaigns"][i];
    EXPECT_EQ(campaign["kind"], "campaign");
    // One run per campaign: its median is its run's best, sweep.csv's median for that value.
    const Json& run = campaign["optimizers"][0]["runs"][0];
    EXPECT_EQ(points[i]["index"], i);
    EXPECT_EQ(points[i]["median"], run["best"]) << campaign["dir"];
  }
}

// A gait campaign's transfer: the runs by optimizer and the reference gaits, each with its home
// fitness (the manual gait's 0.2: eqs. 2-4 normalize by it) and held-out median.
TEST(PlotData, TransferHoldsTheRunsAndTheReferenceGaits) {
  const std::string dir = FreshDir("plot_data_transfer");
  experiments::CampaignSpec spec;
  spec.optimizers = {"random"};
  spec.budget = 4;
  spec.seeds = 2;
  spec.settings = {{"sim.step_time", "0.1"}, {"sim.settle_time", "0.1"}};
  spec.out = dir;
  spec.command = {"plot_data_test"};
  experiments::RunCampaign(spec);
  experiments::TransferSpec transfer;
  transfer.campaign = dir;
  transfer.instances = 3;
  const auto outcome = experiments::RunTransfer(transfer);
  const Json data = results::PlotData(dir)["transfer"];
  ASSERT_EQ(data["optimizers"].size(), 1u);
  EXPECT_EQ(data["optimizers"][0]["runs"].size(), 2u);
  ASSERT_EQ(data["references"].size(), 2u);
  EXPECT_EQ(data["references"][0]["name"], "manual");
  EXPECT_NEAR(data["references"][0]["nominal"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(data["references"][1]["name"], "paper_table2");
  // The held-out median is the reference gait's own, as the summary has it.
  for (const auto& s : outcome.stats) {
    if (s.optimizer == "manual") {
      EXPECT_TRUE(s.reference);
      EXPECT_DOUBLE_EQ(data["references"][0]["held_out_median"].get<double>(), s.median);
    }
  }
}

TEST(DetectFolderKind, NamesEachKindByItsFile) {
  EXPECT_EQ(results::DetectFolderKind(Campaign()), results::RecordKind::kCampaign);
  const std::pair<const char*, results::RecordKind> kinds[] = {
      {"sweep.json", results::RecordKind::kSweep},
      {"sensitivity.json", results::RecordKind::kSensitivity},
      {"replay.json", results::RecordKind::kReplay},
      {"calibration.json", results::RecordKind::kCalibration},
      {"landscape.json", results::RecordKind::kLandscape}};
  for (const auto& [file, kind] : kinds) {
    const std::string dir = FreshDir(std::string("kind_") + file);
    fs::create_directories(dir);
    std::ofstream(dir + "/" + file) << "{}\n";
    EXPECT_EQ(results::DetectFolderKind(dir), kind) << file;
    fs::remove_all(dir);
  }
  EXPECT_EQ(results::RecordKindName(results::RecordKind::kCampaign), "campaign");
  EXPECT_EQ(results::RecordKindName(results::RecordKind::kSensitivity), "sensitivity");
}

TEST(DetectFolderKind, RefusesAFolderOfNoKindNamingItAndTheKindsExpected) {
  const std::string dir = FreshDir("kind_none");
  fs::create_directories(dir);
  std::ofstream(dir + "/notes.txt") << "not a record\n";
  const std::string expected =
      "expected a gaitopt campaign (manifest.json), sweep (sweep.json), sensitivity "
      "(sensitivity.json), replay (replay.json), calibration (calibration.json) or landscape "
      "(landscape.json) folder";
  std::string refused = Refusal([&] { results::DetectFolderKind(dir); });
  EXPECT_NE(refused.find("'" + dir + "' is not a gaitopt folder"), std::string::npos) << refused;
  EXPECT_NE(refused.find(expected), std::string::npos) << refused;
  refused = Refusal([&] { results::PlotData(dir + "/missing"); });
  EXPECT_NE(refused.find("'" + dir + "/missing' does not exist: " + expected), std::string::npos)
      << refused;
  refused = Refusal([&] { results::PlotData(dir + "/notes.txt"); });
  EXPECT_NE(refused.find("'" + dir + "/notes.txt' is not a folder"), std::string::npos) << refused;
  // A marker whose record is not one is refused naming the file.
  std::ofstream(dir + "/sensitivity.json") << "{}\n";
  refused = Refusal([&] { results::PlotData(dir); });
  EXPECT_NE(refused.find(dir + "/sensitivity.json: field 'method'"), std::string::npos) << refused;
  // optimizers applies to campaigns only.
  results::PlotDataOptions options;
  options.only = {"random"};
  refused = Refusal([&] { results::PlotData(dir, options); });
  EXPECT_NE(refused.find("optimizers applies to a campaign folder (manifest.json), not '" + dir +
                         "' (a sensitivity folder)"),
            std::string::npos)
      << refused;
  fs::remove_all(dir);
}

}  // namespace
