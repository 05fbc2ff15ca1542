// The figures of a gaitopt folder (campaign, sweep, sensitivity, replay, calibration), drawn by
// the shipped plot script from the folder's plot data (plot_data.hpp): the library reads the
// records, the script only draws.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gaitopt::results {

/// What to draw.
struct PlotSpec {
  /// A campaign, sweep, sensitivity, replay or calibration folder.
  std::string dir;
  /// A single-objective gait campaign whose runs' best gaits a two-objective campaign's
  /// fronts.png places on its fronts; nullopt: none.
  std::optional<std::string> weighted;
  /// A campaign's plots draw only these optimizers (each with finished runs); empty: all.
  std::vector<std::string> only;
};

/// Draws the folder's figures into it: reads and checks its plot data (the folder's kind, every
/// record the figures draw, `only` and `weighted`), writes it to a temporary file in the folder
/// (plot_data.N.json.tmp.PID, removed afterwards) and runs the plot script on that file alone:
/// convergence.png, final.png, ecdf.png (+ transfer.png, fronts.png) for a campaign, sweep.png, the
/// sensitivity and replay figures, calibration_fit.png and calibration_loss.png. Throws InputError
/// on bad input (also when the script refuses it), WriteError when the folder is not writable and
/// std::runtime_error naming the command when the script fails.
void Plot(const PlotSpec& spec);

}  // namespace gaitopt::results
