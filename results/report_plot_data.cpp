#include "results/report_plot_data.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "objective/problem.hpp"
#include "results/best_so_far.hpp"
#include "results/files.hpp"
#include "results/summary_statistics.hpp"

namespace gaitopt::results {

using Json = nlohmann::json;

namespace {

// Median and quartiles of the runs' values (NaN: no feasible point yet, the worst), as
// summary.csv's statistics.
void AddQuartiles(const ReportSpec& spec, const std::vector<double>& values, Json& into) {
  const FinalStats s = SummarizeValues(spec, values);
  into["median"].push_back(JsonNumber(s.median));
  into["q25"].push_back(JsonNumber(s.q25));
  into["q75"].push_back(JsonNumber(s.q75));
}

Json Quartiles(const ReportSpec& spec, const std::vector<const RunRecord*>& runs,
               const std::vector<long>& at) {
  Json out = {{"median", Json::array()}, {"q25", Json::array()}, {"q75", Json::array()}};
  for (const long evaluation : at) {
    std::vector<double> values;
    for (const RunRecord* r : runs) values.push_back(ValueAt(*r, evaluation));
    AddQuartiles(spec, values, out);
  }
  return out;
}

// The first hit of each target (easiest first) by one run: FirstHit for each, found in one pass
// (a best-so-far value that reaches a target reaches every easier one, and keeps reaching it).
std::vector<long> FirstHits(const ReportSpec& spec, const RunRecord& run,
                            const std::vector<double>& targets) {
  std::vector<long> hits(targets.size(), 0);
  size_t i = 0;
  for (size_t k = 0; k < targets.size(); ++k) {
    while (i < run.best_feasible.size() && !ReachesTarget(spec, run.best_feasible[i], targets[k]))
      ++i;
    if (i == run.best_feasible.size()) break;
    hits[k] = static_cast<long>(i) + 1;
  }
  return hits;
}

}  // namespace

std::vector<long> CurveCheckpoints(long budget) {
  std::vector<long> at;
  if (budget <= 0) return at;
  if (budget <= 120) {
    for (long e = 1; e <= budget; ++e) at.push_back(e);
    return at;
  }
  constexpr int kSteps = 100;
  for (int k = 0; k <= kSteps; ++k)
    at.push_back(std::lround(std::pow(static_cast<double>(budget), k / double(kSteps))));
  for (const double f : kBudgetFractions) at.push_back(BudgetCheckpoint(budget, f));
  at.push_back(budget);
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  at.erase(std::remove_if(at.begin(), at.end(), [&](long e) { return e < 1 || e > budget; }),
           at.end());
  return at;
}

ChartTargets ChartTargetsOf(const ReportSpec& spec, const std::vector<const RunRecord*>& runs) {
  ChartTargets targets;
  bool any = false;
  double easy = 0, hard = 0;  // costs: easy the largest first feasible, hard the smallest final
  for (const RunRecord* r : runs) {
    const auto first = std::find_if(r->best_feasible.begin(), r->best_feasible.end(),
                                    [](double v) { return std::isfinite(v); });
    if (first == r->best_feasible.end()) continue;
    const double first_cost = ReportCost(spec, *first);
    const double last_cost = ReportCost(spec, r->best_feasible.back());
    easy = any ? std::max(easy, first_cost) : first_cost;
    hard = any ? std::min(hard, last_cost) : last_cost;
    any = true;
  }
  if (!any) return targets;
  const double from = objective::ToCost(spec.sense, easy), to = objective::ToCost(spec.sense, hard);
  if (from == to) {
    targets.values = {from};
    return targets;
  }
  targets.log = spec.sense == objective::Sense::kMinimize && to > 0 && from >= 10 * to;
  for (int k = 0; k < kChartTargets; ++k) {
    const double s = k / double(kChartTargets - 1);
    targets.values.push_back(targets.log ? from * std::pow(to / from, s) : from + (to - from) * s);
  }
  targets.values.front() = from;
  targets.values.back() = to;
  return targets;
}

void AddReportCurves(const ReportSpec& spec, const std::vector<RunRecord>& runs, Json& data) {
  std::vector<std::string> names;
  std::vector<const RunRecord*> covered;
  for (const auto& o : data["optimizers"]) {
    names.push_back(o["name"].get<std::string>());
    for (const RunRecord* r : RunsOf(runs, names.back())) covered.push_back(r);
  }
  const std::vector<long> checkpoints = CurveCheckpoints(spec.budget);
  std::vector<long> fixed;
  for (const double f : kBudgetFractions) fixed.push_back(BudgetCheckpoint(spec.budget, f));
  const ChartTargets chart = ChartTargetsOf(spec, covered);
  Json chart_values = Json::array();
  for (const double t : chart.values) chart_values.push_back(JsonNumber(t));
  data["checkpoints"] = checkpoints;
  data["fixed_budgets"] = fixed;
  data["chart_targets"] = {{"values", chart_values}, {"spacing", chart.log ? "log" : "linear"}};
  std::vector<RunRecord> hypervolume_runs;
  ReportSpec hypervolume_spec;
  if (spec.objectives.size() == 2)
    std::tie(hypervolume_spec, hypervolume_runs) = HypervolumeView(spec, runs);
  // The reference field's archived runs (its header) and which optimizers are this campaign's.
  if (!spec.reference.empty()) {
    data["reference"] = {{"name", spec.reference},
                         {"optimizers", spec.reference_optimizers.size()},
                         {"runs", spec.reference_runs}};
  }
  for (size_t k = 0; k < names.size(); ++k) {
    Json& o = data["optimizers"][k];
    if (!spec.reference.empty()) {
      const auto& field = spec.reference_optimizers;
      o["mine"] = std::find(field.begin(), field.end(), names[k]) == field.end();
    }
    if (spec.variants.count(names[k])) o["base"] = spec.variants.at(names[k]);
    const std::vector<const RunRecord*> mine = RunsOf(runs, names[k]);
    std::vector<long> used;
    for (const RunRecord* r : mine) used.push_back(r->evaluations);
    o["convergence"] = Quartiles(spec, mine, checkpoints);
    o["fixed_budget"] = Quartiles(spec, mine, fixed);
    Json targets = Json::array();
    for (const double t : spec.targets) {
      std::vector<long> first;
      for (const RunRecord* r : mine) first.push_back(FirstHit(spec, *r, t));
      const TargetHits hits = SummarizeHits(first, used);
      targets.push_back({{"target", JsonNumber(t)},
                         {"runs", hits.runs},
                         {"successes", hits.successes},
                         {"median_evaluations", JsonNumber(hits.median_evaluations)},
                         {"ert", JsonNumber(hits.ert)}});
    }
    o["targets"] = targets;
    std::vector<std::vector<long>> hits;  // per run, per chart target
    for (const RunRecord* r : mine) hits.push_back(FirstHits(spec, *r, chart.values));
    Json ert = Json::array(), successes = Json::array();
    for (size_t t = 0; t < chart.values.size(); ++t) {
      std::vector<long> first;
      for (const auto& of_run : hits) first.push_back(of_run[t]);
      const TargetHits h = SummarizeHits(first, used);
      ert.push_back(JsonNumber(h.ert));
      successes.push_back(h.successes);
    }
    o["ert_curve"] = {{"ert", ert}, {"successes", successes}};
    Json ecdf = Json::array();
    const double pairs = static_cast<double>(mine.size() * chart.values.size());
    for (const long at : checkpoints) {
      size_t reached = 0;
      for (const auto& of_run : hits)
        for (const long h : of_run) reached += h > 0 && h <= at;
      ecdf.push_back(pairs > 0 ? JsonNumber(static_cast<double>(reached) / pairs) : Json());
    }
    o["ecdf"] = ecdf;
    // Each run's best-so-far at each change ([evaluation, value]), its seed and the evaluations
    // it used: the page's views at any target or budget and its per-run curves read these.
    Json per_run = Json::array();
    for (const RunRecord* r : mine) {
      Json changes = Json::array();
      for (const auto& [evaluation, value] : BestSoFarChanges(r->best_feasible))
        changes.push_back({evaluation, JsonNumber(value)});
      per_run.push_back({{"seed", r->seed}, {"evaluations", r->evaluations}, {"best", changes}});
    }
    o["run_traces"] = per_run;
    if (!hypervolume_runs.empty())
      o["hypervolume_convergence"] =
          Quartiles(hypervolume_spec, RunsOf(hypervolume_runs, names[k]), checkpoints);
  }
  // Every pair's test on the final values (stats.csv's; for two objectives on the hypervolumes),
  // for the page's p-value matrix and its control chosen in the page (Holm recomputed there over
  // the k - 1 pairs of that control from the raw p-values).
  const bool by_hypervolume = !hypervolume_runs.empty();
  Json pairs = Json::array();
  for (const auto& pair : Pairwise(by_hypervolume ? hypervolume_spec : spec,
                                   by_hypervolume ? hypervolume_runs : runs)) {
    pairs.push_back({{"a", pair.a},
                     {"b", pair.b},
                     {"p", JsonNumber(pair.test.p)},
                     {"holm_p", JsonNumber(pair.p_holm)},
                     {"a12", JsonNumber(pair.a12)}});
  }
  data["pairwise"] = pairs;
  data["pairwise_value"] = by_hypervolume ? "hypervolume" : "final value";
}

}  // namespace gaitopt::results
