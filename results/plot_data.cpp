#include "results/plot_data.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "results/analysis_plot_data.hpp"
#include "results/files.hpp"
#include "results/manifest.hpp"
#include "results/record_json.hpp"
#include "results/record_table.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;
using objective::InputError;
using Json = nlohmann::json;
using V = Json::value_t;

namespace {

// Each kind with the file that marks it, in the order they are looked for.
constexpr std::pair<RecordKind, const char*> kMarkers[] = {
    {RecordKind::kCampaign, "manifest.json"},       {RecordKind::kSweep, "sweep.json"},
    {RecordKind::kSensitivity, "sensitivity.json"}, {RecordKind::kReplay, "replay.json"},
    {RecordKind::kCalibration, "calibration.json"}, {RecordKind::kLandscape, "landscape.json"},
};

std::string ExpectedKinds() {
  std::string text;
  for (size_t i = 0; i < std::size(kMarkers); ++i) {
    text += i == 0 ? "" : i + 1 == std::size(kMarkers) ? " or " : ", ";
    text += RecordKindName(kMarkers[i].first) + " (" + kMarkers[i].second + ")";
  }
  return "expected a gaitopt " + text + " folder";
}

// A sweep: sweep.json's values and optimizers, sweep.csv's median and IQR per (value,
// optimizer), and the plot data of each campaign folder in it with finished runs.
Json SweepPlotData(const std::string& dir) {
  Json data;
  std::vector<std::string> campaigns;
  try {
    const fs::path path = fs::path(dir) / "sweep.json";
    const Json sweep = ReadRecordJson(path);
    std::vector<std::string> values, optimizers;
    for (const auto& v : RecordField(sweep, "values", V::array, path)) {
      if (!v.is_string()) throw RecordError(path.string() + ": values holds " + v.dump());
      values.push_back(v.get<std::string>());
    }
    for (const auto& v : RecordField(sweep, "optimizers", V::array, path)) {
      if (!v.is_string()) throw RecordError(path.string() + ": optimizers holds " + v.dump());
      optimizers.push_back(v.get<std::string>());
    }
    // The values as numbers when every one is one (else the figure spaces them evenly).
    Json numbers = Json::array();
    for (const auto& v : values) {
      const auto number = objective::ParseReal(v);
      if (!number) {
        numbers = Json();
        break;
      }
      numbers.push_back(*number);
    }
    const fs::path csv = fs::path(dir) / "sweep.csv";
    if (!fs::exists(csv))
      throw InputError("'" + dir +
                       "' holds no sweep.csv: the sweep has not finished (rerun the same "
                       "command to resume it)");
    const RecordTable table(csv);
    const size_t value = table.Column("value"), optimizer = table.Column("optimizer"),
                 median = table.Column("median"), q25 = table.Column("q25"),
                 q75 = table.Column("q75");
    Json series = Json::array();
    for (const auto& name : optimizers) {
      Json points = Json::array();
      for (size_t r = 0; r < table.Rows(); ++r) {
        if (table.Text(r, optimizer) != name) continue;
        const auto at = std::find(values.begin(), values.end(), table.Text(r, value));
        if (at == values.end())
          throw RecordError(table.Path() + ": value '" + table.Text(r, value) +
                            "' is not one of sweep.json's values");
        points.push_back({{"index", at - values.begin()},
                          {"median", JsonNumber(table.Number(r, median))},
                          {"q25", JsonNumber(table.Number(r, q25))},
                          {"q75", JsonNumber(table.Number(r, q75))}});
      }
      series.push_back({{"optimizer", name}, {"points", points}});
    }
    std::vector<fs::path> folders;
    for (const auto& entry : fs::directory_iterator(dir))
      if (fs::exists(entry.path() / "manifest.json")) folders.push_back(entry.path());
    std::sort(folders.begin(), folders.end());
    if (folders.empty())
      throw InputError("sweep '" + dir +
                       "' holds no campaign folder (<i>_<value>/manifest.json): expected one "
                       "per swept value");
    for (const auto& folder : folders) campaigns.push_back(folder.string());
    data = {{"kind", "sweep"},
            {"version", 1},
            {"dir", dir},
            {"param", RecordField(sweep, "param", V::string, path)},
            {"objective", RecordField(sweep, "objective", V::string, path)},
            {"maximize", ReadReportSpec(campaigns.front()).sense == objective::Sense::kMaximize},
            {"values", values},
            {"numbers", numbers},
            {"series", series}};
  } catch (const RecordError& e) {
    throw InputError(std::string(e.what()) + ": cannot read the sweep " + dir);
  }
  Json of_campaigns = Json::array();
  for (const auto& campaign : campaigns)
    if (HasFinishedRuns(campaign)) of_campaigns.push_back(CampaignPlotData(campaign));
  data["campaigns"] = of_campaigns;
  return data;
}

}  // namespace

std::string RecordKindName(RecordKind kind) {
  switch (kind) {
    case RecordKind::kCampaign:
      return "campaign";
    case RecordKind::kSweep:
      return "sweep";
    case RecordKind::kSensitivity:
      return "sensitivity";
    case RecordKind::kReplay:
      return "replay";
    case RecordKind::kCalibration:
      return "calibration";
    case RecordKind::kLandscape:
      return "landscape";
  }
  return "unknown";
}

RecordKind DetectFolderKind(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw InputError("'" + dir + "' does not exist: " + ExpectedKinds());
  if (!fs::is_directory(dir, ec))
    throw InputError("'" + dir + "' is not a folder: " + ExpectedKinds());
  for (const auto& [kind, marker] : kMarkers)
    if (fs::exists(fs::path(dir) / marker, ec)) return kind;
  throw InputError("'" + dir +
                   "' is not a gaitopt folder (it holds none of their files): " + ExpectedKinds());
}

Json PlotData(const std::string& dir, const PlotDataOptions& options) {
  const RecordKind kind = DetectFolderKind(dir);
  if (!options.only.empty() && kind != RecordKind::kCampaign)
    throw InputError("optimizers", "", "",
                     "optimizers applies to a campaign folder (manifest.json), not '" + dir +
                         "' (a " + RecordKindName(kind) + " folder)");
  if (options.weighted && !fs::exists(fs::path(*options.weighted) / "manifest.json"))
    throw InputError(
        "weighted", "", "",
        "weighted '" + *options.weighted + "' is not a campaign folder (no manifest.json)");
  switch (kind) {
    case RecordKind::kCampaign:
      return CampaignPlotData(dir, options);
    case RecordKind::kSweep:
      return SweepPlotData(dir);
    case RecordKind::kSensitivity:
      return SensitivityPlotData(dir);
    case RecordKind::kReplay:
      return ReplayPlotData(dir);
    case RecordKind::kCalibration:
      return CalibrationPlotData(dir);
    case RecordKind::kLandscape:
      return LandscapePlotData(dir);
  }
  throw InputError("'" + dir + "': unknown folder kind");
}

}  // namespace gaitopt::results
