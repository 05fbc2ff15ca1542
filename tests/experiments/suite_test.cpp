// The suite: a new optimizer placed on every problem against each problem's field, only its runs
// run, the aggregation's formulas pinned by known answers (Friedman, its post-hoc, the ECDF).
#include "experiments/suite.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_util.hpp"
#include "experiments/campaign.hpp"
#include "experiments/report.hpp"
#include "objective/input_error.hpp"
#include "results/reference_archive.hpp"
#include "results/report_tables.hpp"
#include "results/run_folder.hpp"
#include "results/suite_page.hpp"
#include "results/suite_report.hpp"

namespace {

namespace fs = std::filesystem;
namespace experiments = gaitopt::experiments;
namespace results = gaitopt::results;
using gaitopt::objective::InputError;
using gaitopt::testing_util::FreshDir;
using gaitopt::testing_util::Slurp;
using nlohmann::json;

experiments::CampaignSpec Spec(const std::string& out, const std::string& objective, long budget) {
  experiments::CampaignSpec spec;
  spec.optimizers = {"cmaes", "random"};
  spec.budget = budget;
  spec.seeds = 3;
  spec.objective = objective;
  spec.dimension = 4;
  spec.out = out;
  spec.threads = 2;
  spec.targets = std::vector<double>{1.0, 0.1};
  spec.command = {"suite_test"};
  return spec;
}

// A suite of two small fields (sphere at 40 evaluations, rastrigin at 60), written once.
std::string TwoFieldSuite() {
  static const std::string file = [] {
    const std::string dir = FreshDir("suite_fields");
    const std::string a = dir + "/a", b = dir + "/b";
    experiments::RunCampaign(Spec(a, "sphere", 40));
    experiments::RunCampaign(Spec(b, "rastrigin", 60));
    std::ofstream(dir + "/a.json") << results::ArchiveCampaign(a, "fa", "test").dump();
    std::ofstream(dir + "/b.json") << results::ArchiveCampaign(b, "fb", "test").dump();
    const json suite = {
        {"format", "gaitopt-suite-1"},
        {"name", "tiny"},
        {"problems",
         {{{"name", "sphere"}, {"reference", "a.json"}, {"reason", "smooth"}},
          {{"name", "rastrigin"}, {"reference", "b.json"}, {"reason", "multimodal"}}}}};
    std::ofstream(dir + "/tiny.json") << suite.dump(2);
    return dir + "/tiny.json";
  }();
  return file;
}

experiments::SuiteSpec Suite(const std::string& out, std::vector<std::string> optimizers) {
  experiments::SuiteSpec spec;
  spec.suite = TwoFieldSuite();
  spec.optimizers = std::move(optimizers);
  spec.out = out;
  spec.threads = 2;
  spec.command = {"suite_test"};
  return spec;
}

TEST(Suite, RunsOnlyTheNewOptimizersRunsOnEveryProblemAndResumes) {
  const std::string out = FreshDir("suite_run");
  const auto outcome = experiments::RunSuite(Suite(out, {"xnes"}));
  EXPECT_EQ(outcome.runs_executed, 6);
  ASSERT_EQ(outcome.records.size(), 2u);
  EXPECT_EQ(outcome.records[0].spec.budget, 40);
  EXPECT_EQ(outcome.records[1].spec.budget, 60);
  EXPECT_EQ(outcome.records[1].spec.objective, "rastrigin");
  for (const auto& r : outcome.records) EXPECT_EQ(r.runs.size(), 9u);
  const json record = json::parse(Slurp(out + "/suite.json"));
  EXPECT_EQ(record["status"], "complete");
  EXPECT_EQ(record["problems"][1]["budget"], 60);
  EXPECT_EQ(record["problems"][1]["targets"], json({"1", "0.1"}));
  const std::string table = Slurp(out + "/suite.csv");
  EXPECT_NE(table.find("sphere,xnes,1,"), std::string::npos) << table;
  EXPECT_NE(table.find("rastrigin,cmaes,0,"), std::string::npos) << table;
  // The same call again runs nothing; a subset runs only its problem.
  EXPECT_EQ(experiments::RunSuite(Suite(out, {"xnes"})).runs_executed, 0);
  auto subset = Suite(FreshDir("suite_subset"), {"snes"});
  subset.problems = {"rastrigin"};
  const auto one = experiments::RunSuite(subset);
  EXPECT_EQ(one.runs_executed, 3);
  ASSERT_EQ(one.problems.size(), 1u);
  EXPECT_EQ(one.problems[0].name, "rastrigin");
}

TEST(Suite, AnUnknownProblemOrAForeignFolderIsRefusedBeforeAnythingRuns) {
  auto spec = Suite(FreshDir("suite_unknown"), {"xnes"});
  spec.problems = {"nosuch"};
  try {
    experiments::RunSuite(spec);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "problems");
    EXPECT_NE(std::string(e.what()).find("sphere, rastrigin"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(spec.out + "/suite.json"));
  const std::string foreign = FreshDir("suite_foreign");
  fs::create_directories(foreign);
  std::ofstream(foreign + "/notes.txt") << "mine";
  EXPECT_THROW(experiments::RunSuite(Suite(foreign, {"xnes"})), InputError);
  EXPECT_FALSE(fs::exists(foreign + "/sphere"));
}

// Records made by hand: `values[p][o]` is optimizer o's final value on problem p (maximized),
// one run each, reached at evaluation `at[p][o]` of a budget of 100.
std::vector<results::SuiteProblemRecords> Handmade(const std::vector<std::vector<double>>& values,
                                                   const std::vector<std::string>& names,
                                                   const std::vector<std::vector<long>>& at = {}) {
  std::vector<results::SuiteProblemRecords> problems;
  for (size_t p = 0; p < values.size(); ++p) {
    results::SuiteProblemRecords r;
    r.name = "p" + std::to_string(p);
    r.spec.optimizers = names;
    r.spec.budget = 100;
    r.spec.sense = gaitopt::objective::Sense::kMaximize;
    r.spec.objective = "sphere";
    r.spec.dimension = 2;
    r.spec.targets = {0.5};
    for (size_t o = 0; o < names.size(); ++o) {
      results::RunRecord run;
      run.optimizer = names[o];
      run.seed = 1;
      run.evaluations = 100;
      run.best_feasible.assign(100, 0.0);
      const long hit = at.empty() ? 100 : at[p][o];
      for (long i = hit - 1; i < 100; ++i) run.best_feasible[i] = values[p][o];
      run.final_best_feasible = values[p][o];
      r.runs.push_back(run);
    }
    problems.push_back(r);
  }
  return problems;
}

TEST(SuitePage, ShowsTheScoreTheTableAndTheAggregatedEcdfAndRefusesWhatItCannotShow) {
  const std::string out = FreshDir("suite_page");
  const auto outcome = experiments::RunSuite(Suite(out, {"xnes"}));
  experiments::CampaignReportSpec spec;
  spec.campaign = out;
  const auto report = experiments::RunReport(spec);
  EXPECT_TRUE(report.suite);
  EXPECT_FALSE(report.best.has_value());
  const std::string page = Slurp(out + "/report/index.html");
  EXPECT_EQ(report.bytes, page.size());
  // The score in words is the library's, the table has a row per optimizer of the fields.
  EXPECT_NE(page.find(gaitopt::results::HtmlText(results::SuiteScoreInWords(outcome.records))),
            std::string::npos);
  EXPECT_NE(page.find("Friedman test over the 2 problems"), std::string::npos);
  EXPECT_NE(page.find("id=\"suite-table\""), std::string::npos);
  EXPECT_NE(page.find("<td class=\"optimizer gr-mine\">xnes</td>"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"optimizer\">random</td>"), std::string::npos);
  // The embedded ECDF is AggregatedEcdf's, for the optimizers on every problem.
  const std::string open = "<script type=\"application/json\" id=\"gaitopt-suite-data\">";
  const size_t at = page.find(open) + open.size();
  const json data = json::parse(page.substr(at, page.find("</script>", at) - at));
  const auto ecdf = results::AggregatedEcdf(outcome.records, {"cmaes", "random", "xnes"});
  ASSERT_EQ(data["ecdf"].size(), 3u);
  for (const auto& e : ecdf) {
    const auto drawn = std::find_if(data["ecdf"].begin(), data["ecdf"].end(),
                                    [&](const json& d) { return d["optimizer"] == e.optimizer; });
    ASSERT_NE(drawn, data["ecdf"].end()) << e.optimizer;
    EXPECT_EQ((*drawn)["values"].get<std::vector<double>>(), e.values) << e.optimizer;
    EXPECT_EQ((*drawn)["mine"], e.optimizer == "xnes");
  }
  // A second report into the same folder, a control, a problem without its campaign: refused,
  // nothing written.
  EXPECT_THROW(experiments::RunReport(spec), InputError);
  spec.out = FreshDir("suite_page_control");
  spec.controls = {"random"};
  EXPECT_THROW(experiments::RunReport(spec), InputError);
  EXPECT_FALSE(fs::exists(spec.out));
  spec.controls.clear();
  fs::remove_all(out + "/rastrigin");
  try {
    experiments::RunReport(spec);
    FAIL() << "a suite folder without a problem's campaign was reported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rastrigin"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(spec.out));
}

TEST(SuiteScores, FriedmanAndItsPostHocMatchTheirKnownAnswers) {
  // A best, B second, C third on each of 4 problems: mean ranks 1, 2, 3; chi2 = 12 * 4 / (3 * 4)
  // * (14 - 12) = 8 with 2 df, p = exp(-4); post-hoc se = sqrt(3 * 4 / 24): z_B = sqrt(2),
  // z_C = 2 sqrt(2); Holm: 2 * p_C, then p_B.
  const auto problems =
      Handmade({{3, 2, 1}, {0.9, 0.5, 0.1}, {30, 20, 10}, {1, 0, -1}}, {"A", "B", "C"});
  const auto f = results::SuiteScores(problems, {"C", "A", "B"});
  EXPECT_EQ(f.problems, 4u);
  EXPECT_NEAR(f.chi2, 8.0, 1e-12);
  EXPECT_NEAR(f.p, std::exp(-4.0), 1e-12);
  ASSERT_EQ(f.scores.size(), 3u);
  EXPECT_EQ(f.scores[0].optimizer, "A");
  EXPECT_EQ(f.scores[1].optimizer, "B");
  EXPECT_DOUBLE_EQ(f.scores[2].mean_rank, 3.0);
  EXPECT_TRUE(std::isnan(f.scores[0].p));
  const double p_b = std::erfc(1.0), p_c = std::erfc(2.0);  // erfc(z / sqrt(2))
  EXPECT_NEAR(f.scores[1].p, p_b, 1e-12);
  EXPECT_NEAR(f.scores[2].p, p_c, 1e-12);
  EXPECT_NEAR(f.scores[2].holm_p, 2 * p_c, 1e-12);
  EXPECT_NEAR(f.scores[1].holm_p, p_b, 1e-12);
  // Normalized ranks in each field: A 0, B 0.5, C 1.
  EXPECT_DOUBLE_EQ(f.scores[1].mean_normalized_rank, 0.5);
  // Ties share their mean rank: A and B tied everywhere, C last: chi2 = 12 * 2 / 12 * (2 * 1.5^2
  // + 9 - 12) = 3.
  const auto tied =
      results::SuiteScores(Handmade({{2, 2, 1}, {5, 5, 0}}, {"A", "B", "C"}), {"A", "B", "C"});
  EXPECT_DOUBLE_EQ(tied.scores[0].mean_rank, 1.5);
  EXPECT_NEAR(tied.chi2, 3.0, 1e-12);
}

TEST(SuiteEcdf, CountsEveryProblemTargetRunTripleAtEachBudgetFraction) {
  // Target 0.5: A reaches it at evaluation 10 on p0 and 60 on p1; B never (0.4 < 0.5) on p0 and
  // at 100 on p1.
  const auto problems = Handmade({{1.0, 0.4}, {0.7, 0.9}}, {"A", "B"}, {{10, 100}, {60, 100}});
  const auto fractions = results::SuiteEcdfFractions();
  ASSERT_EQ(fractions.size(), 51u);
  EXPECT_DOUBLE_EQ(fractions.front(), 1e-3);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  const auto ecdf = results::AggregatedEcdf(problems, {"A", "B"});
  ASSERT_EQ(ecdf.size(), 2u);
  EXPECT_EQ(ecdf[0].triples, 2u);
  for (size_t i = 0; i < fractions.size(); ++i) {
    const long at = std::max(1L, static_cast<long>(std::ceil(fractions[i] * 100)));
    const double a = ((at >= 10) + (at >= 60)) / 2.0;
    const double b = (at >= 100) / 2.0;
    EXPECT_DOUBLE_EQ(ecdf[0].values[i], a) << fractions[i];
    EXPECT_DOUBLE_EQ(ecdf[1].values[i], b) << fractions[i];
  }
}

}  // namespace
