#include "experiments/report.hpp"

#include <filesystem>

#include "experiments/replay.hpp"
#include "objective/input_error.hpp"
#include "results/figures.hpp"
#include "results/files.hpp"

namespace gaitopt::experiments {

namespace fs = std::filesystem;

CampaignReportOutcome RunReport(const CampaignReportSpec& spec) {
  const std::string& dir = spec.campaign;
  if (!fs::exists(fs::path(dir) / "manifest.json"))
    throw objective::InputError("'" + dir + "' is not a campaign folder (no manifest.json)");
  const std::string out = spec.out.empty() ? dir + "/report" : spec.out;
  results::CheckFreshOutput(out);
  CampaignReportOutcome outcome;
  outcome.best = results::FindBestRun(dir);
  const objective::GaitSettings settings = results::CampaignGaitSettings(dir);
  // The figures first, so a failure leaves no report folder.
  results::PlotSpec plot;
  plot.dir = dir;
  results::Plot(plot);
  const results::ReportPageSpec page =
      ReplayReportGaits(dir, outcome.best, settings, out, spec.manual, spec.command);
  outcome.page = out + "/index.html";
  outcome.bytes = results::WriteReportPage(page, outcome.page);
  return outcome;
}

}  // namespace gaitopt::experiments
