#include "app/run_setup.hpp"

#include "objective/gait_encoding.hpp"
#include "objective/registry.hpp"

namespace gaitopt::app {

void AddObjectiveOptions(po::options_description& options) {
  // The objectives of the registry, each with its summary.
  std::string help = "NAME: the objective, one of";
  for (const auto& entry : objective::Objectives())
    if (entry.listed) help += "\n  " + entry.name + ": " + entry.summary;
  options.add_options()("objective",
                        po::value<std::string>()->default_value(objective::ObjectiveSpec().name),
                        help.c_str())(
      "dim", po::value<int>(), "N: dimension of a test function (default 10; the gait is 65)");
}

ObjectiveChoice ResolveObjective(const po::variables_map& vm,
                                 optimizers::OptionValues* optimizer_settings) {
  return ResolveObjective(vm, CollectSettings(vm), optimizer_settings);
}

ObjectiveChoice ResolveObjective(const po::variables_map& vm,
                                 const std::vector<std::pair<std::string, std::string>>& kv,
                                 optimizers::OptionValues* optimizer_settings) {
  return objective::ResolveObjective(
      vm["objective"].as<std::string>(),
      vm.count("dim") ? std::optional<int>(vm["dim"].as<int>()) : std::nullopt, kv,
      optimizer_settings);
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
    return objective::ManualGenome(settings.encoding);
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
  std::vector<double> x = results::ReadRunBest(run);
  *source = "best point of run " + run;
  return x;
}

std::vector<std::string> CommandLine(int argc, char** argv, const std::string& command) {
  std::vector<std::string> words{"gaitopt", command};
  for (int i = 1; i < argc; ++i) words.push_back(argv[i]);
  return words;
}

}  // namespace gaitopt::app
