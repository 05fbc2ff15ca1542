#include "results/campaign.hpp"

#include <algorithm>
#include <boost/version.hpp>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "optimizers/registry.hpp"
#include "results/campaign_report.hpp"
#include "results/run_files.hpp"
#include "sim/ode_runtime.hpp"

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

std::vector<std::string> TinyBudgetWarnings(const CampaignConfig& config) {
  std::vector<std::string> warnings;
  for (const auto& name : config.optimizers) {
    const auto optimizer = optimizers::MakeOptimizer(name, config.optimizer_settings);
    if (auto w = optimizers::TinyBudgetWarning(*optimizer, config.dimension, config.budget))
      warnings.push_back(*w);
  }
  return warnings;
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
  // One run in progress per worker keeps every worker busy even with batches of one.
  const int workers =
      std::max(1, std::min<int>(evaluator->Workers(), static_cast<int>(jobs.size())));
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
        const auto optimizer = optimizers::MakeOptimizer(job.optimizer, config.optimizer_settings);
        TraceRecorder trace(problem);
        ProgressSink sink(trace, progress, job.optimizer, problem.GetSense(), stop);
        objective::BudgetedProblem budgeted(problem, config.budget, evaluator, &sink);
        const optimizers::RunResult result = optimizer->Run(budgeted, {job.seed, std::nullopt});
        const RunDescription run{optimizer->Name(),
                                 optimizer->Options(),
                                 config.objective,
                                 config.dimension,
                                 config.objective_settings,
                                 job.seed,
                                 config.budget,
                                 threads};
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

namespace {

std::string Now() {
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return date;
}

nlohmann::json LibraryVersions() {
  nlohmann::json j = {{"ode", sim::OdeVersion()},
                      {"ode_configuration", sim::OdeConfiguration()},
                      {"boost", BOOST_LIB_VERSION}};
  for (const auto& [name, version] : optimizers::NumericLibraryVersions()) j[name] = version;
  return j;
}

// The configuration keys that only change the reports (summaries, statistics), not the runs:
// a campaign resumed with other values recomputes its reports from the runs it has.
const char* const kReportingKeys[] = {"targets"};

nlohmann::json Identity(nlohmann::json config) {
  if (config.is_object())
    for (const char* key : kReportingKeys) config.erase(key);
  return config;
}

}  // namespace

std::string FreshSibling(const std::string& out) {
  for (int i = 1;; ++i) {
    const std::string candidate = out + "." + std::to_string(i);
    if (!fs::exists(candidate)) return candidate;
  }
}

std::string ConfigDifference(const nlohmann::json& old_config, const nlohmann::json& new_config) {
  auto text = [](const nlohmann::json& v) {
    std::string s = v.is_string() ? v.get<std::string>() : v.dump();
    return s.size() > 80 ? s.substr(0, 77) + "..." : s;
  };
  std::string diff;
  for (const auto& [key, value] : old_config.items()) {
    if (!new_config.contains(key)) {
      diff += (diff.empty() ? "" : "; ") + key + " was " + text(value) + ", now absent";
    } else if (new_config[key] != value) {
      diff += (diff.empty() ? "" : "; ") + key + " was " + text(value) + ", now " +
              text(new_config[key]);
    }
  }
  for (const auto& [key, value] : new_config.items()) {
    if (!old_config.contains(key))
      diff += (diff.empty() ? "" : "; ") + key + " was absent, now " + text(value);
  }
  return diff;
}

namespace {

// Calls OnRunsEnded when it goes out of scope, also when an error stops the runs.
class RunsEndedGuard {
 public:
  explicit RunsEndedGuard(CampaignObserver* observer) : observer_(observer) {}
  ~RunsEndedGuard() {
    if (observer_) observer_->OnRunsEnded();
  }
  RunsEndedGuard(const RunsEndedGuard&) = delete;
  RunsEndedGuard& operator=(const RunsEndedGuard&) = delete;

 private:
  CampaignObserver* observer_;
};

}  // namespace

nlohmann::json PrepareCampaignFolder(std::string* out, const nlohmann::json& config, bool fresh) {
  using objective::InputError;
  std::error_code ec;
  if (fs::exists(*out, ec)) {
    if (!fs::is_directory(*out, ec))
      throw InputError("--out '" + *out + "' exists and is not a folder");
    const fs::path manifest_path = fs::path(*out) / "manifest.json";
    if (fs::exists(manifest_path)) {
      std::ifstream in(manifest_path);
      nlohmann::json manifest;
      try {
        manifest = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception&) {
        throw InputError(manifest_path.string() +
                         " is not valid JSON: the folder is not a readable campaign");
      }
      if (!manifest.is_object() || !manifest.contains("config") ||
          !manifest.value("sessions", nlohmann::json()).is_array()) {
        throw InputError(manifest_path.string() +
                         " lacks the config or sessions of a campaign manifest (edited?): the "
                         "folder is not a readable campaign");
      }
      if (Identity(manifest.value("config", nlohmann::json())) == Identity(config))
        return manifest;  // resume (reporting settings may differ: the reports are recomputed)
      if (!fresh) {
        throw InputError(
            "--out '" + *out + "' holds a campaign with a different configuration in " +
            manifest_path.string() + " (" +
            ConfigDifference(Identity(manifest.value("config", nlohmann::json::object())),
                             Identity(config)) +
            "): use the same options to resume it, another --out, or --fresh to "
            "start afresh in a new folder next to it");
      }
      *out = FreshSibling(*out);
    } else if (!fs::is_empty(*out, ec)) {
      if (!fresh) {
        throw InputError("--out '" + *out +
                         "' is not empty and holds no campaign: choose a new folder (or --fresh)");
      }
      *out = FreshSibling(*out);
    }
  }
  fs::create_directories(*out, ec);
  const std::string probe = *out + "/.write_test";
  if (ec || !std::ofstream(probe)) {
    throw InputError("cannot write to --out '" + *out + "'" + (ec ? ": " + ec.message() : ""));
  }
  fs::remove(probe, ec);
  return nlohmann::json();
}

ResolvedCampaign ResolveCampaign(const CampaignSpec& spec) {
  using objective::InputError;
  ResolvedCampaign resolved;
  resolved.spec = spec;
  CampaignConfig& config = resolved.config;
  if (spec.optimizers.empty()) throw InputError("--optimizers is empty: expected a,b,c");
  config.optimizers = spec.optimizers;
  if (spec.budget < 1)
    throw InputError("--budget " + std::to_string(spec.budget) + " is invalid: expected >= 1");
  config.budget = spec.budget;
  if (spec.seeds < 1)
    throw InputError("--seeds " + std::to_string(spec.seeds) + " is invalid: expected >= 1");
  config.seeds = spec.seeds;
  config.first_seed = spec.first_seed;
  CheckThreads(spec.threads);
  if (spec.out.empty()) throw InputError("--out is empty: expected a campaign folder");
  resolved.objective = objective::ResolveObjective(spec.objective, spec.dimension, spec.settings,
                                                   &config.optimizer_settings);
  config.objective = resolved.objective.name;
  config.dimension = resolved.objective.dimension;
  config.objective_settings = resolved.objective.settings_text;
  if (spec.targets) {
    for (double t : *spec.targets) {
      if (!std::isfinite(t))
        throw InputError("--targets item " + objective::FormatNumber(t) + " is not finite");
    }
    config.targets = *spec.targets;
  } else {
    config.targets = config.objective == "gait" ? std::vector<double>{0.25, 0.3, 0.35, 0.4}
                                                : std::vector<double>{1, 1e-2, 1e-4, 1e-8};
  }
  for (size_t i = 0; i < config.optimizers.size(); ++i)
    for (size_t j = i + 1; j < config.optimizers.size(); ++j)
      if (config.optimizers[i] == config.optimizers[j])
        throw InputError("--optimizers lists '" + config.optimizers[i] + "' twice");
  try {
    optimizers::CheckOptimizerSettings(config.optimizers, config.optimizer_settings,
                                       config.dimension);
    resolved.config_json = config.ToJson();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return resolved;
}

std::optional<std::string> CampaignSpec::Validate() const {
  try {
    ResolveCampaign(*this);
  } catch (const objective::InputError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

CampaignOutcome RunCampaign(const CampaignSpec& spec, CampaignObserver* observer) {
  const ResolvedCampaign campaign = ResolveCampaign(spec);
  // Builds the objective (validating its settings) before anything is written.
  const auto problem = objective::MakeProblem(campaign.objective);
  if (!spec.evaluator) return RunCampaign(campaign, *problem, observer);
  // Built from the objective factory, so other ranks can rebuild it from the spec.
  objective::DeclaredProblem declared(*spec.evaluator, *problem, campaign.objective);
  return RunCampaign(campaign, *problem, observer);
}

CampaignOutcome RunCampaign(const ResolvedCampaign& campaign, const objective::Problem& problem,
                            CampaignObserver* observer) {
  const CampaignConfig& config = campaign.config;
  CampaignOutcome outcome;
  outcome.out = campaign.spec.out;
  const std::string& out = outcome.out;
  nlohmann::json manifest =
      PrepareCampaignFolder(&outcome.out, campaign.config_json, campaign.spec.fresh);
  outcome.resumed = !manifest.is_null();
  const nlohmann::json context = ContextBlock(campaign.spec.command);
  if (!outcome.resumed) {
    manifest = {{"config", campaign.config_json},
                {"context", context},
                {"libraries", LibraryVersions()},
                {"start_time", Now()},
                {"sessions", nlohmann::json::array()}};
  }
  manifest["config"] = campaign.config_json;  // the reporting settings of this session
  manifest["status"] = "running";
  // The sense of the values, so that reports and plots need not know the objective.
  manifest["sense"] = objective::SenseName(problem.GetSense());
  manifest["sessions"].push_back(
      {{"start_time", Now()},
       {"command", context["command"]},
       {"threads", campaign.spec.threads},
       {"ranks", campaign.spec.evaluator ? campaign.spec.evaluator->Ranks() : 1}});
  const std::string manifest_path = out + "/manifest.json";
  WriteFileAtomically(manifest_path, manifest.dump(2) + "\n");
  const auto start = std::chrono::steady_clock::now();
  CampaignProgress progress;
  bool interrupted = false;
  {
    RunsEndedGuard ended(observer);
    if (observer) {
      observer->OnStarted({out, outcome.resumed, config.optimizers.size(), config.seeds,
                           config.budget, campaign.spec.threads, TinyBudgetWarnings(config)},
                          progress);
    }
    try {
      RunCampaignGrid(config, problem, out, campaign.spec.threads, context, &progress, observer,
                      campaign.spec.stop, campaign.spec.evaluator);
    } catch (const Interrupted&) {
      interrupted = true;
    }
  }
  if (interrupted) {
    // Every finished run is recorded; the ones in progress left no run.json (resume reruns them).
    const long total = progress.runs_total.load();
    const long recorded = progress.runs_done.load() + progress.runs_skipped.load();
    manifest["status"] = "interrupted";
    manifest["runs_recorded"] = recorded;
    auto& session = manifest["sessions"].back();
    session["end_time"] = Now();
    session["runs_executed"] = progress.runs_done.load();
    session["interrupted"] = true;
    WriteFileAtomically(manifest_path, manifest.dump(2) + "\n");
    throw Interrupted("interrupted: " + std::to_string(recorded) + " of " + std::to_string(total) +
                          " runs recorded; rerun the same command to resume",
                      recorded, total);
  }
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.runs_executed = progress.runs_done.load();
  outcome.evaluations = progress.evaluations_done.load();
  outcome.redone = progress.redone;

  outcome.report = ReadReportSpec(out);
  outcome.runs = ReadRuns(out, outcome.report);
  WriteFileAtomically(out + "/summary.csv", SummaryCsv(outcome.report, outcome.runs));
  WriteFileAtomically(out + "/stats.csv", StatsCsv(outcome.report, outcome.runs));
  if (campaign.spec.export_ioh)
    ExportIoh(out, outcome.report, outcome.runs, context["gaitopt_version"].get<std::string>());

  double evaluation_time = 0, run_time = 0;
  for (const auto& r : outcome.runs) {
    evaluation_time += r.evaluation_time_s;
    run_time += r.wall_time_s;
  }
  const double wall = outcome.wall_time_s;
  manifest["status"] = "complete";
  manifest.erase("runs_recorded");
  manifest["end_time"] = Now();
  auto& session = manifest["sessions"].back();
  session["end_time"] = Now();
  session["wall_time_s"] = wall;
  session["runs_executed"] = outcome.runs_executed;
  if (!outcome.redone.empty()) session["runs_redone"] = outcome.redone;
  session["evaluations"] = outcome.evaluations;
  session["evaluations_per_s"] = wall > 0 ? static_cast<double>(outcome.evaluations) / wall : 0;
  // Share of the runs' wall time spent outside the objective (optimizer, bookkeeping).
  manifest["time_outside_evaluations_share"] =
      run_time > 0 ? 1.0 - evaluation_time / run_time : 0.0;
  WriteFileAtomically(manifest_path, manifest.dump(2) + "\n");
  return outcome;
}

}  // namespace gaitopt::results
