// gaitopt plot DIR: renders a folder's PNGs: the library reads its records into the plot data
// (results/plot_data), scripts/plot.py draws it (results::Plot).
#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "results/figures.hpp"

namespace gaitopt::app {

int RunPlot(int argc, char** argv) {
  po::options_description options("gaitopt plot options");
  options.add_options()("dir", po::value<std::string>()->required(), "DIR: a campaign folder")(
      "weighted", po::value<std::string>(),
      "a single-objective (gait) campaign folder whose runs' best gaits fronts.png places on the "
      "fronts of the two-objective campaign DIR")(
      "optimizers", po::value<std::string>(),
      "A,B,...: a campaign's plots draw only these optimizers (ranked by median, as "
      "always; for a large field)");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  if (argc < 2) throw UsageError("plot needs a folder: gaitopt plot DIR (see --help)");
  if (!ParseCommandLine(
          argc, argv, options,
          "Usage: gaitopt plot DIR [--weighted SINGLE_OBJECTIVE_CAMPAIGN] [--optimizers A,B,...]\n"
          "Campaign: convergence.png, final.png, ecdf.png (and transfer.png after gaitopt\n"
          "transfer; fronts.png for a two-objective campaign, gait2). Sweep: sweep.png. "
          "Sensitivity:\n"
          "sensitivity_heatmap.png and sensitivity_ranking.png, or morris.png. Replay: gait.png,\n"
          "path.png, joints.png. Calibration: calibration_fit.png, calibration_loss.png. From the\n"
          "folder's files alone.",
          &vm, &positional)) {
    return 0;
  }
  results::PlotSpec spec;
  spec.dir = vm["dir"].as<std::string>();
  if (vm.count("weighted")) spec.weighted = vm["weighted"].as<std::string>();
  if (vm.count("optimizers"))
    spec.only = objective::SplitList(vm["optimizers"].as<std::string>(), "--optimizers");
  try {
    results::Plot(spec);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const objective::InputError*>(&e)) throw;
    std::cerr << "gaitopt: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace gaitopt::app
