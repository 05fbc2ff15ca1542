// gaitopt view DIR...: the walk viewer page and videos of one or more replay folders.
#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/walk_outputs.hpp"

namespace gaitopt::app {

int RunView(int argc, char** argv) {
  po::options_description options("gaitopt view options");
  options.add_options()("replay", po::value<std::vector<std::string>>()->multitoken(),
                        "DIR...: replay folders (gaitopt replay --out), 1 to 6; the first is "
                        "the main gait")(
      "label", po::value<std::vector<std::string>>(),
      "TEXT: a label per replay, in order (default: each replay's source)");
  AddWalkOutputOptions(options);
  po::positional_options_description positional;
  positional.add("replay", -1);
  po::variables_map vm;
  if (argc < 2) throw UsageError("view needs replay folders: gaitopt view DIR... --html FILE");
  if (!ParseCommandLine(argc, argv, options,
                        "Usage: gaitopt view DIR... (--html FILE | --video FILE | --gif FILE) "
                        "[--layout side|ghost]\nSeveral gaits in one viewer, from their replay "
                        "folders alone (nothing is simulated).",
                        &vm, &positional)) {
    return 0;
  }
  const WalkOutputs outputs = WalkOutputsFrom(vm);
  if (!outputs.Any()) throw UsageError("view writes nothing: give --html, --video or --gif");
  results::WalkPageSpec page;
  if (vm.count("replay")) page.replays = vm["replay"].as<std::vector<std::string>>();
  if (vm.count("label")) page.labels = vm["label"].as<std::vector<std::string>>();
  page.layout = outputs.layout;
  page.fps = outputs.fps;
  if (auto problem = page.Validate()) throw UsageError(*problem);
  PrintWalkOutputs(outputs, page);
  return 0;
}

}  // namespace gaitopt::app
