// The campaign report page: one self-contained index.html (images and three.js inlined) with the
// ranked table and statistics, the figures of gaitopt plot, the configuration and identity, and
// the best gait's walk viewer. It reads the campaign's records and never re-simulates.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "objective/gait_settings.hpp"
#include "objective/input_error.hpp"
#include "results/walk_page.hpp"

namespace gaitopt::results {

// The report's inputs.
struct ReportPageSpec {
  // The campaign folder (compare --out).
  std::string campaign;
  // The viewer: replay folders of the best gait (and e.g. the manual gait as a ghost); no
  // viewer when viewer.replays is empty.
  WalkPageSpec viewer;

  // The first problem in words, or nullopt when valid.
  std::optional<objective::InputError> Validate() const;
};

// The campaign's best finished run by final best feasible value (in the campaign's sense).
struct BestRun {
  std::string optimizer;
  std::uint64_t seed = 0;
  double value = 0;
  // Its run folder (DIR/runs/<optimizer>/<seed>).
  std::string folder;
};
// Throws objective::InputError when no finished run found a feasible point.
BestRun FindBestRun(const std::string& campaign);

// The gait settings the campaign ran with (its manifest's objective_settings); InputError when
// the campaign is not on the gait.
objective::GaitSettings CampaignGaitSettings(const std::string& campaign);

// The page as text. Figures (convergence.png, final.png, ecdf.png) are taken from the campaign
// folder when present (gaitopt plot draws them); a missing one is named on the page.
std::string ReportPageHtml(const ReportPageSpec& spec);

// Writes ReportPageHtml to `out` atomically; an existing `out` is refused (InputError).
size_t WriteReportPage(const ReportPageSpec& spec, const std::string& out);

}  // namespace gaitopt::results
