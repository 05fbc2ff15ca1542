// gaitopt sensitivity: which parameters matter, around a gait (or a test-function point).
#include "experiments/sensitivity.hpp"

#include <algorithm>
#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/run_setup.hpp"
#include "mpi/mpi_session.hpp"
#include "objective/parse.hpp"
#include "objective/registry.hpp"
#include "results/run_files.hpp"

namespace gaitopt::app {

int RunSensitivity(int argc, char** argv) {
  po::options_description options("gaitopt sensitivity options");
  AddGenomeChoice(options);
  options.add_options()("method", po::value<std::string>()->default_value("oat"), "oat | morris")(
      "params", po::value<std::string>(),
      "a,b,...: parameters by name (ks, kd, step3.joint5) or index (default all); Morris still "
      "moves all n (its design needs them) and reports only these")(
      "points", po::value<int>()->default_value(11),
      "N: values per parameter across [0,1] (oat, >= 2)")(
      "trajectories", po::value<int>()->default_value(10),
      "R: Morris trajectories, R (n + 1) evaluations (>= 1)")(
      "levels", po::value<int>()->default_value(4), "p: Morris grid levels (even, >= 2)")(
      "radius", po::value<double>()->default_value(0.5),
      "r: Morris box [base - r, base + r] clipped to [0,1], (0, 0.5]")(
      "seed", po::value<unsigned long long>()->default_value(1), "S: Morris seed")(
      "threads", po::value<int>()->default_value(1), "T: threads")(
      "out", po::value<std::string>()->required(),
      "DIR: new folder for sensitivity.csv / morris.csv");
  AddObjectiveOptions(options);
  AddSettingOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(
          argc, argv, options,
          "Usage: gaitopt sensitivity [--manual | --paper-optimized | --genome FILE | --run DIR] "
          "--method oat|morris --out DIR\n(test functions: --objective NAME --dim N, base point "
          "0.5)",
          &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  const std::string method = vm["method"].as<std::string>();
  if (method != "oat" && method != "morris")
    throw UsageError("--method '" + method + "' is unknown: expected oat or morris");
  experiments::SensitivitySpec spec;
  spec.method = method == "oat" ? experiments::SensitivityMethod::kOneAtATime
                                : experiments::SensitivityMethod::kMorris;
  optimizers::OptionValues rest;
  spec.objective = ResolveObjective(vm, &rest);
  if (!rest.empty())
    throw UsageError("setting '" + rest[0].first + "' does not apply to sensitivity");
  spec.points = vm["points"].as<int>();
  spec.trajectories = vm["trajectories"].as<int>();
  spec.levels = vm["levels"].as<int>();
  spec.radius = vm["radius"].as<double>();
  spec.seed = vm["seed"].as<unsigned long long>();
  spec.threads = vm["threads"].as<int>();
  spec.out = vm["out"].as<std::string>();
  spec.command = CommandLine(argc, argv, "sensitivity");
  if (vm.count("params")) spec.parameters = SplitList(vm["params"].as<std::string>(), "--params");
  if (auto problem = spec.Validate()) throw UsageError(*problem);  // before reading a genome
  spec.base_source = "centre";
  if (const auto& entry = objective::ObjectiveNamed(spec.objective.name);
      entry.walks && entry.objectives == 1) {
    spec.base_source = "manual gait (Table 1)";
    if (GenomeChosen(vm)) spec.base = ChooseGenome(vm, spec.objective.gait, &spec.base_source);
  } else if (GenomeChosen(vm)) {
    throw UsageError("--manual/--paper-optimized/--genome/--run need --objective gait");
  }
  spec.stop = InterruptFlag();
  if (spec.method == experiments::SensitivityMethod::kMorris && !spec.parameters.empty()) {
    std::cerr << "note: Morris moves all " << spec.objective.dimension << " parameters ("
              << spec.trajectories * (spec.objective.dimension + 1)
              << " evaluations); --params only selects the rows of morris.csv\n";
  }
  // Under mpirun/srun: the pool over every rank (alone: nullptr, a pool of its own).
  if (auto* session = mpi::Session::Current(); session && !spec.Validate())
    spec.evaluator = session->ProcessEvaluator(spec.threads);
  const experiments::SensitivityOutcome outcome = experiments::RunSensitivity(spec);
  const auto& order = outcome.ranking;
  const char* what = method == "oat" ? "fitness range over feasible points" : "mu*";
  std::cout << "most sensitive (" << what << "):";
  for (size_t i = 0; i < std::min<size_t>(5, order.size()); ++i)
    std::cout << " " << outcome.names[order[i].second] << " " << results::CsvNumber(order[i].first);
  std::cout << "\nleast sensitive:";
  for (size_t i = order.size() > 5 ? order.size() - 5 : 0; i < order.size(); ++i)
    std::cout << " " << outcome.names[order[i].second] << " " << results::CsvNumber(order[i].first);
  std::cout << "\nwrote " << spec.out << "\n";
  return 0;
}

}  // namespace gaitopt::app
