// The plot data of a sensitivity, replay, calibration or landscape folder: what their figures
// draw, read from the folder's records (sensitivity.json with sensitivity.csv or morris.csv;
// replay.json, trajectory.csv and steps.csv; fit.csv and trace.csv; landscape.json). Fields:
// docs/records.md ("Plot data").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace gaitopt::results {

/// Kind "sensitivity": the method, the objective, the base point's source, and for oat the
/// parameters with their grid of feasible fitness, for morris mu* and sigma per parameter.
/// Throws objective::InputError naming the damaged file.
nlohmann::json SensitivityPlotData(const std::string& dir);

/// Kind "replay": the walk's source, distance and sway, the body's circumradius, and per
/// trajectory sample the time, the gait step, every body's pose, every joint's target and
/// angle; per gait step its lateral range. Throws objective::InputError naming the damaged file.
nlohmann::json ReplayPlotData(const std::string& dir);

/// Kind "calibration": each fitted quantity's target (a value, a range or a bound), tolerance
/// and simulated value, and the best-so-far loss. Throws objective::InputError naming the
/// damaged file.
nlohmann::json CalibrationPlotData(const std::string& dir);

/// Kind "landscape": the design, points and seeds, the objectives (name, dimension), and per
/// feature (landscape.json's order) each objective's median, q25 and q75 over seeds (null where
/// the feature is not finite). Throws objective::InputError naming the damaged file.
nlohmann::json LandscapePlotData(const std::string& dir);

}  // namespace gaitopt::results
