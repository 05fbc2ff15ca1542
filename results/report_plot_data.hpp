// The curves of a campaign's plot data that its report page charts: median best-so-far with its
// IQR at checkpoints, the fixed-budget values, the ERT at the campaign's targets and against a
// range of targets, and the ECDF of (run, target) pairs, computed from the run records with the
// summary statistics' functions (SummarizeValues, FirstHit, SummarizeHits), so that the page and
// summary.csv agree. CampaignPlotData adds them; docs/records.md ("Plot data") has the fields.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/run_folder.hpp"

namespace gaitopt::results {

/// The evaluations at which the curves are sampled, ascending, each once: every evaluation when
/// the budget is at most 120, else 1, the budget, the fixed budgets (kBudgetFractions) and about
/// 100 log-spaced evaluations between.
std::vector<long> CurveCheckpoints(long budget);

/// The number of targets of the ECDF and the ERT curve (as COCO's and gaitopt plot's ECDF).
inline constexpr int kChartTargets = 51;

/// The targets of the ECDF and of the ERT curve, easiest first: kChartTargets values from the
/// worst first feasible value of the runs (every run with a feasible point reaches it at its
/// first one) to the best value found (reached by the best run), log-spaced when minimizing
/// positive values that span at least a factor of 10, else evenly spaced; one value when the two
/// are equal; none when no run found a feasible point.
struct ChartTargets {
  std::vector<double> values;
  bool log = false;
};
ChartTargets ChartTargetsOf(const ReportSpec& spec, const std::vector<const RunRecord*>& runs);

/// Adds the curves to a campaign's plot data `data` (CampaignPlotData's, whose "optimizers"
/// name the optimizers of `runs` to cover): "checkpoints", "fixed_budgets" (the evaluations of
/// kBudgetFractions), "chart_targets" ({"values", "spacing": "log" or "linear"}) and per optimizer
/// "convergence" and "fixed_budget" ({"median", "q25", "q75"} at the checkpoints and the fixed
/// budgets), "targets" (per campaign target: "target", "runs", "successes",
/// "median_evaluations", "ert"), "ert_curve" ({"ert", "successes"} per chart target) and "ecdf"
/// (the fraction of (run, chart target) pairs reached at each checkpoint); for two objectives
/// "hypervolume_convergence" as "convergence". Numbers that are not finite are null.
void AddReportCurves(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                     nlohmann::json& data);

}  // namespace gaitopt::results
