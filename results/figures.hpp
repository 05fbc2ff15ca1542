// The figures of a gaitopt folder (campaign, sweep, sensitivity, replay, calibration), drawn by
// the shipped plot script from the folder's records alone.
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

/// Checks the folder before anything is drawn: its kind (manifest.json, sweep.json,
/// sensitivity.json, replay.json or calibration.json), every campaign's records (a damaged run
/// is refused with the file named, never drawn) and `only`. Throws objective::InputError.
void CheckPlotSpec(const PlotSpec& spec);

/// Draws the folder's figures into it (CheckPlotSpec first): convergence.png, final.png,
/// ecdf.png (+ transfer.png, fronts.png) for a campaign, sweep.png, the sensitivity and replay
/// figures, calibration_fit.png and calibration_loss.png. Throws InputError on bad input (also
/// when the script refuses it) and std::runtime_error naming the command when the script fails.
void Plot(const PlotSpec& spec);

}  // namespace gaitopt::results
