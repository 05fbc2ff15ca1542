// gaitopt compare: the main job. Optimizers x seeds under one budget, records, statistics.
#include <unistd.h>

#include <boost/version.hpp>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "app/campaign_command.hpp"
#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/run_setup.hpp"
#include "objective/parse.hpp"
#include "optimizers/registry.hpp"
#include "results/campaign.hpp"
#include "results/campaign_report.hpp"
#include "results/run_files.hpp"
#include "sim/ode_runtime.hpp"

namespace gaitopt::app {

namespace fs = std::filesystem;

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

// Prints progress on stderr until stopped: redrawn in place on a terminal, a line per finished
// run otherwise.
class ProgressPrinter {
 public:
  ProgressPrinter(results::CampaignProgress& progress, bool quiet)
      : progress_(progress), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {
    if (!quiet_) thread_ = std::thread([this] { Loop(); });
  }
  ~ProgressPrinter() { Stop(); }
  void Stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopped_) return;
      stopped_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    if (!quiet_) Print(true);
  }

 private:
  void Loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    long last_runs = -1;
    while (!wake_.wait_for(lock, std::chrono::milliseconds(500), [this] { return stopped_; })) {
      const long runs = progress_.runs_done;
      if (tty_ || runs != last_runs) Print(false);
      last_runs = runs;
    }
  }
  void Print(bool final_line) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const long evals = progress_.evaluations_done, total = progress_.evaluations_total;
    const double rate = elapsed > 0 ? static_cast<double>(evals) / elapsed : 0;
    const double eta = rate > 0 ? static_cast<double>(total - evals) / rate : NAN;
    char head[256];
    std::snprintf(
        head, sizeof head, "runs %ld/%ld (%ld resumed) | evals %ld/%ld | %.1f eval/s | ETA %s |",
        progress_.runs_done.load() + progress_.runs_skipped.load(), progress_.runs_total.load(),
        progress_.runs_skipped.load(), evals, total, rate, Duration(eta).c_str());
    std::string line = head;
    {
      std::lock_guard<std::mutex> lock(progress_.mutex);
      for (const auto& [name, best] : progress_.best) {
        char item[96];
        std::snprintf(item, sizeof item, " %s %.4g", name.c_str(), best);
        line += item;
      }
    }
    if (tty_) {
      std::cerr << "\r\033[K" << line << (final_line ? "\n" : "") << std::flush;
    } else {
      std::cerr << line << "\n" << std::flush;
    }
  }

  results::CampaignProgress& progress_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopped_ = false;
  std::thread thread_;
};

// The first free sibling folder DIR.1, DIR.2, ... (for --fresh).
std::string FreshSibling(const std::string& out) {
  for (int i = 1;; ++i) {
    const std::string candidate = out + "." + std::to_string(i);
    if (!fs::exists(candidate)) return candidate;
  }
}

// Names the top-level configuration keys that differ.
std::string ConfigDifference(const nlohmann::json& a, const nlohmann::json& b) {
  std::string diff;
  for (const auto& [key, value] : a.items()) {
    if (!b.contains(key) || b[key] != value) diff += (diff.empty() ? "" : ", ") + key;
  }
  for (const auto& [key, value] : b.items()) {
    if (!a.contains(key)) diff += (diff.empty() ? "" : ", ") + key;
  }
  return diff;
}

}  // namespace

