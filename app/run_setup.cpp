#include "app/run_setup.hpp"

#include "objective/gait_problem.hpp"
#include "objective/test_functions.hpp"

namespace gaitopt::app {

void AddObjectiveOptions(po::options_description& options) {
  options.add_options()
      ("objective", po::value<std::string>()->default_value("gait"),
       "gait | sphere | ellipsoid | rosenbrock | rastrigin")
      ("dim", po::value<int>(), "N: dimension of a test function (default 10; the gait is 65)");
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
    for (const auto& k : objective::SettingKeys()) choice.settings_text.emplace_back(k.key, k.get(choice.gait));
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
      throw UsageError("setting '" + key + "' applies to the gait, not to " + choice.name);
    }
    optimizer_settings->emplace_back(key, value);
  }
  return choice;
}

std::unique_ptr<objective::Problem> MakeProblem(const ObjectiveChoice& choice) {
  if (choice.name == "gait") {
    try {
      return std::make_unique<objective::GaitProblem>(choice.gait);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  return std::make_unique<objective::TestProblem>(*objective::ParseTestFunction(choice.name),
                                                  choice.dimension);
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
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw UsageError(what + " '" + text + "' has an empty item: expected a,b,c");
    items.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

std::vector<std::string> CommandLine(int argc, char** argv, const std::string& command) {
  std::vector<std::string> words{"gaitopt", command};
  for (int i = 1; i < argc; ++i) words.push_back(argv[i]);
  return words;
}

}  // namespace gaitopt::app
