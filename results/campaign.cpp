#include "results/campaign.hpp"

#include <algorithm>
#include <filesystem>
#include <thread>

#include "objective/parse.hpp"
#include "optimizers/registry.hpp"
#include "results/campaign_report.hpp"
#include "results/run_files.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;

nlohmann::json CampaignConfig::ToJson() const {
  nlohmann::json resolved = nlohmann::json::object();
  for (const auto& name : optimizers) {
    nlohmann::json options = nlohmann::json::object();
    for (const auto& [k, v] : optimizers::MakeOptimizer(name, optimizer_settings)->Options())
      options[k] = v;
    resolved[name] = options;
  }
  nlohmann::json settings = nlohmann::json::object();
  for (const auto& [k, v] : objective_settings) settings[k] = v;
  std::vector<std::string> target_text;
  for (double t : targets) target_text.push_back(objective::FormatNumber(t));
  return {{"optimizers", optimizers},
          {"budget", budget},
          {"seeds", seeds},
          {"first_seed", first_seed},
          {"objective", objective},
          {"dimension", dimension},
          {"objective_settings", settings},
          {"optimizer_options", resolved},
          {"targets", target_text}};
}

std::string RunFolder(const std::string& out, const std::string& optimizer, std::uint64_t seed) {
  std::string safe = optimizer;
  std::replace(safe.begin(), safe.end(), '>', '+');
  return (fs::path(out) / "runs" / safe / std::to_string(seed)).string();
}

namespace {

// Forwards each evaluation to the run's trace and the shared progress counters.
class ProgressSink : public objective::EvaluationSink {
 public:
  ProgressSink(TraceRecorder& trace, CampaignProgress* progress, std::string optimizer,
               objective::Sense sense)
      : trace_(trace), progress_(progress), optimizer_(std::move(optimizer)), sense_(sense) {}
  void OnEvaluation(const objective::BudgetedProblem& source, long index,
                    const std::vector<double>& x, const objective::Evaluation& e) override {
    trace_.OnEvaluation(source, index, x, e);
    if (!progress_) return;
    ++progress_->evaluations_done;
    if (e.feasible && std::isfinite(e.value)) {
      std::lock_guard<std::mutex> lock(progress_->mutex);
      auto it = progress_->best.find(optimizer_);
      if (it == progress_->best.end() ||
          objective::ToCost(sense_, e.value) < objective::ToCost(sense_, it->second)) {
        progress_->best[optimizer_] = e.value;
      }
    }
  }

 private:
  TraceRecorder& trace_;
  CampaignProgress* progress_;
  std::string optimizer_;
  objective::Sense sense_;
};

// Moves a damaged run folder to DIR/damaged/<optimizer>/<seed> (or <seed>.2, ...): kept, not lost.
std::string SetAside(const std::string& out, const std::string& optimizer, std::uint64_t seed) {
  const fs::path from = RunFolder(out, optimizer, seed);
  const fs::path base = fs::path(out) / "damaged" / from.parent_path().filename();
  fs::create_directories(base);
  fs::path to = base / std::to_string(seed);
  for (int k = 2; fs::exists(to); ++k) to = base / (std::to_string(seed) + "." + std::to_string(k));
  fs::rename(from, to);
  return to.string();
}

struct Job {
  std::string optimizer;
  std::uint64_t seed;
};

}  // namespace

void RunCampaign(const CampaignConfig& config, const objective::Problem& problem,
                 const std::string& out, int threads, const nlohmann::json& context,
                 CampaignProgress* progress) {
  const ReportSpec spec = ReportSpecOf(config);
  std::vector<Job> jobs;
  long total = 0;
  // Seed-major order: every optimizer's first repetition finishes early.
  for (int i = 0; i < config.seeds; ++i) {
    for (const auto& name : config.optimizers) {
      const std::uint64_t seed = config.first_seed + static_cast<std::uint64_t>(i);
      ++total;
      const std::string folder = RunFolder(out, name, seed);
      if (fs::exists(fs::path(folder) / "run.json")) {
        try {
          ReadRun(folder, spec, name, seed);
          if (progress) ++progress->runs_skipped;
          continue;
        } catch (const RecordError& e) {
          const std::string kept = SetAside(out, name, seed);
          if (progress) {
            std::lock_guard<std::mutex> lock(progress->mutex);
            progress->redone.push_back(name + " seed " + std::to_string(seed) + ": " + e.what() +
                                       "; run again (damaged records kept in " + kept + ")");
          }
        }
      }
      jobs.push_back({name, seed});
    }
  }
  if (progress) {
    progress->runs_total = total;
    progress->evaluations_total = static_cast<long>(jobs.size()) * config.budget;
  }
  const int workers = std::max(1, std::min<int>(threads, static_cast<int>(jobs.size())));
  const int threads_per_run = std::max(1, threads / workers);
  std::atomic<size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;

  auto worker = [&] {
    objective::ThreadPool pool(threads_per_run);
    while (true) {
      const size_t k = next++;
      if (k >= jobs.size()) return;
      {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (error) return;
      }
      try {
        const Job& job = jobs[k];
        const auto optimizer = optimizers::MakeOptimizer(job.optimizer, config.optimizer_settings);
        TraceRecorder trace(problem);
        ProgressSink sink(trace, progress, job.optimizer, problem.GetSense());
        objective::BudgetedProblem budgeted(problem, config.budget, &pool, &sink);
        const optimizers::RunResult result = optimizer->Run(budgeted, {job.seed, std::nullopt});
        RunDescription run{optimizer->Name(),
                           optimizer->Options(),
                           config.objective,
                           config.dimension,
                           config.objective_settings,
                           job.seed,
                           config.budget,
                           threads_per_run};
        const std::string folder = RunFolder(out, job.optimizer, job.seed);
        fs::create_directories(folder);
        WriteFileAtomically(folder + "/trace.csv", trace.Csv());
        WriteFileAtomically(folder + "/best.json", BestJson(problem, result).dump(2) + "\n");
        WriteFileAtomically(folder + "/run.json", RunJson(run, result, context).dump(2) + "\n");
        if (progress) ++progress->runs_done;
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace gaitopt::results
