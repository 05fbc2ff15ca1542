// gaitopt report DIR: a campaign's report page (DIR/report/index.html) from its records: the
// figures of gaitopt plot, and the best gait replayed (and the manual gait) for the viewer.
#include <filesystem>
#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/python_tools.hpp"
#include "app/run_setup.hpp"
#include "experiments/replay.hpp"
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
  const std::string dir = vm["dir"].as<std::string>();
  if (!fs::exists(fs::path(dir) / "manifest.json"))
    throw UsageError("'" + dir + "' is not a campaign folder (no manifest.json)");
  const std::string out = vm.count("out") ? vm["out"].as<std::string>() : dir + "/report";
  results::CheckFreshOutput(out);
  const results::BestRun best = results::FindBestRun(dir);
  const objective::GaitSettings settings = results::CampaignGaitSettings(dir);
  // The figures first (gaitopt plot's script), so a failure leaves no report folder.
  if (RunPythonScript(ScriptPath("plot.py"), {dir}) != 0)
    throw UsageError("the plot script failed on " + dir);
  const results::ReportPageSpec spec = experiments::ReplayReportGaits(
      dir, best, settings, out, !vm.count("no-manual"), CommandLine(argc, argv, "report"));
  const size_t bytes = results::WriteReportPage(spec, out + "/index.html");
  std::cout << "best gait: " << best.optimizer << " seed " << best.seed << ", " << best.value
            << "\nwrote " << out << "/index.html (" << bytes / 1024 << " kB)\n";
  return 0;
}

}  // namespace gaitopt::app