// Decides where the campaign is written; returns the existing manifest when resuming.
nlohmann::json PrepareCampaignFolder(std::string* out, const nlohmann::json& config, bool fresh) {
  std::error_code ec;
  if (fs::exists(*out, ec)) {
    if (!fs::is_directory(*out, ec))
      throw UsageError("--out '" + *out + "' exists and is not a folder");
    const fs::path manifest_path = fs::path(*out) / "manifest.json";
    if (fs::exists(manifest_path)) {
      std::ifstream in(manifest_path);
      nlohmann::json manifest;
      try {
        manifest = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception&) {
        throw UsageError(manifest_path.string() +
                         " is not valid JSON: the folder is not a readable campaign");
      }
      if (!manifest.is_object() || !manifest.contains("config") ||
          !manifest.value("sessions", nlohmann::json()).is_array()) {
        throw UsageError(manifest_path.string() +
                         " lacks the config or sessions of a campaign manifest (edited?): the "
                         "folder is not a readable campaign");
      }
      if (manifest["config"] == config) return manifest;  // resume
      if (!fresh) {
        throw UsageError(
            "--out '" + *out + "' holds a campaign with a different configuration in " +
            manifest_path.string() + " (" +
            ConfigDifference(manifest.value("config", nlohmann::json::object()), config) +
            " differ): use the same options to resume it, another --out, or --fresh to "
            "start afresh in a new folder next to it");
      }
      *out = FreshSibling(*out);
    } else if (!fs::is_empty(*out, ec)) {
      if (!fresh) {
        throw UsageError("--out '" + *out +
                         "' is not empty and holds no campaign: choose a new folder (or --fresh)");
      }
      *out = FreshSibling(*out);
    }
  }
  fs::create_directories(*out, ec);
  const std::string probe = *out + "/.write_test";
  if (ec || !std::ofstream(probe)) {
    throw UsageError("cannot write to --out '" + *out + "'" + (ec ? ": " + ec.message() : ""));
  }
  fs::remove(probe, ec);
  return nlohmann::json();
}

