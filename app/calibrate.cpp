// gaitopt calibrate: fit sim.* settings to measured walks -> calibration.json, fit.csv, trace.
#include "experiments/calibrate.hpp"

#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/run_setup.hpp"
#include "mpi/mpi_session.hpp"

namespace gaitopt::app {

int RunCalibrate(int argc, char** argv) {
  po::options_description options("gaitopt calibrate options");
  options.add_options()(
      "targets", po::value<std::string>()->required(),
      "FILE: measured walks and robot constraints (JSON; calibration.html of the HTML docs)")(
      "fit", po::value<std::vector<std::string>>()->required(),
      "KEY:lo:hi[:log]: a real sim.* setting to fit over [lo, hi] (repeatable)")(
      "optimizer", po::value<std::string>()->default_value("cmaes"), OptimizerNameHelp().c_str())(
      "budget", po::value<long>()->required(), "N: evaluations of the loss (>= 1)")(
      "seed", po::value<unsigned long long>()->default_value(1), "S: seed of every random draw")(
      "threads", po::value<int>()->default_value(1), "T: threads for batch evaluation")(
      "out", po::value<std::string>()->required(),
      "DIR: new folder (or this calibration's folder, resumed) for calibration.json, fit.csv, "
      "trace.csv, best.json, run.json")("quiet", "print nothing on success");
  AddSettingOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(argc, argv, options,
                        "Usage: gaitopt calibrate --targets FILE --fit KEY:lo:hi[:log] ... "
                        "--budget N --out DIR [options]\n"
                        "Fixed settings: --set/--config (sim.* and objective.*); optimizer "
                        "options: --set NAME.KEY=VALUE (see gaitopt list)",
                        &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  experiments::CalibrateSpec spec;
  spec.targets_path = vm["targets"].as<std::string>();
  for (const auto& f : vm["fit"].as<std::vector<std::string>>())
    spec.fit.push_back(experiments::ParseFitParameter(f));
  spec.optimizer = vm["optimizer"].as<std::string>();
  spec.budget = vm["budget"].as<long>();
  spec.seed = vm["seed"].as<unsigned long long>();
  spec.threads = vm["threads"].as<int>();
  spec.out = vm["out"].as<std::string>();
  auto split = experiments::SplitCalibrationSettings(CollectSettings(vm));
  spec.fixed = std::move(split.fixed);
  spec.optimizer_settings = std::move(split.optimizer_settings);
  spec.command = CommandLine(argc, argv, "calibrate");
  spec.stop = InterruptFlag();  // Ctrl-C: the folder is redone by the same command
  // Under mpirun/srun: the pool over every rank (alone: nullptr, a pool of its own).
  if (auto* session = mpi::Session::Current(); session && !spec.Validate())
    spec.evaluator = session->ProcessEvaluator(spec.threads);
  const experiments::CalibrateOutcome outcome = experiments::RunCalibrate(spec);
  if (vm.count("quiet")) return 0;
  if (outcome.already_complete) {
    std::cout << "calibration in " << spec.out << " is already complete (nothing rerun):\n"
              << outcome.calibration.dump(2) << "\n";
    return 0;
  }
  const auto& r = outcome.result;
  std::cout << outcome.optimizer << ", seed " << spec.seed << ": " << r.evaluations
            << " evaluations, loss " << r.best.value << " (wall time " << r.wall_time_s
            << " s)\nfitted:\n";
  for (const auto& [k, v] : outcome.fitted) std::cout << "  " << k << " = " << v << "\n";
  std::cout << experiments::FitCsv(outcome.rows);
  for (const auto& [gait, f] : outcome.fitness)
    std::cout << gait << " fitness (eq. 2, relative to manual) " << f << "\n";
  std::cout << "wrote " << spec.out
            << "/{calibration.json,fit.csv,targets.json,trace.csv,best.json,run.json}\n";
  return 0;
}

}  // namespace gaitopt::app
