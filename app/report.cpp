// gaitopt report DIR: a campaign's report page (DIR/report/index.html) from its records: the
// figures of gaitopt plot, and the best gait replayed (and the manual gait) for the viewer.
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
  options.add_options()("dir", po::value<std::string>()->required(), "DIR: a campaign folder")(
      "out", po::value<std::string>(), "DIR: new folder for the report (default DIR/report)")(
      "no-manual", "do not show the manual gait as a ghost beside the best gait");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  if (argc < 2) throw UsageError("report needs a folder: gaitopt report DIR (see --help)");
  if (!ParseCommandLine(argc, argv, options,
                        "Usage: gaitopt report DIR [--out DIR/report]\n"
                        "Writes OUT/index.html: the ranked table and statistics, the figures "
                        "(drawn by gaitopt plot),\nthe configuration and identity, and the best "
                        "gait's walk viewer (replayed into OUT/best,\nthe manual gait into "
                        "OUT/manual). One file that works offline.",
                        &vm, &positional)) {
    return 0;
  }
  experiments::CampaignReportSpec spec;
  spec.campaign = vm["dir"].as<std::string>();
  if (vm.count("out")) spec.out = vm["out"].as<std::string>();
  spec.manual = !vm.count("no-manual");
  spec.command = CommandLine(argc, argv, "report");
  const experiments::CampaignReportOutcome o = experiments::RunReport(spec);
  std::cout << "best gait: " << o.best.optimizer << " seed " << o.best.seed << ", " << o.best.value
            << "\nwrote " << o.page << " (" << o.bytes / 1024 << " kB)\n";
  return 0;
}

}  // namespace gaitopt::app
