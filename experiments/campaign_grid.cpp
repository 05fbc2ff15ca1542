// RunCampaignGrid: the (optimizer, seed) runs of a campaign, as many at once as the evaluator
// has workers, each recorded in its run folder.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <thread>

#include "experiments/campaign.hpp"
#include "objective/thread_pool.hpp"
#include "optimizers/registry.hpp"
#include "results/run_folder.hpp"

namespace gaitopt::experiments {

using results::ReadRun;
using results::RecordError;
using results::RecordRun;
using results::ReportSpec;
using results::RunDescription;
using results::RunFolder;
using results::SetAside;
using results::TraceRecorder;

namespace fs = std::filesystem;

namespace {

// Forwards each evaluation to the run's trace and the shared progress counters.
class ProgressSink : public objective::EvaluationSink {
 public:
  ProgressSink(TraceRecorder& trace, CampaignProgress* progress, std::string optimizer,
               objective::Sense sense, const std::atomic<bool>* stop)
      : trace_(trace),
        progress_(progress),
        optimizer_(std::move(optimizer)),
        sense_(sense),
        stop_(stop) {}
  void OnEvaluation(const objective::BudgetedProblem& source, long index,
                    const std::vector<double>& x, const objective::Evaluation& e) override {
    // Stops the run at its next evaluation; the run is not recorded.
    if (stop_ && stop_->load()) throw Interrupted("interrupted", 0, 0);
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
  const std::atomic<bool>* stop_;
};

struct Job {
  std::string optimizer;
  std::uint64_t seed;
};

}  // namespace

void RunCampaignGrid(const CampaignConfig& config, const objective::Problem& problem,
                     const std::string& out, int threads, const nlohmann::json& context,
                     CampaignProgress* progress, CampaignObserver* observer,
                     const std::atomic<bool>* stop, objective::Evaluator* evaluator) {
  std::unique_ptr<objective::ThreadPool> own_pool;
  if (!evaluator) {
    own_pool = std::make_unique<objective::ThreadPool>(threads);
    evaluator = own_pool.get();
  }
  const ReportSpec spec = ReportSpecOf(config, problem.GetSense());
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
  // One run in progress per worker keeps every worker busy even with batches of one (more when
  // points travel: Evaluator::Concurrency).
  const int workers =
      std::max(1, std::min<int>(evaluator->Concurrency(), static_cast<int>(jobs.size())));
  std::atomic<size_t> next{0};
  std::mutex error_mutex, observer_mutex;
  std::exception_ptr error;

  auto worker = [&] {
    while (true) {
      const size_t k = next++;
      if (k >= jobs.size()) return;
      {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (error) return;
      }
      if (stop && stop->load()) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::make_exception_ptr(Interrupted("interrupted", 0, 0));
        return;
      }
      try {
        const Job& job = jobs[k];
        const optimizers::OptimizerSpec item = config.Spec(job.optimizer);
        const auto optimizer = optimizers::MakeOptimizer(item, config.optimizer_settings);
        TraceRecorder trace(problem);
        ProgressSink sink(trace, progress, job.optimizer, problem.GetSense(), stop);
        objective::BudgetedProblem budgeted(problem, config.budget, evaluator, &sink);
        const optimizers::RunResult result = optimizer->Run(budgeted, {job.seed, std::nullopt});
        const RunDescription run{item.IsVariant() ? item.name : optimizer->Name(),
                                 optimizers::RecordedOptions(item, optimizer->Options()),
                                 config.objective,
                                 config.dimension,
                                 config.objective_settings,
                                 job.seed,
                                 config.budget,
                                 threads,
                                 item.base};
        RecordRun(RunFolder(out, job.optimizer, job.seed), problem, run, trace, result, context);
        if (progress) ++progress->runs_done;
        if (observer) {
          std::lock_guard<std::mutex> lock(observer_mutex);
          observer->OnRunRecorded(job.optimizer, job.seed);
        }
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

}  // namespace gaitopt::experiments
