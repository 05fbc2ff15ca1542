// gaitopt compare: the main job. Optimizers x seeds under one budget, records, statistics.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <iostream>
#include <thread>

#include "app/campaign_command.hpp"
#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/run_setup.hpp"
#include "experiments/campaign.hpp"
#include "experiments/recipe.hpp"
#include "experiments/reference_campaign.hpp"
#include "mpi/mpi_session.hpp"
#include "objective/checks.hpp"
#include "objective/parse.hpp"
#include "results/campaign_report.hpp"
#include "results/reference_archive.hpp"

namespace gaitopt::app {

namespace {

std::string Duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  }
  return buf;
}

// The line saying that the session before this one failed.
std::string PreviousFailure(const std::string& error) {
  return "gaitopt: the previous run of this campaign failed with: " + error +
         "; resuming (its finished runs are kept)";
}

// Prints the campaign's progress on stderr while its runs go: redrawn in place on a terminal, a
// line per finished run otherwise.
class ProgressPrinter : public experiments::CampaignObserver {
 public:
  ProgressPrinter() : tty_(isatty(STDERR_FILENO) != 0) {}
  ~ProgressPrinter() override { OnRunsEnded(); }
  void OnStarted(const experiments::CampaignStart& s,
                 experiments::CampaignProgress& progress) override {
    std::cerr << (s.resuming ? "resuming campaign in " : "campaign in ") << s.out << ": "
              << s.optimizers << " optimizers x " << s.seeds << " seeds, budget " << s.budget
              << ", " << s.threads << " threads\n";
    if (!s.extended_with.empty()) {
      std::cerr << "extending it with";
      for (const auto& name : s.extended_with) std::cerr << " " << name;
      std::cerr << " (its recorded runs are kept)\n";
    }
    for (const auto& w : s.warnings) std::cerr << "warning: " << w << "\n";
    if (!s.previous_failure.empty()) std::cerr << PreviousFailure(s.previous_failure) << "\n";
    progress_ = &progress;
    start_ = std::chrono::steady_clock::now();
    thread_ = std::thread([this] { Loop(); });
  }
  void OnRunsEnded() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopped_ || !progress_) return;
      stopped_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    Print(true);
  }

 private:
  void Loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    long last_runs = -1;
    while (!wake_.wait_for(lock, std::chrono::milliseconds(500), [this] { return stopped_; })) {
      const long runs = progress_->runs_done;
      if (tty_ || runs != last_runs) Print(false);
      last_runs = runs;
    }
  }
  void Print(bool final_line) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const experiments::CampaignProgress& progress = *progress_;
    const long evals = progress.evaluations_done, total = progress.evaluations_total;
    const double rate = elapsed > 0 ? static_cast<double>(evals) / elapsed : 0;
    const double eta = rate > 0 ? static_cast<double>(total - evals) / rate : NAN;
    char head[256];
    std::snprintf(
        head, sizeof head, "runs %ld/%ld (%ld resumed) | evals %ld/%ld | %.1f eval/s | ETA %s |",
        progress.runs_done.load() + progress.runs_skipped.load(), progress.runs_total.load(),
        progress.runs_skipped.load(), evals, total, rate, Duration(eta).c_str());
    std::string line = head;
    {
      std::lock_guard<std::mutex> lock(progress_->mutex);
      for (const auto& [name, best] : progress_->best) {
        char value[32];
        std::snprintf(value, sizeof value, " %.4g", best);
        line += " " + name + value;
      }
    }
    if (tty_) {
      std::cerr << "\r\033[K" << line << (final_line ? "\n" : "") << std::flush;
    } else {
      std::cerr << line << "\n" << std::flush;
    }
  }

  experiments::CampaignProgress* progress_ = nullptr;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopped_ = false;
  std::thread thread_;
};

}  // namespace

void AddCampaignOptions(po::options_description& options) {
  std::string optimizers;
  for (const auto& name : experiments::kDefaultOptimizers)
    optimizers += (optimizers.empty() ? "" : ",") + name;
  options.add_options()("optimizers", po::value<std::string>()->default_value(optimizers),
                        "A,B,...: optimizers (names from gaitopt list, X>Y chains, or named "
                        "variants NAME=BASE: BASE under the name NAME with its own options "
                        "--set NAME.KEY=VALUE, beside BASE itself)")(
      "budget", po::value<long>()->default_value(experiments::kDefaultBudget),
      "N: evaluations per run (>= 1)")("seeds",
                                       po::value<int>()->default_value(experiments::kDefaultSeeds),
                                       "K: repetitions; repetition i uses seed first-seed + i")(
      "first-seed", po::value<unsigned long long>()->default_value(experiments::kDefaultFirstSeed),
      "S: seed of the first repetition")(
      "threads", po::value<int>()->default_value(objective::DefaultThreads()),
      "T: threads shared by the runs (default: the host's "
      "hardware threads, at most 256)")(
      "targets", po::value<std::string>(),
      "a,b,...: fitness targets for success rates and ECDFs (default gait 0.25,0.3,0.35,0.4; "
      "test functions 1,1e-2,1e-4,1e-8)")(
      "export", po::value<std::string>(),
      "ioh: also write the campaign in IOHprofiler format (DIR/ioh)")(
      "out", po::value<std::string>()->required(), "DIR: campaign folder (created, or resumed)")(
      "fresh",
      "when DIR holds another campaign, start afresh in DIR.1 (DIR.2, ...) instead of refusing")(
      "quiet", "no progress and no table");
  AddObjectiveOptions(options);
  AddSettingOptions(options);
}

