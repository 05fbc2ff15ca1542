// gaitopt optimize: one optimizer, one seed, one budget -> trace.csv, best.json, run.json.
#include <filesystem>
#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/run_setup.hpp"
#include "optimizers/registry.hpp"
#include "results/run_files.hpp"

namespace gaitopt::app {

namespace fs = std::filesystem;

int RunOptimize(int argc, char** argv) {
  po::options_description options("gaitopt optimize options");
  options.add_options()("optimizer", po::value<std::string>()->required(),
                        "NAME: ssga, cmaes, crs2, isres, ceres, random, or A>B")(
      "budget", po::value<long>()->required(), "N: evaluations (>= 1)")(
      "seed", po::value<unsigned long long>()->default_value(1), "S: seed of every random draw")(
      "threads", po::value<int>()->default_value(1), "T: threads for batch evaluation")(
      "out", po::value<std::string>()->required(),
      "DIR: new folder for trace.csv, best.json, run.json")("quiet", "print nothing on success");
  AddObjectiveOptions(options);
  AddSettingOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(argc, argv, options,
                        "Usage: gaitopt optimize --optimizer NAME --budget N --out DIR [options]\n"
                        "Optimizer options: --set NAME.KEY=VALUE (see gaitopt list)",
                        &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  const long budget = vm["budget"].as<long>();
  if (budget < 1)
    throw UsageError("--budget " + std::to_string(budget) + " is invalid: expected >= 1");
  const int threads = CheckThreads(vm["threads"].as<int>());
  const std::string name = vm["optimizer"].as<std::string>();
  const std::string out = vm["out"].as<std::string>();
  optimizers::OptionValues optimizer_settings;
  const ObjectiveChoice choice = ResolveObjective(vm, &optimizer_settings);
  std::unique_ptr<optimizers::Optimizer> optimizer;
  try {
    optimizers::CheckOptimizerSettings({name}, optimizer_settings);
    optimizer = optimizers::MakeOptimizer(name, optimizer_settings);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  CheckFreshOutput(out);
  const auto problem = MakeProblem(choice);

  objective::ThreadPool pool(threads);
  results::TraceRecorder trace(*problem);
  objective::BudgetedProblem budgeted(*problem, budget, &pool, &trace);
  const std::uint64_t seed = vm["seed"].as<unsigned long long>();
  const optimizers::RunResult result = optimizer->Run(budgeted, {seed, std::nullopt});

  results::RunDescription run{optimizer->Name(),
                              optimizer->Options(),
                              choice.name,
                              choice.dimension,
                              choice.settings_text,
                              seed,
                              budget,
                              threads};
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw UsageError("cannot create --out '" + out + "': " + ec.message());
  results::WriteFileAtomically(out + "/trace.csv", trace.Csv());
  results::WriteFileAtomically(out + "/best.json",
                               results::BestJson(*problem, result).dump(2) + "\n");
  results::WriteFileAtomically(
      out + "/run.json",
      results::RunJson(run, result, results::ContextBlock(CommandLine(argc, argv, "optimize")))
              .dump(2) +
          "\n");
  if (!vm.count("quiet")) {
    std::cout << optimizer->Name() << " on " << choice.name << " (n = " << choice.dimension
              << "), seed " << seed << ": " << result.evaluations << " evaluations, "
              << optimizers::TerminationName(result.termination) << "\n"
              << "  best value " << result.best.value
              << (result.best.feasible ? " (feasible)" : " (infeasible)") << "\n";
    if (result.best_feasible)
      std::cout << "  best feasible value " << result.best_feasible->value << "\n";
    std::cout << "  " << result.message << "\n  wall time " << result.wall_time_s << " s\n  wrote "
              << out << "/{trace.csv,best.json,run.json}\n";
  }
  return 0;
}

int RunList(int argc, char** argv) {
  po::options_description options("gaitopt list options");
  po::variables_map vm;
  if (!ParseCommandLine(argc, argv, options, "Usage: gaitopt list", &vm)) return 0;
  for (const auto& entry : optimizers::Registry()) {
    std::cout << entry.name << "  " << entry.summary << "\n";
    for (const auto& o : entry.options) {
      std::cout << "    --set " << entry.name << "." << o.key << "=" << o.default_value << "   "
                << o.description << "; " << o.range << "\n";
    }
  }
  std::cout << "A>B  chain: A spends a fraction of the budget, B starts from A's best\n";
  for (const auto& o : optimizers::ChainOptionDocs()) {
    std::cout << "    --set chain." << o.key << "=" << o.default_value << "   " << o.description
              << "; " << o.range << "\n";
  }
  return 0;
}

}  // namespace gaitopt::app
