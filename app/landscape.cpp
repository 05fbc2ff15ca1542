// gaitopt landscape: the exploratory landscape features of one or more objectives' samples.
#include "experiments/landscape.hpp"

#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/run_setup.hpp"
#include "mpi/mpi_session.hpp"
#include "objective/checks.hpp"
#include "objective/gait_encoding.hpp"
#include "objective/registry.hpp"

namespace gaitopt::app {

int RunLandscape(int argc, char** argv) {
  po::options_description options("gaitopt landscape options");
  options.add_options()(
      "objective", po::value<std::string>()->default_value("gait"),
      "A,B,...: objectives (gait, gait's instances and robust modes through --set, sphere, "
      "ellipsoid, rosenbrock, rastrigin); the gait's settings apply to the gait")(
      "dim", po::value<int>(),
      "N: dimension of the test functions (default the gait's 65 when the gait is listed, else "
      "10)")("design", po::value<std::string>()->default_value("lhs"), "lhs | sobol | uniform")(
      "points", po::value<int>()->default_value(500), "N: points per sample (the exact budget)")(
      "seed", po::value<unsigned long long>()->default_value(1), "S: the first seed")(
      "seeds", po::value<int>()->default_value(1), "K: samples of seeds S..S+K-1 per objective")(
      "threads", po::value<int>()->default_value(objective::DefaultThreads()), "T: threads")(
      "out", po::value<std::string>()->required(), "DIR: new folder for landscape.{csv,json}");
  AddSettingOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(argc, argv, options,
                        "Usage: gaitopt landscape [--objective gait,sphere,...] [--dim N] "
                        "[--design lhs|sobol|uniform] [--points N] [--seed S] [--seeds K] "
                        "--out DIR\nwrites DIR/landscape.csv (every feature of every sample), "
                        "landscape_summary.csv (median, quartiles over seeds), landscape.json; "
                        "gaitopt plot DIR draws landscape.png",
                        &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  experiments::LandscapeSpec spec;
  const std::vector<std::string> names =
      SplitList(vm["objective"].as<std::string>(), "--objective");
  bool has_gait = false;
  for (const auto& name : names) has_gait = has_gait || objective::ObjectiveNamed(name).walks;
  const int dim =
      vm.count("dim") ? vm["dim"].as<int>() : (has_gait ? objective::kGaitDimension : 10);
  const auto settings = CollectSettings(vm);
  for (const auto& name : names) {
    const bool walks = objective::ObjectiveNamed(name).walks;
    optimizers::OptionValues rest;
    spec.objectives.push_back(objective::ResolveObjective(
        name, walks ? std::nullopt : std::optional<int>(dim),
        walks ? settings : std::vector<std::pair<std::string, std::string>>{}, &rest));
    if (walks && !rest.empty())
      throw UsageError("setting '" + rest[0].first + "' does not apply to landscape");
  }
  if (!has_gait && !settings.empty())
    throw UsageError("setting '" + settings[0].first + "' applies to the gait, not to " + names[0]);
  spec.design = vm["design"].as<std::string>();
  spec.points = vm["points"].as<int>();
  spec.first_seed = vm["seed"].as<unsigned long long>();
  spec.seeds = vm["seeds"].as<int>();
  spec.threads = vm["threads"].as<int>();
  spec.out = vm["out"].as<std::string>();
  spec.command = CommandLine(argc, argv, "landscape");
  spec.stop = InterruptFlag();
  if (auto problem = spec.Validate()) throw UsageError(*problem);
  // Under mpirun/srun: the pool over every rank (alone: nullptr, a pool of its own).
  if (auto* session = mpi::Session::Current(); session)
    spec.evaluator = session->ProcessEvaluator(spec.threads);
  const experiments::LandscapeOutcome outcome = experiments::RunLandscape(spec);
  std::cout << outcome.table << "wrote " << spec.out
            << "/{landscape.csv,landscape_summary.csv,landscape.json}\n";
  return 0;
}

}  // namespace gaitopt::app
