// gaitopt plot DIR: renders a campaign's PNGs with scripts/plot.py from the files alone.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/python_tools.hpp"
#include "experiments/sweep_values.hpp"
#include "objective/parse.hpp"
#include "results/campaign_report.hpp"
#include "results/summary_statistics.hpp"

namespace gaitopt::app {

namespace fs = std::filesystem;

namespace {

std::string PlotScript() {
  if (const char* env = std::getenv("GAITOPT_PLOT_SCRIPT")) return env;
  return ScriptPath("plot.py");
}

}  // namespace

int RunPlot(int argc, char** argv) {
  po::options_description options("gaitopt plot options");
  options.add_options()("dir", po::value<std::string>()->required(), "DIR: a campaign folder")(
      "weighted", po::value<std::string>(),
      "a single-objective (gait) campaign folder whose runs' best gaits fronts.png places on the "
      "fronts of the two-objective campaign DIR")(
      "optimizers", po::value<std::string>(),
      "A,B,...: a campaign's plots draw only these optimizers (ranked by median, as "
      "always; for a large field)");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  if (argc < 2) throw UsageError("plot needs a folder: gaitopt plot DIR (see --help)");
  if (!ParseCommandLine(
          argc, argv, options,
          "Usage: gaitopt plot DIR [--weighted SINGLE_OBJECTIVE_CAMPAIGN] [--optimizers A,B,...]\n"
          "Campaign: convergence.png, final.png, ecdf.png (and transfer.png after gaitopt\n"
          "transfer; fronts.png for a two-objective campaign, gait2). Sweep: sweep.png. "
          "Sensitivity:\n"
          "sensitivity_heatmap.png and sensitivity_ranking.png, or morris.png. Replay: gait.png,\n"
          "path.png, joints.png. Calibration: calibration_fit.png, calibration_loss.png. From the\n"
          "folder's files alone.",
          &vm, &positional)) {
    return 0;
  }
  const std::string dir = vm["dir"].as<std::string>();
  if (!fs::exists(dir)) throw UsageError("'" + dir + "' does not exist: expected a gaitopt folder");
  bool known = false;
  for (const char* marker :
       {"manifest.json", "sweep.json", "sensitivity.json", "replay.json", "calibration.json"})
    known = known || fs::exists(fs::path(dir) / marker);
  if (!known) {
    throw UsageError(
        "'" + dir +
        "' is not a gaitopt folder: expected a campaign (manifest.json), sweep "
        "(sweep.json), sensitivity (sensitivity.json), replay (replay.json) or calibration "
        "(calibration.json)");
  }
  // The records are checked first: a damaged run is refused with the file named, never drawn.
  std::vector<fs::path> campaigns;
  if (fs::exists(fs::path(dir) / "manifest.json")) campaigns.push_back(dir);
  if (fs::exists(fs::path(dir) / "sweep.json")) {
    for (const auto& entry : fs::directory_iterator(dir))
      if (fs::exists(entry.path() / "manifest.json")) campaigns.push_back(entry.path());
  }
  std::vector<std::string> only;
  if (vm.count("optimizers")) {
    if (!fs::exists(fs::path(dir) / "manifest.json"))
      throw UsageError("--optimizers applies to a campaign folder (manifest.json), not '" + dir +
                       "'");
    only = objective::SplitList(vm["optimizers"].as<std::string>(), "--optimizers");
    objective::CheckNoRepeats(only, "--optimizers");
  }
  for (const auto& campaign : campaigns) {
    try {
      const results::ReportSpec spec = results::ReadReportSpec(campaign.string());
      const auto runs = results::ReadRuns(campaign.string(), spec);
      for (const auto& name : only) {
        if (!results::RunsOf(runs, name).empty()) continue;
        const std::string with_runs = results::OptimizersWithRuns(spec, runs);
        throw UsageError("--optimizers item '" + name + "' has no finished runs in " +
                         campaign.string() + ": expected some of " +
                         (with_runs.empty() ? "(none has finished runs yet)" : with_runs));
      }
    } catch (const results::RecordError& e) {
      throw UsageError(std::string(e.what()) + ": cannot plot " + campaign.string() +
                       " (resume the campaign with the same command to redo damaged runs)");
    }
  }
  const std::string script = PlotScript();
  if (!fs::exists(script))
    throw UsageError("plot script not found at " + script + " (set GAITOPT_PLOT_SCRIPT)");
  const std::string python = FindPython();
  std::string cmd = ShellQuote(python) + " " + ShellQuote(script) + " " + ShellQuote(dir);
  if (vm.count("weighted")) {
    const std::string weighted = vm["weighted"].as<std::string>();
    if (!fs::exists(fs::path(weighted) / "manifest.json"))
      throw UsageError("--weighted '" + weighted + "' is not a campaign folder (no manifest.json)");
    cmd += " --weighted " + ShellQuote(weighted);
  }
  if (!only.empty()) {
    std::string list;
    for (const auto& name : only) list += (list.empty() ? "" : ",") + name;
    cmd += " --only " + ShellQuote(list);
  }
  const int status = std::system(cmd.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "gaitopt: error: the plot script failed (" << cmd << ")\n";
    return WIFEXITED(status) && WEXITSTATUS(status) == 2 ? 2 : 1;
  }
  return 0;
}

}  // namespace gaitopt::app
