// The report page of any campaign (results/report_page, experiments/report) and the curves its
// charts draw (results/report_plot_data): a sphere campaign gets a page without a walk, whose
// embedded plot data parses and names every optimizer, whose tables show at most 6 significant
// digits, and whose ERT and fixed-budget values are summary.csv's; a two-objective campaign gets
// its fronts and hypervolume; bad input is refused naming it, with nothing written.
#include "results/report_page.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "experiments/campaign.hpp"
#include "experiments/report.hpp"
#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "results/plot_data.hpp"
#include "results/record_table.hpp"
#include "results/report_plot_data.hpp"
#include "results/report_tables.hpp"

namespace {

namespace fs = std::filesystem;
using gaitopt::objective::InputError;
using gaitopt::testing_util::FreshDir;
using gaitopt::testing_util::Slurp;
using Json = nlohmann::json;
namespace results = gaitopt::results;
namespace experiments = gaitopt::experiments;

const std::vector<std::string> kOptimizers = {"random", "cmaes", "xnes"};

// A small sphere campaign, made once for this file.
const std::string& Sphere() {
  static const std::string dir = [] {
    experiments::CampaignSpec spec;
    spec.optimizers = kOptimizers;
    spec.budget = 80;
    spec.seeds = 3;
    spec.objective = "sphere";
    spec.dimension = 2;
    spec.out = FreshDir("report_sphere");
    spec.threads = 1;
    spec.command = {"report_page_test"};
    experiments::RunCampaign(spec);
    return spec.out;
  }();
  return dir;
}

// Its report, written once.
const std::string& SpherePage() {
  static const std::string page = [] {
    experiments::CampaignReportSpec spec;
    spec.campaign = Sphere();
    spec.out = FreshDir("report_sphere_page");
    const experiments::CampaignReportOutcome o = experiments::RunReport(spec);
    EXPECT_FALSE(o.walk);
    EXPECT_TRUE(o.best.has_value());
    EXPECT_FALSE(fs::exists(spec.out + "/best"));
    EXPECT_EQ(o.page, spec.out + "/index.html");
    return Slurp(o.page);
  }();
  return page;
}

std::string Between(const std::string& text, const std::string& open, const std::string& close) {
  const size_t from = text.find(open);
  if (from == std::string::npos) return "";
  const size_t to = text.find(close, from + open.size());
  return text.substr(from + open.size(), to - from - open.size());
}

Json EmbeddedData(const std::string& page) {
  return Json::parse(
      Between(page, "<script type=\"application/json\" id=\"gaitopt-report-data\">", "</script>"));
}

// The text of every <table> of the page, tags removed.
std::vector<std::string> TableTexts(const std::string& page) {
  std::vector<std::string> tables;
  for (size_t at = page.find("<table"); at != std::string::npos; at = page.find("<table", at)) {
    const size_t end = page.find("</table>", at);
    tables.push_back(std::regex_replace(page.substr(at, end - at), std::regex("<[^>]*>"), " "));
    at = end;
  }
  return tables;
}

// Significant digits of a number as written ("0.07307" 4, "1.235e7" 4, "1200" 2).
int SignificantDigits(std::string number) {
  if (const size_t e = number.find_first_of("eE"); e != std::string::npos) number.resize(e);
  std::string digits;
  for (char c : number)
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
  digits.erase(0, digits.find_first_not_of('0'));
  if (number.find('.') == std::string::npos)
    digits.erase(digits.find_last_not_of('0') + 1);  // an integer's trailing zeros
  return static_cast<int>(digits.size());
}

TEST(ReportPage, ASphereCampaignGetsAPageWhoseDataNamesEveryOptimizer) {
  const std::string& page = SpherePage();
  EXPECT_EQ(page.find("<div id=\"gaitopt-viewer\">"), std::string::npos);
  const Json data = EmbeddedData(page);
  EXPECT_EQ(data["kind"], "campaign");
  EXPECT_EQ(data["objective"], "sphere");
  std::set<std::string> names;
  for (const auto& o : data["optimizers"]) {
    names.insert(o["name"].get<std::string>());
    EXPECT_EQ(o["convergence"]["median"].size(), data["checkpoints"].size());
    EXPECT_EQ(o["ecdf"].size(), data["checkpoints"].size());
    EXPECT_EQ(o["fixed_budget"]["median"].size(), 4u);
    EXPECT_EQ(o["targets"].size(), data["targets"].size());
  }
  EXPECT_EQ(names, std::set<std::string>(kOptimizers.begin(), kOptimizers.end()));
  const std::string ranking = Between(page, "<table id=\"ranking\"", "</table>");
  for (const auto& name : kOptimizers)
    EXPECT_NE(ranking.find(">" + name), std::string::npos) << name;
  for (const char* canvas : {"gr-convergence", "gr-ert", "gr-fixed-budget", "gr-ecdf", "gr-final"})
    EXPECT_NE(page.find(std::string("<canvas id=\"") + canvas + "\">"), std::string::npos);
  EXPECT_NE(page.find("Chart.js v3"), std::string::npos);  // inlined, nothing fetched
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_NE(page.find("cmaes against each other optimizer"), std::string::npos);
}

TEST(ReportPage, TableNumbersShowAtMostSixSignificantDigits) {
  const std::vector<std::string> tables = TableTexts(SpherePage());
  ASSERT_GE(tables.size(), 3u);  // ranking, control, ERT
  size_t numbers = 0;
  const std::regex number(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  for (const auto& table : tables) {
    for (auto it = std::sregex_iterator(table.begin(), table.end(), number);
         it != std::sregex_iterator(); ++it, ++numbers)
      EXPECT_LE(SignificantDigits(it->str()), 6) << it->str();
  }
  EXPECT_GT(numbers, 20u);
}

TEST(ReportPage, ReadableNumbersAreRoundedForReading) {
  EXPECT_EQ(results::ReadableNumber(0.07306531848174241), "0.07307");
  EXPECT_EQ(results::ReadableNumber(136.66666666666666), "136.7");
  EXPECT_EQ(results::ReadableNumber(1e-8), "1e-8");
  EXPECT_EQ(results::ReadableNumber(12345678), "1.235e7");
  EXPECT_EQ(results::ReadableNumber(2.5), "2.5");
  EXPECT_EQ(results::ReadableNumber(-0.25), "-0.25");
  EXPECT_EQ(results::ReadableNumber(0), "0");
  EXPECT_EQ(results::ReadableNumber(std::nan("")), "-");
  EXPECT_EQ(results::ReadableNumber(INFINITY), "-");
  EXPECT_EQ(results::ReadableNumber(3.14159265358979, 6), "3.14159");
  EXPECT_EQ(results::ReadableNumber(3.14159265358979, 12), "3.14159");  // at most 6
  EXPECT_EQ(results::ReadableNumber(0.1 + 0.2, 6), "0.3");
}

TEST(ReportPlotData, ErtAndFixedBudgetValuesAreSummaryCsvs) {
  const Json data = results::PlotData(Sphere());
  const results::RecordTable summary(fs::path(Sphere()) / "summary.csv");
  const char* fractions[] = {"best_at_10pct", "best_at_25pct", "best_at_50pct", "best_at_100pct"};
  size_t compared = 0;
  for (const auto& o : data["optimizers"]) {
    size_t row = 0;
    while (row < summary.Rows() && summary.Text(row, 0) != o["name"].get<std::string>()) ++row;
    ASSERT_LT(row, summary.Rows());
    for (size_t f = 0; f < 4; ++f) {
      EXPECT_DOUBLE_EQ(o["fixed_budget"]["median"][f].get<double>(),
                       summary.Number(row, summary.Column(fractions[f])));
    }
    for (const auto& t : o["targets"]) {
      const std::string column =
          "ert_" + gaitopt::objective::FormatNumber(t["target"].get<double>());
      const double ert = summary.Number(row, summary.Column(column));
      if (t["ert"].is_null()) {
        EXPECT_TRUE(std::isnan(ert)) << column;
      } else {
        EXPECT_DOUBLE_EQ(t["ert"].get<double>(), ert) << column;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 0u) << "no optimizer reached a target: the test compares nothing";
}

TEST(ReportPlotData, TheEcdfRisesFromTheEasiestTargetToTheBestValueFound) {
  const Json data = results::PlotData(Sphere());
  const Json& targets = data["chart_targets"]["values"];
  ASSERT_EQ(targets.size(), static_cast<size_t>(results::kChartTargets));
  EXPECT_GT(targets.front().get<double>(), targets.back().get<double>());  // minimized
  size_t best_reached = 0;
  for (const auto& o : data["optimizers"]) {
    EXPECT_EQ(o["ert_curve"]["successes"][0].get<size_t>(), o["runs"].size());
    best_reached += o["ert_curve"]["successes"].back().get<size_t>();
    double previous = 0;
    for (const auto& v : o["ecdf"]) {
      EXPECT_GE(v.get<double>(), previous);
      EXPECT_LE(v.get<double>(), 1.0);
      previous = v.get<double>();
    }
    EXPECT_GT(previous, 0.0);
  }
  EXPECT_GE(best_reached, 1u);
}

TEST(ReportPlotData, CheckpointsCoverTheBudgetOnceEach) {
  const std::vector<long> small = results::CurveCheckpoints(10);
  EXPECT_EQ(small, (std::vector<long>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  const std::vector<long> large = results::CurveCheckpoints(10000);
  EXPECT_EQ(large.front(), 1);
  EXPECT_EQ(large.back(), 10000);
  EXPECT_LE(large.size(), 110u);
  for (size_t i = 1; i < large.size(); ++i) EXPECT_LT(large[i - 1], large[i]);
  for (long fixed : {1000L, 2500L, 5000L})
    EXPECT_NE(std::find(large.begin(), large.end(), fixed), large.end()) << fixed;
}

TEST(ReportPage, RefusesAnExistingOutputAControlWithoutRunsAndAMissingChartJs) {
  const std::string root = FreshDir("report_refusals");
  fs::create_directories(root + "/full");
  std::ofstream(root + "/full/keep.txt") << "kept";
  experiments::CampaignReportSpec spec;
  spec.campaign = Sphere();
  spec.out = root + "/full";
  EXPECT_THROW(experiments::RunReport(spec), InputError);
  EXPECT_EQ(Slurp(root + "/full/keep.txt"), "kept");
  spec.out = root + "/new";
  spec.controls = {"nosuch"};
  try {
    experiments::RunReport(spec);
    ADD_FAILURE() << "an unknown control was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("control 'nosuch' has no runs"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(root + "/new"));
  spec.controls = {"cmaes", "cmaes"};
  EXPECT_THROW(experiments::RunReport(spec), InputError);
  EXPECT_FALSE(fs::exists(root + "/new"));
  results::ReportPageSpec page;
  page.campaign = Sphere();
  page.chart_dir = root + "/no-chart-js";
  try {
    results::ReportPageHtml(page);
    ADD_FAILURE() << "a missing Chart.js was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("libjs-chart.js"), std::string::npos) << e.what();
  }
  spec.campaign = root;
  spec.controls.clear();
  EXPECT_THROW(experiments::RunReport(spec), InputError);  // not a campaign folder
  EXPECT_FALSE(fs::exists(root + "/new"));
}

TEST(ReportPage, ATwoObjectiveCampaignShowsItsFrontsAndHypervolume) {
  const std::string camp = FreshDir("report_gait2");
  const std::string command = std::string(GAITOPT_BINARY) +
                              " compare --objective gait2 --optimizers pagmo.nsga2 --budget 8 "
                              "--seeds 2 --threads 2 --quiet --set sim.step_time=0.1 --set "
                              "sim.settle_time=0.1 --out " +
                              camp + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  results::ReportPageSpec spec;
  spec.campaign = camp;
  const std::string page = results::ReportPageHtml(spec);
  EXPECT_NE(page.find("<canvas id=\"gr-fronts\">"), std::string::npos);
  EXPECT_NE(page.find("<canvas id=\"gr-hypervolume\">"), std::string::npos);
  EXPECT_NE(page.find("<table id=\"hypervolume\""), std::string::npos);
  EXPECT_EQ(page.find("<div id=\"gaitopt-viewer\">"), std::string::npos);
  const Json data = EmbeddedData(page);
  ASSERT_TRUE(data.contains("two_objective"));
  EXPECT_EQ(data["optimizers"][0]["hypervolume_convergence"]["median"].size(),
            data["checkpoints"].size());
  EXPECT_NE(page.find("One optimizer only: nothing to compare."), std::string::npos);
}

}  // namespace
