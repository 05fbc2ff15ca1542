// gaitopt summarize DIR [--control NAME]: rewrites a campaign's summary.csv and stats.csv (and
// its controls' stats_vs_NAME.csv) from its run records, external runs (gaitopt.record_run)
// included, and prints the ranked table (and the control's table).
#include <filesystem>
#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "experiments/external_run.hpp"
#include "results/campaign_report.hpp"
#include "results/manifest.hpp"
#include "results/ranked_table.hpp"

namespace gaitopt::app {

int RunSummarize(int argc, char** argv) {
  po::options_description options("gaitopt summarize options");
  options.add_options()("dir", po::value<std::string>()->required(), "DIR: a campaign folder")(
      "control", po::value<std::string>(),
      "NAME: also test NAME against each other optimizer, Holm over those pairs only "
      "(DIR/stats_vs_NAME.csv)")(
      "targets", po::value<std::string>(),
      "a,b,...: print the fixed-target view at these targets instead (CSV: optimizer, target, "
      "runs, successes, median_evaluations, ert) and write nothing");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  if (argc < 2) throw UsageError("summarize needs a folder: gaitopt summarize DIR (see --help)");
  if (!ParseCommandLine(argc, argv, options,
                        "Usage: gaitopt summarize DIR [--control NAME | --targets a,b,...]\n"
                        "Rewrites DIR's summary.csv and stats.csv (and ioh/ when present) from "
                        "its finished runs,\nthe external ones recorded with gaitopt.record_run "
                        "included, and prints the ranked table.\nThe runs and the campaign's "
                        "configuration are untouched.",
                        &vm, &positional)) {
    return 0;
  }
  const std::string dir = vm["dir"].as<std::string>();
  if (!std::filesystem::is_directory(dir))
    throw UsageError("'" + dir + "' is not a folder: expected a campaign folder");
  if (vm.count("targets")) {
    const std::vector<double> targets = ParseTargetList(vm["targets"].as<std::string>());
    const results::ReportSpec report = results::ReadReportSpec(dir);
    std::cout << results::TargetTableCsv(report, results::ReadRuns(dir, report), targets);
    return 0;
  }
  std::optional<std::string> control;
  if (vm.count("control")) control = vm["control"].as<std::string>();
  const experiments::RefreshOutcome outcome = experiments::RefreshCampaign(dir, control);
  std::cout << results::RankedTable(outcome.report, outcome.runs);
  if (control) std::cout << "\n" << results::ControlTable(outcome.report, outcome.runs, *control);
  std::string files = "summary.csv,stats.csv";
  for (const auto& name : outcome.report.controls) files += "," + results::ControlCsvName(name);
  std::cout << "wrote " << dir << "/{" << files << "}\n";
  return 0;
}

}  // namespace gaitopt::app
