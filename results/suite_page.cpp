#include "results/suite_page.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "objective/input_error.hpp"
#include "results/campaign_plot_data.hpp"
#include "results/files.hpp"
#include "results/record_json.hpp"
#include "results/report_tables.hpp"
#include "results/share.hpp"
#include "results/walk_page.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using objective::InputError;

namespace {

std::string PartsDir(const SuitePageSpec& spec) {
  return spec.report_dir.empty() ? SharePath("data/report") : spec.report_dir;
}

std::string ChartScript(const SuitePageSpec& spec) { return spec.chart_dir + "/chart.min.js"; }

bool Has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string Optimizer(const std::vector<std::string>& mine, const std::string& name) {
  return "<td class=\"optimizer" + std::string(Has(mine, name) ? " gr-mine" : "") + "\">" +
         HtmlText(name) + "</td>";
}

// A cell's background: green for the best of a problem's field, through yellow, to red for its
// worst (the normalized rank), light enough for black text.
std::string Heat(double normalized_rank) {
  const double hue = 120.0 * (1.0 - std::clamp(normalized_rank, 0.0, 1.0));
  return "background: hsl(" + ReadableNumber(hue, 3) + ", 62%, 84%)";
}

std::string Targets(const Json& problem) {
  std::string out;
  for (const auto& t : problem.value("targets", Json::array()))
    out += (out.empty() ? "" : ", ") + (t.is_string() ? t.get<std::string>() : t.dump());
  return out.empty() ? "none" : out;
}

// Each optimizer's row: its rank/of and median on each problem, the mean normalized rank.
std::string TableHtml(const std::vector<SuiteProblemRecords>& problems,
                      const std::vector<std::string>& rows, const std::vector<std::string>& mine) {
  const std::vector<SuiteCell> cells = SuiteTable(problems);
  std::ostringstream out;
  out << "<table id=\"suite-table\" class=\"numbers\"><thead><tr><th>optimizer</th>";
  for (const auto& p : problems) out << "<th>" << HtmlText(p.name) << "</th>";
  out << "<th>mean normalized rank</th></tr></thead>\n<tbody>\n";
  for (const auto& name : rows) {
    out << "<tr>" << Optimizer(mine, name);
    double sum = 0;
    size_t on = 0;
    for (const auto& p : problems) {
      const auto cell = std::find_if(cells.begin(), cells.end(), [&](const SuiteCell& c) {
        return c.problem == p.name && c.optimizer == name;
      });
      if (cell == cells.end()) {
        out << "<td class=\"absent\">-</td>";
        continue;
      }
      sum += cell->normalized_rank;
      ++on;
      out << "<td style=\"" << Heat(cell->normalized_rank) << "\" title=\"" << cell->runs
          << " runs; normalized rank " << ReadableNumber(cell->normalized_rank, 3) << "\">"
          << cell->rank << "/" << cell->of << " <span class=\"hits\">"
          << ReadableNumber(cell->median) << "</span></td>";
    }
    out << "<td>"
        << (on == problems.size() ? ReadableNumber(sum / static_cast<double>(on), 3)
                                  : std::string("-"))
        << "</td></tr>\n";
  }
  out << "</tbody></table>\n";
  return out.str();
}

std::string ScoreTableHtml(const SuiteFriedman& f, const std::vector<std::string>& mine) {
  std::ostringstream out;
  out << "<table id=\"suite-score\" class=\"numbers\"><thead><tr><th>optimizer</th><th>mean "
         "rank</th><th>mean normalized rank</th><th>p against the best</th><th>Holm p</th>"
         "</tr></thead>\n<tbody>\n";
  for (const auto& s : f.scores) {
    out << "<tr>" << Optimizer(mine, s.optimizer) << "<td>" << ReadableNumber(s.mean_rank, 3)
        << "</td><td>" << ReadableNumber(s.mean_normalized_rank, 3) << "</td><td>"
        << ReadableNumber(s.p, 3) << "</td><td>" << ReadableNumber(s.holm_p, 3) << "</td></tr>\n";
  }
  out << "</tbody></table>\n";
  return out.str();
}

// The problems: field, objective, budget, seeds, targets, why it is in the suite, and a link to
// the problem's own report page where one was written (gaitopt report DIR/<problem>).
std::string ProblemsHtml(const SuitePageSpec& spec, const Json& record) {
  const fs::path page_dir =
      spec.page_dir.empty() ? fs::path(spec.suite) / "report" : fs::path(spec.page_dir);
  std::ostringstream out;
  out << "<table id=\"suite-problems\"><thead><tr><th>problem</th><th>field</th><th>objective"
         "</th><th>budget</th><th>seeds</th><th>targets</th><th class=\"text\">why it is in the "
         "suite</th><th class=\"text\">its campaign</th></tr></thead>\n<tbody>\n";
  for (const auto& p : record["problems"]) {
    const std::string folder = p.value("folder", p.value("name", ""));
    const fs::path report = fs::path(spec.suite) / folder / "report" / "index.html";
    std::string campaign = "<code>gaitopt report " +
                           HtmlText((fs::path(spec.suite) / folder).string()) +
                           "</code> draws its page";
    if (fs::exists(report)) {
      const fs::path link = fs::relative(fs::absolute(report), fs::absolute(page_dir));
      campaign = "<a href=\"" + HtmlText(link.generic_string()) + "\">its report page</a>";
    }
    Json settings = p.value("objective_settings", Json::object());
    std::string instance;
    if (settings.contains("objective.instance"))
      instance = " (instance " + settings["objective.instance"].get<std::string>() + ")";
    out << "<tr><td class=\"text\">" << HtmlText(p.value("name", "")) << "</td><td class=\"text\">"
        << HtmlText(p.value("reference", "")) << "</td><td class=\"text\">"
        << HtmlText(p.value("objective", "") + instance) << "</td><td>" << p.value("budget", 0L)
        << "</td><td>" << p.value("seeds", 0) << "</td><td>" << HtmlText(Targets(p))
        << "</td><td class=\"wins\">" << HtmlText(p.value("reason", ""))
        << "</td><td class=\"text\">" << campaign << "</td></tr>\n";
  }
  out << "</tbody></table>\n";
  return out.str();
}

}  // namespace

