#include "app/run_setup.hpp"

#include <cmath>
#include <filesystem>

#include "objective/gait_problem.hpp"
#include "objective/parse.hpp"
#include "objective/test_functions.hpp"

namespace gaitopt::app {

namespace fs = std::filesystem;

void AddObjectiveOptions(po::options_description& options) {
  options.add_options()("objective", po::value<std::string>()->default_value("gait"),
                        "gait | sphere | ellipsoid | rosenbrock | rastrigin")(
      "dim", po::value<int>(), "N: dimension of a test function (default 10; the gait is 65)");
}

ObjectiveChoice ResolveObjective(const po::variables_map& vm,
                                 optimizers::OptionValues* optimizer_settings) {
  return ResolveObjective(vm, CollectSettings(vm), optimizer_settings);
}

ObjectiveChoice ResolveObjective(const po::variables_map& vm,
                                 const std::vector<std::pair<std::string, std::string>>& kv,
                                 optimizers::OptionValues* optimizer_settings) {
  ObjectiveChoice choice;
  choice.name = vm["objective"].as<std::string>();
  if (choice.name == "gait") {
    if (vm.count("dim") && vm["dim"].as<int>() != objective::kGaitDimension) {
      throw UsageError("--dim " + std::to_string(vm["dim"].as<int>()) +
                       " does not apply to the gait: its dimension is 65");
    }
    choice.dimension = objective::kGaitDimension;
    choice.gait = GaitSettingsFrom(kv, optimizer_settings);
    for (const auto& k : objective::SettingKeys())
      choice.settings_text.emplace_back(k.key, k.get(choice.gait));
    return choice;
  }
  const auto function = objective::ParseTestFunction(choice.name);
  if (!function) {
    throw UsageError("--objective '" + choice.name +
                     "' is unknown: expected gait, sphere, ellipsoid, rosenbrock or rastrigin");
  }
  choice.dimension = vm.count("dim") ? vm["dim"].as<int>() : 10;
  const int min_dim = *function == objective::TestFunction::kRosenbrock ? 2 : 1;
  if (choice.dimension < min_dim || choice.dimension > 100000) {
    throw UsageError("--dim " + std::to_string(choice.dimension) + " is out of range: expected " +
                     std::to_string(min_dim) + "..100000 for " + choice.name);
  }
  for (const auto& [key, value] : kv) {
    if (key.rfind("sim.", 0) == 0 || key.rfind("objective.", 0) == 0) {
      objective::GaitSettings scratch;  // names an unknown key with the list of valid ones
      if (auto problem = objective::ApplySetting(scratch, key, value)) throw UsageError(*problem);
      throw UsageError("setting '" + key + "' applies to the gait, not to " + choice.name);
    }
    optimizer_settings->emplace_back(key, value);
  }
  return choice;
}

std::unique_ptr<objective::Problem> MakeProblem(const ObjectiveChoice& choice) {
  if (choice.name == "gait")
    return std::make_unique<objective::GaitProblem>(MakeGaitProblem(choice.gait));
  return std::make_unique<objective::TestProblem>(*objective::ParseTestFunction(choice.name),
                                                  choice.dimension);
}

objective::GaitProblem MakeGaitProblem(const objective::GaitSettings& settings) {
  try {
    return objective::GaitProblem(settings);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

void AddGenomeChoice(po::options_description& options) {
  options.add_options()("manual", "the manual gait of Table 1")(
      "paper-optimized", "the paper's optimized gait (Table 2)")(
      "genome", po::value<std::string>(), "FILE: JSON {\"x\": [65 numbers]}")(
      "run", po::value<std::string>(),
      "DIR: a run folder (optimize --out, or a campaign's runs/<opt>/<seed>): its best feasible "
      "point");
}

bool GenomeChosen(const po::variables_map& vm) {
  return vm.count("manual") + vm.count("paper-optimized") + vm.count("genome") + vm.count("run") >
         0;
}

std::vector<double> ChooseGenome(const po::variables_map& vm,
                                 const objective::GaitSettings& settings, std::string* source) {
  const int chosen = static_cast<int>(vm.count("manual") + vm.count("paper-optimized") +
                                      vm.count("genome") + vm.count("run"));
  if (chosen != 1) {
    throw UsageError(
        "choose exactly one of --manual, --paper-optimized, --genome FILE, --run DIR (got " +
        std::to_string(chosen) + ")");
  }
  if (vm.count("manual")) {
    *source = "manual gait (Table 1)";
    return std::vector<double>(objective::kGaitDimension, 0.5);
  }
  if (vm.count("paper-optimized")) {
    *source = "paper-optimized gait (Table 2)";
    return objective::Encode(objective::PaperOptimizedGait(), settings.encoding);
  }
  if (vm.count("genome")) {
    *source = "genome " + vm["genome"].as<std::string>();
    return ReadGenomeFile(vm["genome"].as<std::string>(), objective::kGaitDimension);
  }
  const std::string run = vm["run"].as<std::string>();
  *source = "best point of run " + run;
  return ReadBestGenome(run);
}

std::vector<double> ReadBestGenome(const std::string& run) {
  const fs::path best = fs::path(run) / "best.json";
  if (!fs::exists(best))
    throw UsageError("--run '" + run + "' holds no best.json: expected a run folder");
  const nlohmann::json j = ParseJson(ReadFile(best.string()), best.string());
  if (!j.is_object() || j.value("objective", nlohmann::json()) != "gait" || !j.contains("x") ||
      !j["x"].is_array()) {
    throw UsageError(best.string() + " is not the best point of a gait run");
  }
  std::vector<double> x;
  for (const auto& v : j["x"]) {
    if (!v.is_number()) {
      throw UsageError(best.string() + ": x[" + std::to_string(x.size()) + "] = " + v.dump() +
                       " is not a number: expected a finite number in [0, 1]");
    }
    x.push_back(v.get<double>());
  }
  CheckGenome(x, objective::kGaitDimension, best.string());
  return x;
}

// Refuses an output folder that exists and is not empty (it may hold another run).
void CheckFreshOutput(const std::string& out) {
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec))
      throw UsageError("--out '" + out + "' exists and is not a folder");
    if (!fs::is_empty(out, ec)) {
      throw UsageError("--out '" + out + "' already holds files" +
                       (fs::exists(fs::path(out) / "run.json") ? " (another run)" : "") +
                       ": choose a new folder; existing results are never overwritten");
    }
  }
}

