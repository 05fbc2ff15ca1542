// Runs of optimizers that live outside gaitopt (Python, another process), recorded into a
// campaign exactly like built-in runs, and the refresh of a campaign's summaries.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "objective/budgeted_problem.hpp"
#include "objective/problem.hpp"
#include "objective/thread_pool.hpp"
#include "optimizers/optimizer.hpp"
#include "results/campaign_report.hpp"
#include "results/manifest.hpp"
#include "results/run_files.hpp"

namespace gaitopt::experiments {

// The objective settings of a problem as recorded in run.json and the campaign's identity
// (every gait setting as text; empty for test functions).
std::vector<std::pair<std::string, std::string>> ObjectiveSettingsText(
    const objective::Problem& problem);

// One external run of campaign DIR: a budgeted problem whose every evaluation is traced.
// The constructor checks that the campaign exists, that `problem` and `budget` are the
// campaign's (objective, dimension, settings, budget), that `name` is a valid external name
// (not one of the campaign's built-in optimizers) and that runs/<name>/<seed> holds no record;
// it throws objective::InputError naming the problem otherwise. Nothing is written before
// Record().
class ExternalRun {
 public:
  ExternalRun(std::string campaign_dir, std::string name, std::uint64_t seed,
              const objective::Problem& problem, long budget, int threads = 1);

  objective::BudgetedProblem& Budgeted() { return *budgeted_; }
  const objective::BudgetedProblem& Budgeted() const { return *budgeted_; }
  // runs/<name>/<seed> of the campaign.
  const std::string& Folder() const { return folder_; }

  // Writes trace.csv, best.json, run.json through results::RecordRun (optimizer `name`, the given
  // options, termination budget_exhausted when the budget was spent, stalled otherwise) and
  // adds `name` to the manifest's "external" list (through results::UpdateManifest: a campaign
  // running meanwhile keeps it). Throws objective::InputError when no evaluation was made (nothing
  // written). Returns the run's result.
  optimizers::RunResult Record(const optimizers::OptionValues& options,
                               const std::vector<std::string>& command);

 private:
  std::string campaign_dir_, name_, folder_;
  std::uint64_t seed_;
  const objective::Problem& problem_;
  long budget_;
  int threads_;
  std::unique_ptr<objective::ThreadPool> pool_;
  results::TraceRecorder trace_;
  std::unique_ptr<objective::BudgetedProblem> budgeted_;
  std::chrono::steady_clock::time_point start_;
  bool recorded_ = false;
};

// Rewrites DIR's summary.csv and stats.csv (and ioh/ when it exists) from the run records it
// holds, external runs included; the runs and the manifest's configuration are untouched. With
// a control, also DIR/results::ControlCsvName(control): the control against each other optimizer
// (results::AgainstControl); the control is recorded in the manifest ("controls"), so that every
// later summary (compare, an extension, summarize) rewrites that file too. Returns what the reports
// were computed from. Throws objective::InputError when DIR holds no campaign or the control is
// empty or has no runs in it (then nothing is written).
struct RefreshOutcome {
  results::ReportSpec report;
  std::vector<results::RunRecord> runs;
};
RefreshOutcome RefreshCampaign(const std::string& campaign_dir,
                               const std::optional<std::string>& control = std::nullopt);

}  // namespace gaitopt::experiments
