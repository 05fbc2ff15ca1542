// gaitopt report DIR: a campaign's report page (DIR/report/index.html) from its records, for any
// campaign: tables, interactive charts (Chart.js, inlined) and, where the campaign walks, the
// best gait replayed (and the manual gait) for the viewer.
#include "experiments/report.hpp"

#include <filesystem>
#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/run_setup.hpp"
#include "results/report_page.hpp"
#include "results/run_files.hpp"

namespace gaitopt::app {

namespace fs = std::filesystem;

int RunReport(int argc, char** argv) {
  po::options_description options("gaitopt report options");
  options.add_options()("dir", po::value<std::string>()->required(),
                        "DIR: a campaign folder, or a suite folder (gaitopt suite --out)")(
      "out", po::value<std::string>(), "DIR: new folder for the report (default DIR/report)")(
      "control", po::value<std::vector<std::string>>()->composing(),
      "NAME: compare this optimizer with every other one (Holm over those pairs, as summarize "
      "--control); repeatable; default: the campaign's recorded controls, else the best-ranked")(
      "no-manual", "do not show the manual gait as a ghost beside the best gait");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  if (argc < 2) throw UsageError("report needs a folder: gaitopt report DIR (see --help)");
  if (!ParseCommandLine(
          argc, argv, options,
          "Usage: gaitopt report DIR [--out DIR/report] [--control NAME]...\n"
          "Writes OUT/index.html for any campaign (gait, gait2, test functions): the ranked "
          "table, the\ncomparisons with a control, the ERT at the campaign's targets, "
          "interactive charts (convergence,\nERT against target, fixed budget, ECDF, final "
          "values; fronts and hypervolume for two\nobjectives), the configuration and "
          "identity, and for the gait the best gait's walk viewer\n(replayed into OUT/best, "
          "the manual gait into OUT/manual). One file that works offline.\nFor a suite folder "
          "(gaitopt suite --out) the suite's page: its score in words, the table\nof problems "
          "x optimizers and the runtime ECDF aggregated over every (problem, target) pair.",
          &vm, &positional)) {
    return 0;
  }
  experiments::CampaignReportSpec spec;
  spec.campaign = vm["dir"].as<std::string>();
  if (vm.count("out")) spec.out = vm["out"].as<std::string>();
  if (vm.count("control")) spec.controls = vm["control"].as<std::vector<std::string>>();
  spec.manual = !vm.count("no-manual");
  spec.command = CommandLine(argc, argv, "report");
  const experiments::CampaignReportOutcome o = experiments::RunReport(spec);
  if (o.suite) {
    std::cout << "the suite's page: score, problems x optimizers, aggregated ECDF\n";
  } else if (o.best) {
    std::cout << "best run: " << o.best->optimizer << " seed " << o.best->seed << ", "
              << o.best->value << (o.walk ? " (its gait in the viewer)" : "") << "\n";
  } else {
    std::cout << "no run found a feasible point\n";
  }
  std::cout << "wrote " << o.page << " (" << o.bytes / 1024 << " kB)\n";
  return 0;
}

}  // namespace gaitopt::app
