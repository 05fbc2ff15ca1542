#include "results/figures.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "results/manifest.hpp"
#include "results/run_folder.hpp"
#include "results/summary_statistics.hpp"
#include "results/tools.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;
using objective::InputError;

namespace {

std::string PlotScript() {
  if (const char* env = std::getenv("GAITOPT_PLOT_SCRIPT")) return env;
  return ScriptPath("plot.py");
}

}  // namespace

void CheckPlotSpec(const PlotSpec& spec) {
  const std::string& dir = spec.dir;
  if (!fs::exists(dir)) throw InputError("'" + dir + "' does not exist: expected a gaitopt folder");
  bool known = false;
  for (const char* marker :
       {"manifest.json", "sweep.json", "sensitivity.json", "replay.json", "calibration.json"})
    known = known || fs::exists(fs::path(dir) / marker);
  if (!known) {
    throw InputError("'" + dir +
                     "' is not a gaitopt folder: expected a campaign (manifest.json), sweep "
                     "(sweep.json), sensitivity (sensitivity.json), replay (replay.json) or "
                     "calibration (calibration.json)");
  }
  std::vector<fs::path> campaigns;
  if (fs::exists(fs::path(dir) / "manifest.json")) campaigns.push_back(dir);
  if (fs::exists(fs::path(dir) / "sweep.json")) {
    for (const auto& entry : fs::directory_iterator(dir))
      if (fs::exists(entry.path() / "manifest.json")) campaigns.push_back(entry.path());
  }
  if (!spec.only.empty()) {
    if (!fs::exists(fs::path(dir) / "manifest.json"))
      throw InputError("optimizers applies to a campaign folder (manifest.json), not '" + dir +
                       "'");
    objective::CheckNoRepeats(spec.only, "optimizers");
  }
  for (const auto& campaign : campaigns) {
    try {
      const ReportSpec report = ReadReportSpec(campaign.string());
      const auto runs = ReadRuns(campaign.string(), report);
      for (const auto& name : spec.only) {
        if (!RunsOf(runs, name).empty()) continue;
        const std::string with_runs = OptimizersWithRuns(report, runs);
        throw InputError("optimizers item '" + name + "' has no finished runs in " +
                         campaign.string() + ": expected some of " +
                         (with_runs.empty() ? "(none has finished runs yet)" : with_runs));
      }
    } catch (const RecordError& e) {
      throw InputError(std::string(e.what()) + ": cannot plot " + campaign.string() +
                       " (resume the campaign with the same command to redo damaged runs)");
    }
  }
  if (spec.weighted && !fs::exists(fs::path(*spec.weighted) / "manifest.json"))
    throw InputError("weighted '" + *spec.weighted +
                     "' is not a campaign folder (no manifest.json)");
}

void Plot(const PlotSpec& spec) {
  CheckPlotSpec(spec);
  const std::string script = PlotScript();
  if (!fs::exists(script))
    throw InputError("plot script not found at " + script + " (set GAITOPT_PLOT_SCRIPT)");
  std::vector<std::string> args{spec.dir};
  if (spec.weighted) args.insert(args.end(), {"--weighted", *spec.weighted});
  if (!spec.only.empty()) {
    std::string list;
    for (const auto& name : spec.only) list += (list.empty() ? "" : ",") + name;
    args.insert(args.end(), {"--only", list});
  }
  const int code = RunPythonScript(script, args);
  if (code == 0) return;
  if (code == 2) throw InputError("the plot script refused " + spec.dir + " (" + script + ")");
  throw std::runtime_error("the plot script failed on " + spec.dir + " (" + script + ", exit " +
                           std::to_string(code) + ")");
}

}  // namespace gaitopt::results
