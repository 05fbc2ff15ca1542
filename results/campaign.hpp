// Head-to-head campaigns: (optimizer x seed) grids run in parallel, recorded, resumable.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "objective/problem.hpp"
#include "optimizers/optimizer.hpp"

namespace gaitopt::results {

// Everything that determines a campaign's records (its identity for resuming).
struct CampaignConfig {
  std::vector<std::string> optimizers{"ssga", "cmaes", "crs2", "isres"};
  long budget = 1000;
  // Repetitions; repetition i (0-based) runs every optimizer with seed first_seed + i.
  int seeds = 5;
  std::uint64_t first_seed = 1;
  std::string objective = "gait";
  int dimension = 65;
  // Every objective setting as text (gait) and the optimizer settings given by the user.
  std::vector<std::pair<std::string, std::string>> objective_settings;
  optimizers::OptionValues optimizer_settings;
  // Fitness targets for success rates / ECDFs (in the problem's sense).
  std::vector<double> targets;

  // The canonical JSON of the configuration, with every optimizer's options resolved.
  nlohmann::json ToJson() const;
};

// Folder of one run: DIR/runs/<optimizer with '>' as '+'>/<seed>.
std::string RunFolder(const std::string& out, const std::string& optimizer, std::uint64_t seed);

// Live counters for a progress display (updated from the worker threads).
struct CampaignProgress {
  std::atomic<long> runs_done{0}, runs_total{0}, runs_skipped{0};
  std::atomic<long> evaluations_done{0}, evaluations_total{0};
  std::mutex mutex;
  // Best feasible value so far per optimizer (guarded by mutex).
  std::map<std::string, double> best;
  // One line per finished run found damaged and run again (guarded by mutex).
  std::vector<std::string> redone;
};

// Runs every (optimizer, seed) pair whose run.json is not yet in `out`, on `threads` threads
// (one run per thread; leftover threads go to batch evaluation inside runs). Each run's files
// are written atomically when it finishes, run.json last, so an interrupted campaign loses at
// most the runs in progress. Records do not depend on `threads`. A finished run whose records
// are damaged (ReadRun refuses them) is moved to DIR/damaged/<optimizer>/<seed>[.k], named in
// progress->redone, and run again.
void RunCampaign(const CampaignConfig& config, const objective::Problem& problem,
                 const std::string& out, int threads, const nlohmann::json& context,
                 CampaignProgress* progress);

}  // namespace gaitopt::results