int CheckThreads(int threads) {
  if (threads < 1 || threads > 256) {
    throw UsageError("--threads " + std::to_string(threads) + " is out of range: expected 1..256");
  }
  return threads;
}

std::vector<std::string> SplitList(const std::string& text, const std::string& what) {
  std::vector<std::string> items;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw UsageError(what + " '" + text + "' has an empty item: expected a,b,c");
    items.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

std::vector<std::string> ParseSweepValues(const std::optional<std::string>& values,
                                          const std::optional<std::string>& range, bool log) {
  if (values.has_value() == range.has_value())
    throw UsageError("give exactly one of --values v1,v2,... and --range a:b:n");
  if (values) return SplitList(*values, "--values");
  const std::string& text = *range;
  const auto c1 = text.find(':'), c2 = text.rfind(':');
  if (c1 == std::string::npos || c1 == c2)
    throw UsageError("--range '" + text + "' is malformed: expected a:b:n");
  const auto a = objective::ParseReal(text.substr(0, c1)),
             b = objective::ParseReal(text.substr(c1 + 1, c2 - c1 - 1));
  const auto n = objective::ParseInteger(text.substr(c2 + 1));
  if (!a || !b || !n || *n < 2 || *n > 1000) {
    throw UsageError("--range '" + text +
                     "' is malformed: expected numbers a:b and an integer n in 2..1000");
  }
  if (log && (*a <= 0 || *b <= 0))
    throw UsageError("--range '" + text + "' with --log needs a > 0 and b > 0");
  std::vector<std::string> out;
  for (long long i = 0; i < *n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(*n - 1);
    // a + t (b - a); when b - a overflows (ends near the largest double), the weighted mean.
    const double v = log ? std::exp(std::log(*a) + t * (std::log(*b) - std::log(*a)))
                     : std::isfinite(*b - *a) ? *a + t * (*b - *a)
                                              : *a * (1 - t) + *b * t;
    if (!std::isfinite(v))
      throw UsageError("--range '" + text + "' gives a value that is not a finite number");
    out.push_back(objective::FormatNumber(v));
  }
  return out;
}

std::vector<std::string> CommandLine(int argc, char** argv, const std::string& command) {
  std::vector<std::string> words{"gaitopt", command};
  for (int i = 1; i < argc; ++i) words.push_back(argv[i]);
  return words;
}

}  // namespace gaitopt::app
