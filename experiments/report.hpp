// gaitopt report as a library call: a campaign's page, with its figures drawn and its best gait
// (and the manual gait) replayed beside it. Composition lives here, above what it composes: the
// page (results/report_page) only reads records.
#pragma once

#include <string>
#include <vector>

#include "results/report_page.hpp"

namespace gaitopt::experiments {

/// A report to write.
struct CampaignReportSpec {
  /// The campaign folder (compare --out).
  std::string campaign;
  /// New folder for index.html and the replays (default: campaign + "/report").
  std::string out;
  /// Show the manual gait as a ghost beside the best gait.
  bool manual = true;
  /// Recorded in the replays' context blocks.
  std::vector<std::string> command;
};

/// What RunReport wrote.
struct CampaignReportOutcome {
  results::BestRun best;
  /// out + "/index.html" and its size.
  std::string page;
  size_t bytes = 0;
};

/// Draws the campaign's figures (results::Plot), replays its best gait (and the manual gait)
/// into OUT/best and OUT/manual and writes OUT/index.html. Checks first (a campaign folder, a new
/// `out`, a finished feasible run, a walking objective), so a refusal leaves nothing written.
/// Throws objective::InputError.
CampaignReportOutcome RunReport(const CampaignReportSpec& spec);

}  // namespace gaitopt::experiments
