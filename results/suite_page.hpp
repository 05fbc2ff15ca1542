// The suite's report page: one self-contained index.html for a suite folder (gaitopt suite --out)
// with the aggregated score and its test said in words, the table of problems x optimizers
// (rank and median on each), the runtime ECDF aggregated over every (problem, target) pair
// (Chart.js, inlined) and the problems with their fields, budgets and targets. It reads the
// suite's records (suite.json and each problem's campaign) and never re-simulates.
#pragma once

#include <string>

#include "results/suite_report.hpp"

namespace gaitopt::results {

/// The suite page's inputs.
struct SuitePageSpec {
  /// The suite folder (gaitopt suite --out): suite.json and one campaign per problem.
  std::string suite;
  /// The folder the page is written into (its links to each problem's own report page are
  /// relative to it); empty: suite + "/report".
  std::string page_dir;
  /// Folder holding chart.min.js (Debian's libjs-chart.js, Chart.js 3).
  std::string chart_dir = "/usr/share/javascript/chart.js";
  /// Folder holding suite.js, report_style.js and report.css; empty: the shipped data/report.
  std::string report_dir;
};

/// True when `dir` holds a suite's record (DIR/suite.json).
bool IsSuiteFolder(const std::string& dir);

/// The score of a suite in words: the Friedman test, the best mean rank and what the post-hoc
/// decides, or why there is no score (fewer than two optimizers on every problem).
std::string SuiteScoreInWords(const std::vector<SuiteProblemRecords>& problems);

/// The page as text (experiments::RunReport writes it for a suite folder). Throws
/// objective::InputError for a folder without suite.json, a problem campaign that is missing or has
/// no finished run, or a missing part of the page (CheckSuitePageParts); RecordError for a damaged
/// record.
std::string SuitePageHtml(const SuitePageSpec& spec);

/// Checks that chart.min.js, suite.js, report_style.js and report.css can be read (InputError
/// naming the path, and for Chart.js the Debian package).
void CheckSuitePageParts(const SuitePageSpec& spec);

}  // namespace gaitopt::results