experiments::CampaignSpec CampaignSpecFrom(const po::variables_map& vm,
                                           const std::vector<std::string>& command) {
  experiments::CampaignSpec spec;
  spec.optimizers = SplitList(vm["optimizers"].as<std::string>(), "--optimizers");
  spec.budget = vm["budget"].as<long>();
  spec.seeds = vm["seeds"].as<int>();
  spec.first_seed = vm["first-seed"].as<unsigned long long>();
  spec.threads = vm["threads"].as<int>();
  if (vm.count("export") && vm["export"].as<std::string>() != "ioh") {
    throw UsageError("--export '" + vm["export"].as<std::string>() + "' is unknown: expected ioh");
  }
  spec.export_ioh = vm.count("export") > 0;
  spec.fresh = vm.count("fresh") > 0;
  spec.out = vm["out"].as<std::string>();
  spec.objective = vm["objective"].as<std::string>();
  if (vm.count("dim")) spec.dimension = vm["dim"].as<int>();
  spec.settings = CollectSettings(vm);
  if (vm.count("targets")) spec.targets = ParseTargetList(vm["targets"].as<std::string>());
  spec.command = command;
  return spec;
}

int RunCompare(int argc, char** argv) {
  po::options_description options("gaitopt compare options");
  AddCampaignOptions(options);
  options.add_options()("extend",
                        "when DIR holds this campaign without some of --optimizers (every other "
                        "option the same), add their runs to it, keeping the runs it has")(
      "reference", po::value<std::string>(),
      "NAME: start DIR as the shipped reference field NAME (gaitopt reference list) and run only "
      "the --optimizers it lacks, on its budget, seeds and settings (the field's when --budget, "
      "--seeds, --first-seed are not given; any other value is refused, naming it)");
  po::variables_map vm;
  if (!ParseCommandLine(
          argc, argv, options,
          "Usage: gaitopt compare --out DIR [options]\n"
          "Runs every optimizer with the same seeds under the same budget; the same command "
          "resumes an interrupted campaign.",
          &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  experiments::CampaignSpec spec = CampaignSpecFrom(vm, CommandLine(argc, argv, "compare"));
  spec.extend = vm.count("extend") > 0;
  if (vm.count("config")) {
    // A preset is a recipe: its optimizers, budget and seeds where the command line gives none.
    std::vector<std::string> given;
    for (const char* key : {"optimizers", "budget", "seeds"})
      if (!vm[key].defaulted()) given.push_back(key);
    spec = experiments::WithRecipe(vm["config"].as<std::string>(), spec, given);
  }
  const std::string reference = vm.count("reference") ? vm["reference"].as<std::string>() : "";
  if (!reference.empty()) {
    // The field's run shape where the command line gives none.
    // The objective and its settings stay the command line's: another one than the field's is
    // refused, naming it.
    std::vector<std::string> given = {"objective", "settings"};
    for (const char* key : {"budget", "seeds", "first-seed"}) {
      std::string field = key;
      std::replace(field.begin(), field.end(), '-', '_');
      if (!vm[key].defaulted()) given.push_back(field);
    }
    spec = experiments::WithFieldShape(results::ReadReferenceField(reference), spec, given);
  }
  spec.stop = InterruptFlag();
  // Under mpirun/srun: the pool over every rank (alone: nullptr, a pool of its own).
  if (auto* session = mpi::Session::Current(); session && !spec.Validate())
    spec.evaluator = session->ProcessEvaluator(spec.threads);
  const bool quiet = vm.count("quiet") > 0;
  ProgressPrinter printer;
  const experiments::CampaignOutcome outcome =
      reference.empty()
          ? experiments::RunCampaign(spec, quiet ? nullptr : &printer)
          : experiments::RunReferenceCampaign(reference, spec, quiet ? nullptr : &printer);
  if (quiet && !outcome.previous_failure.empty())
    std::cerr << PreviousFailure(outcome.previous_failure) << "\n";
  for (const auto& line : outcome.redone) std::cerr << "gaitopt: redone: " << line << "\n";
  std::string in_field;
  for (const auto& name : outcome.in_reference) {
    std::cerr << "gaitopt: " << name << " is in " << outcome.reference
              << " already: 0 runs to do; name a variant (--optimizers NAME=" << name
              << " --set NAME.KEY=VALUE) to place another configuration\n";
    in_field += (in_field.empty() ? "" : ", ") + name;
  }
  if (!quiet) {
    std::cout << results::RankedTable(outcome.report, outcome.runs) << "wrote " << outcome.out
              << "/{manifest.json,summary.csv,stats.csv,runs/}"
              << (spec.export_ioh ? " and ioh/" : "") << " in " << Duration(outcome.wall_time_s)
              << (in_field.empty() ? "" : "; in " + outcome.reference + " already: " + in_field)
              << "\n";
  }
  return 0;
}

}  // namespace gaitopt::app
