// gaitopt replay: one gait simulated and recorded in full, for pictures of the walk.
#include "experiments/replay.hpp"

#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/run_setup.hpp"
#include "app/walk_outputs.hpp"

namespace gaitopt::app {

int RunReplay(int argc, char** argv) {
  po::options_description options("gaitopt replay options");
  AddGenomeChoice(options);
  options.add_options()("out", po::value<std::string>()->required(),
                        "DIR: new folder for trajectory.csv, steps.csv, replay.json")(
      "every", po::value<int>()->default_value(1), "N: record every N-th physics step (>= 1)");
  AddWalkOutputOptions(options);
  AddSettingOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(argc, argv, options,
                        "Usage: gaitopt replay (--manual | --paper-optimized | --genome FILE | "
                        "--run DIR) --out DIR [--html FILE] [--video FILE] [--gif FILE]",
                        &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  const WalkOutputs outputs = WalkOutputsFrom(vm);  // before anything is written
  experiments::ReplaySpec spec;
  spec.settings = GaitSettingsFrom(CollectSettings(vm), nullptr);
  spec.x = ChooseGenome(vm, spec.settings, &spec.source);
  spec.every = vm["every"].as<int>();
  spec.out = vm["out"].as<std::string>();
  spec.command = CommandLine(argc, argv, "replay");
  const experiments::ReplayOutcome r = experiments::RunReplay(spec);
  std::cout << spec.source << ": distance " << r.walk.distance_m << " m, sway " << r.walk.sway_m
            << " m, min height " << r.walk.min_height_m << " m, fitness " << r.fitness << "\nwrote "
            << spec.out << "/{trajectory.csv,steps.csv,replay.json} (" << r.samples
            << " samples)\n";
  if (outputs.Any()) {
    results::WalkPageSpec page;
    page.replays = {spec.out};
    PrintWalkOutputs(outputs, page);
  }
  return 0;
}

}  // namespace gaitopt::app