bool IsSuiteFolder(const std::string& dir) {
  return fs::is_regular_file(fs::path(dir) / "suite.json");
}

std::string SuiteScoreInWords(const std::vector<SuiteProblemRecords>& problems) {
  const std::vector<std::string> common = CommonOptimizers(problems);
  if (common.size() < 2)
    return "Fewer than two optimizers ran on every problem: there is no aggregated score.";
  const SuiteFriedman f = SuiteScores(problems, common);
  std::ostringstream out;
  out << "The Friedman test over the " << f.problems << " problems (the blocks) of the "
      << f.optimizers << " optimizers that ran on every one, each ranked on each problem by its "
      << "median final value: chi\u00b2 = " << ReadableNumber(f.chi2, 3) << ", df "
      << f.optimizers - 1 << ", p = " << ReadableNumber(f.p, 3) << ". ";
  const std::string best = f.scores[0].optimizer;
  std::vector<std::string> decided;
  for (size_t j = 1; j < f.scores.size(); ++j)
    if (f.scores[j].holm_p < 0.05) decided.push_back(f.scores[j].optimizer);
  if (f.p >= 0.05) {
    out << "At p \u2265 0.05 the ranks do not differ detectably across these problems: the "
           "suite does not decide a best generalist. "
        << best << " has the best mean rank (" << ReadableNumber(f.scores[0].mean_rank, 3) << ").";
  } else {
    out << "The ranks differ across the problems (p < 0.05). " << best
        << " has the best mean rank (" << ReadableNumber(f.scores[0].mean_rank, 3) << "); ";
    if (decided.empty()) {
      out << "the post-hoc against it (Dem\u0161ar 2006, Holm over the " << f.optimizers - 1
          << " comparisons) decides none of the others worse.";
    } else {
      out << "the post-hoc against it (Dem\u0161ar 2006, Holm over the " << f.optimizers - 1
          << " comparisons) decides it better than ";
      for (size_t i = 0; i < decided.size(); ++i) out << (i ? ", " : "") << decided[i];
      out << " (Holm p < 0.05) and leaves the rest undecided.";
    }
  }
  if (f.problems < 5)
    out << " With " << f.problems << " problems the test has little power: a difference it "
        << "misses is not shown absent.";
  return out.str();
}

void CheckSuitePageParts(const SuitePageSpec& spec) {
  CheckPageParts(spec.chart_dir, PartsDir(spec), {"report_style.js", "suite.js", "report.css"},
                 "suite page");
}

