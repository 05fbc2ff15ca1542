// The one reader of a gaitopt folder for its figures: what kind of folder it is
// (DetectFolderKind) and what its figures draw, as JSON read through the library's record
// readers (PlotData). scripts/plot.py draws that JSON and reads no record itself; Python's
// gaitopt.plot_data returns it as a dict. Every field is documented in docs/records.md
// ("Plot data").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "results/campaign_plot_data.hpp"

namespace gaitopt::results {

/// The kinds of folder gaitopt writes that have figures, each known by the file that marks it.
enum class RecordKind {
  kCampaign,     ///< manifest.json (gaitopt compare)
  kSweep,        ///< sweep.json (gaitopt sweep)
  kSensitivity,  ///< sensitivity.json (gaitopt sensitivity)
  kReplay,       ///< replay.json (gaitopt replay)
  kCalibration,  ///< calibration.json (gaitopt calibrate)
  kLandscape,    ///< landscape.json (gaitopt landscape)
};

/// "campaign", "sweep", "sensitivity", "replay", "calibration" or "landscape".
std::string RecordKindName(RecordKind kind);

/// The kind of the folder `dir`, by the first of manifest.json, sweep.json, sensitivity.json,
/// replay.json, calibration.json and landscape.json it holds. Throws objective::InputError naming
/// the folder and the kinds expected when it does not exist, is not a folder or holds none of them.
RecordKind DetectFolderKind(const std::string& dir);

/// What the figures of `dir` draw, by its kind: "kind" and "version" (1) first, then a
/// campaign's CampaignPlotData, a sweep's values, per optimizer its median and IQR at each value
/// and each of its campaigns' data, or SensitivityPlotData, ReplayPlotData, CalibrationPlotData,
/// LandscapePlotData.
/// options.only applies to a campaign only (InputError otherwise); options.weighted must be a
/// campaign folder. Throws objective::InputError naming the damaged file or the bad option.
nlohmann::json PlotData(const std::string& dir, const PlotDataOptions& options = {});

}  // namespace gaitopt::results