void AddCampaignOptions(po::options_description& options) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  options.add_options()("optimizers",
                        po::value<std::string>()->default_value("ssga,cmaes,crs2,isres"),
                        "A,B,...: optimizers (names from gaitopt list, or X>Y chains)")(
      "budget", po::value<long>()->default_value(1000), "N: evaluations per run (>= 1)")(
      "seeds", po::value<int>()->default_value(5),
      "K: repetitions; repetition i uses seed first-seed + i")(
      "first-seed", po::value<unsigned long long>()->default_value(1),
      "S: seed of the first repetition")("threads",
                                         po::value<int>()->default_value(static_cast<int>(hw)),
                                         "T: threads shared by the runs")(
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

CampaignRequest ResolveCampaign(const po::variables_map& vm,
                                const std::vector<std::pair<std::string, std::string>>& kv,
                                const std::string& out) {
  CampaignRequest request;
  results::CampaignConfig& config = request.config;
  config.optimizers = SplitList(vm["optimizers"].as<std::string>(), "--optimizers");
  config.budget = vm["budget"].as<long>();
  if (config.budget < 1)
    throw UsageError("--budget " + std::to_string(config.budget) + " is invalid: expected >= 1");
  config.seeds = vm["seeds"].as<int>();
  if (config.seeds < 1)
    throw UsageError("--seeds " + std::to_string(config.seeds) + " is invalid: expected >= 1");
  config.first_seed = vm["first-seed"].as<unsigned long long>();
  request.threads = CheckThreads(vm["threads"].as<int>());
  if (vm.count("export") && vm["export"].as<std::string>() != "ioh") {
    throw UsageError("--export '" + vm["export"].as<std::string>() + "' is unknown: expected ioh");
  }
  request.export_ioh = vm.count("export") > 0;
  request.fresh = vm.count("fresh") > 0;
  request.quiet = vm.count("quiet") > 0;
  request.out = out;
  request.choice = ResolveObjective(vm, kv, &config.optimizer_settings);
  config.objective = request.choice.name;
  config.dimension = request.choice.dimension;
  config.objective_settings = request.choice.settings_text;
  if (vm.count("targets")) {
    for (const auto& item : SplitList(vm["targets"].as<std::string>(), "--targets")) {
      const auto v = objective::ParseReal(item);
      if (!v) throw UsageError("--targets item '" + item + "' is not a number");
      config.targets.push_back(*v);
    }
  } else {
    config.targets = request.choice.name == "gait" ? std::vector<double>{0.25, 0.3, 0.35, 0.4}
                                                   : std::vector<double>{1, 1e-2, 1e-4, 1e-8};
  }
  for (size_t i = 0; i < config.optimizers.size(); ++i)
    for (size_t j = i + 1; j < config.optimizers.size(); ++j)
      if (config.optimizers[i] == config.optimizers[j])
        throw UsageError("--optimizers lists '" + config.optimizers[i] + "' twice");
  try {
    optimizers::CheckOptimizerSettings(config.optimizers, config.optimizer_settings);
    request.config_json = config.ToJson();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return request;
}

std::vector<results::RunRecord> ExecuteCampaign(CampaignRequest& request,
                                                const objective::Problem& problem) {
  const results::CampaignConfig& config = request.config;
  std::string& out = request.out;
  nlohmann::json manifest = PrepareCampaignFolder(&out, request.config_json, request.fresh);
  const bool resuming = !manifest.is_null();
  const nlohmann::json context = results::ContextBlock(request.command);
  if (!resuming) {
    manifest = {{"config", request.config_json},
                {"context", context},
                {"libraries", LibraryVersions()},
                {"start_time", Now()},
                {"sessions", nlohmann::json::array()}};
  }
  manifest["status"] = "running";
  manifest["sessions"].push_back(
      {{"start_time", Now()}, {"command", context["command"]}, {"threads", request.threads}});
  const std::string manifest_path = out + "/manifest.json";
  results::WriteFileAtomically(manifest_path, manifest.dump(2) + "\n");
  if (!request.quiet) {
    std::cerr << (resuming ? "resuming campaign in " : "campaign in ") << out << ": "
              << config.optimizers.size() << " optimizers x " << config.seeds << " seeds, budget "
              << config.budget << ", " << request.threads << " threads\n";
  }
  const auto start = std::chrono::steady_clock::now();
  results::CampaignProgress progress;
  {
    ProgressPrinter printer(progress, request.quiet);
    results::RunCampaign(config, problem, out, request.threads, context, &progress);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& line : progress.redone) std::cerr << "gaitopt: redone: " << line << "\n";

  const results::ReportSpec spec = results::ReadReportSpec(out);
  auto runs = results::ReadRuns(out, spec);
  results::WriteFileAtomically(out + "/summary.csv", results::SummaryCsv(spec, runs));
  results::WriteFileAtomically(out + "/stats.csv", results::StatsCsv(spec, runs));
  if (request.export_ioh)
    results::ExportIoh(out, spec, runs, context["gaitopt_version"].get<std::string>());

  double evaluation_time = 0, run_time = 0;
  for (const auto& r : runs) {
    evaluation_time += r.evaluation_time_s;
    run_time += r.wall_time_s;
  }
  manifest["status"] = "complete";
  manifest["end_time"] = Now();
  auto& session = manifest["sessions"].back();
  session["end_time"] = Now();
  session["wall_time_s"] = wall;
  session["runs_executed"] = progress.runs_done.load();
  if (!progress.redone.empty()) session["runs_redone"] = progress.redone;
  session["evaluations"] = progress.evaluations_done.load();
  session["evaluations_per_s"] =
      wall > 0 ? static_cast<double>(progress.evaluations_done) / wall : 0;
  // Share of the runs' wall time spent outside the objective (optimizer, bookkeeping).
  manifest["time_outside_evaluations_share"] =
      run_time > 0 ? 1.0 - evaluation_time / run_time : 0.0;
  results::WriteFileAtomically(manifest_path, manifest.dump(2) + "\n");
  if (!request.quiet) {
    std::cout << results::RankedTable(spec, runs) << "wrote " << out
              << "/{manifest.json,summary.csv,stats.csv,runs/}"
              << (request.export_ioh ? " and ioh/" : "") << " in " << Duration(wall) << "\n";
  }
  return runs;
}

int RunCompare(int argc, char** argv) {
  po::options_description options("gaitopt compare options");
  AddCampaignOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(
          argc, argv, options,
          "Usage: gaitopt compare --out DIR [options]\n"
          "Runs every optimizer with the same seeds under the same budget; the same command "
          "resumes an interrupted campaign.",
          &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  CampaignRequest request = ResolveCampaign(vm, CollectSettings(vm), vm["out"].as<std::string>());
  request.command = CommandLine(argc, argv, "compare");
  const auto problem =
      MakeProblem(request.choice);  // validates the settings before anything is written
  ExecuteCampaign(request, *problem);
  return 0;
}

}  // namespace gaitopt::app