std::string SuitePageHtml(const SuitePageSpec& spec) {
  if (!IsSuiteFolder(spec.suite))
    throw InputError("'" + spec.suite + "' is not a suite folder (no suite.json)");
  CheckSuitePageParts(spec);
  const Json record = ReadRecordJson(fs::path(spec.suite) / "suite.json");
  std::vector<std::string> mine;
  for (const auto& name : record.value("optimizers", Json::array()))
    if (name.is_string()) mine.push_back(name.get<std::string>());
  std::vector<SuiteProblemRecords> problems;
  for (const auto& p : record.value("problems", Json::array())) {
    const std::string name = p.value("name", "");
    const std::string folder = (fs::path(spec.suite) / p.value("folder", name)).string();
    if (!fs::exists(fs::path(folder) / "manifest.json"))
      throw InputError("problem " + name + " of suite folder '" + spec.suite +
                       "' has no campaign yet (no " + folder + "/manifest.json)");
    if (!HasFinishedRuns(folder))
      throw InputError("problem " + name + "'s campaign " + folder + " has no finished run yet");
    problems.push_back(ReadSuiteProblem(name, folder));
  }
  if (problems.empty()) throw InputError("suite folder '" + spec.suite + "' holds no problem");

  const std::vector<std::string> common = CommonOptimizers(problems);
  const SuiteFriedman f = common.size() >= 2 ? SuiteScores(problems, common) : SuiteFriedman{};
  // Rows: the scored optimizers best first, then this suite's own optimizers missing from some
  // problem, then every other optimizer of any field.
  std::vector<std::string> rows;
  for (const auto& s : f.scores) rows.push_back(s.optimizer);
  for (const auto& name : mine)
    if (!Has(rows, name)) rows.push_back(name);
  for (const auto& c : SuiteTable(problems))
    if (!Has(rows, c.optimizer)) rows.push_back(c.optimizer);

  Json data = {{"suite", record.value("suite", "")}, {"mine", mine}};
  data["fractions"] = SuiteEcdfFractions();
  data["ecdf"] = Json::array();
  for (const auto& e : AggregatedEcdf(problems, common)) {
    Json values = Json::array();
    for (const double v : e.values) values.push_back(std::isfinite(v) ? Json(v) : Json());
    data["ecdf"].push_back({{"optimizer", e.optimizer},
                            {"values", values},
                            {"triples", e.triples},
                            {"mine", Has(mine, e.optimizer)}});
  }
  size_t pairs = 0;
  for (const auto& p : problems) pairs += p.spec.targets.size();
  const std::string dir = PartsDir(spec);
  const std::string title = "gaitopt suite " + record.value("suite", std::string("?"));
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>"
       << HtmlText(title) << "</title>\n<style>\n"
       << ReadTextFile(dir + "/report.css", "the report's style")
       << "td.absent { color: #999; text-align: center; }\n</style>\n</head>\n<body>\n"
       << "<div id=\"gaitopt-report\" class=\"gaitopt-suite\">\n<header><h1>" << HtmlText(title)
       << "</h1>\n<p id=\"status\">" << problems.size() << " problems, " << rows.size()
       << " optimizers (" << common.size() << " on every problem); this suite folder's own ("
       << mine.size() << ", marked &#9733;): ";
  for (size_t i = 0; i < mine.size(); ++i) page << (i ? ", " : "") << HtmlText(mine[i]);
  page << "; status " << HtmlText(record.value("status", "?")) << "</p>\n<nav>"
       << "<a href=\"#score-section\">Score</a><a href=\"#table-section\">Problems &times; "
          "optimizers</a><a href=\"#ecdf-section\">Aggregated ECDF</a><a "
          "href=\"#problems-section\">The problems</a></nav></header>\n";
  page << "<section id=\"score-section\"><h2>Score</h2>\n<p id=\"suite-verdict\">"
       << HtmlText(SuiteScoreInWords(problems))
       << "</p>\n<p class=\"note\">The mean rank is the "
          "Friedman rank among the optimizers that ran on every problem (1 = best on each); the "
          "mean normalized rank is each optimizer's place in each problem's whole field, 0 its "
          "best and 1 its worst, averaged over the problems. The p against the best is "
          "Dem&scaron;ar's (2006) post-hoc z test of the mean ranks, Holm-corrected over the "
          "k - 1 comparisons, as suite_score.csv.</p>\n"
       << (f.scores.empty() ? "" : "<div class=\"wide\">" + ScoreTableHtml(f, mine) + "</div>")
       << "</section>\n";
  page << "<section id=\"table-section\"><h2>Problems &times; optimizers</h2>\n<p "
          "class=\"note\">Each cell: the optimizer's rank among the problem's field by median "
          "final value (runs without a feasible point count as the worst), then that median "
          "(for two objectives the hypervolume), coloured from the field's best (green) to its "
          "worst (red); - where it has no runs. As suite.csv.</p>\n<div class=\"wide\">"
       << TableHtml(problems, rows, mine) << "</div></section>\n";
  page << "<section id=\"ecdf-section\"><h2>Runtime ECDF aggregated over the problems</h2>\n<p "
          "class=\"note\">At each fraction of the budget, the share of an optimizer's (problem, "
          "target, run) triples whose run has reached the target by then: "
       << pairs << " (problem, target) pairs of " << problems.size()
       << " problems, the targets each problem's own (below), the budget as the unit of time "
          "because the problems' budgets differ (COCO's aggregation, without its simulated "
          "restarts). As suite_ecdf.csv; the optimizers that ran on every problem.</p>\n"
       << "<figure class=\"gr-chart\"><div class=\"gr-canvas\"><canvas id=\"suite-ecdf\">"
          "</canvas></div></figure>\n</section>\n";
  page << "<section id=\"problems-section\"><h2>The problems</h2>\n<div class=\"wide\">"
       << ProblemsHtml(spec, record) << "</div></section>\n</div>\n";
  page << "<script type=\"application/json\" id=\"gaitopt-suite-data\">"
       << JsonScriptSafe(data.dump()) << "</script>\n<script>"
       << ScriptSafe(ReadTextFile(ChartScript(spec), "Chart.js")) << "</script>\n<script>"
       << ScriptSafe(ReadTextFile(dir + "/report_style.js", "the report's chart styles"))
       << "</script>\n<script>" << ScriptSafe(ReadTextFile(dir + "/suite.js", "the suite script"))
       << "</script>\n</body>\n</html>\n";
  return page.str();
}

}  // namespace gaitopt::results
