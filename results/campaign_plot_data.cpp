#include "results/campaign_plot_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "objective/parse.hpp"
#include "objective/problem.hpp"
#include "results/files.hpp"
#include "results/manifest.hpp"
#include "results/ranked_table.hpp"
#include "results/record_json.hpp"
#include "results/report_plot_data.hpp"
#include "results/run_folder.hpp"
#include "results/statistics.hpp"
#include "results/summary_statistics.hpp"
#include "results/transfer_records.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;
using objective::InputError;
using Json = nlohmann::json;
using V = Json::value_t;

namespace {

// A campaign's damaged record is bad input to a reader: InputError naming the file.
[[noreturn]] void Damaged(const std::string& dir, const RecordError& e) {
  throw InputError(std::string(e.what()) + ": cannot read the campaign " + dir +
                   " (resume it with the same command to redo damaged runs)");
}

Json RunData(const std::string& dir, const ReportSpec& spec, const RunRecord& r) {
  Json run = {{"seed", r.seed},
              {"folder", RunFolder(dir, r.optimizer, r.seed)},
              {"evaluations", r.evaluations},
              {"best", JsonNumber(r.final_best_feasible)},
              {"trace", TracePoints(r.best_feasible)}};
  if (spec.objectives.size() == 2) {
    std::vector<RunRecord::FeasiblePoint> front = r.feasible_front;
    std::stable_sort(front.begin(), front.end(),
                     [](const auto& a, const auto& b) { return a.f0 < b.f0; });
    Json points = Json::array();
    for (const auto& p : front)
      points.push_back(Json::array({JsonNumber(p.f0), JsonNumber(p.f1), JsonNumber(p.value)}));
    run["front"] = points;
    run["hypervolume"] = JsonNumber(r.final_hypervolume);
  }
  return run;
}

// The two objectives, the reference front and gaits, and eq. (2)'s iso-fitness slope.
Json TwoObjectiveData(const fs::path& path, const Json& manifest, const ReportSpec& spec,
                      const std::vector<RunRecord>& runs) {
  Json objectives = Json::array();
  for (size_t i = 0; i < 2; ++i) {
    objectives.push_back({{"name", spec.objectives[i]},
                          {"maximize", spec.objective_senses[i] == objective::Sense::kMaximize},
                          {"reference", JsonNumber(spec.reference_point[i])}});
  }
  Json front = Json::array();
  for (const Costs2& p : CampaignFront(spec, runs)) {
    front.push_back(Json::array({JsonNumber(objective::ToCost(spec.objective_senses[0], p.f0)),
                                 JsonNumber(objective::ToCost(spec.objective_senses[1], p.f1))}));
  }
  Json gaits = Json::object();
  if (manifest.contains("reference_gaits")) {
    for (const auto& [name, gait] :
         RecordField(manifest, "reference_gaits", V::object, path).items()) {
      if (!gait.is_object())
        throw RecordError(path.string() + ": reference_gaits." + name + " holds " + gait.dump());
      Json point = Json::array();
      for (const auto& objective : spec.objectives) {
        const auto it = gait.find(objective);
        if (it == gait.end() || it->is_null()) break;
        if (!it->is_number())
          throw RecordError(path.string() + ": reference_gaits." + name + "." + objective +
                            " holds " + it->dump());
        point.push_back(it->get<double>());
      }
      if (point.size() == 2) gaits[name] = point;
    }
  }
  Json data = {{"objectives", objectives}, {"reference_front", front}, {"reference_gaits", gaits}};
  if (manifest.contains("weighted_sum")) {
    // Eq. (2) is linear in (distance, sway): its iso-fitness lines have this slope (sway per
    // metre of distance).
    const Json& ws = RecordField(manifest, "weighted_sum", V::object, path);
    auto number = [&](const char* key) {
      return RecordField(ws, key, V::number_float, path).get<double>();
    };
    const double w = number("w");
    const double slope = (w / ((number("k_du") - number("k_dl")) * number("d_m"))) /
                         ((1 - w) / ((number("k_su") - number("k_sl")) * number("s_m")));
    data["iso_fitness_slope"] = JsonNumber(slope);
  }
  return data;
}

// The best feasible points of a single-objective campaign's runs in the two objectives' terms
// (best.json's metrics named as the objectives).
Json WeightedData(const std::string& weighted, const ReportSpec& two_objective) {
  std::vector<RunRecord> runs;
  try {
    runs = ReadRuns(weighted, ReadReportSpec(weighted));
  } catch (const RecordError& e) {
    Damaged(weighted, e);
  }
  Json points = Json::array();
  std::set<std::string> optimizers;
  for (const RunRecord& r : runs) {
    if (!r.best_point_feasible) continue;
    Json point = Json::array();
    for (const auto& name : two_objective.objectives) {
      const auto it = r.best_point_metrics.find(name);
      if (it == r.best_point_metrics.end() || !std::isfinite(it->second)) break;
      point.push_back(it->second);
    }
    if (point.size() != 2) continue;
    points.push_back(point);
    optimizers.insert(r.optimizer);
  }
  fs::path name = fs::path(weighted).lexically_normal();
  if (!name.has_filename()) name = name.parent_path();
  return {{"dir", weighted},
          {"label", name.filename().string()},
          {"optimizers", optimizers.size()},
          {"points", points}};
}

// transfer.csv per optimizer (in the file's order) and run (by seed): the best gait's value on
// the campaign's robot and on each held-out robot; and the reference gaits of
// transfer_references.csv: their value on the campaign's robot and median held-out value (a
// failed walk the worst). Null when there are no held-out walks.
Json TransferData(const std::vector<TransferRow>& rows,
                  const std::vector<TransferRow>& references) {
  using Key = std::pair<std::string, std::uint64_t>;
  std::vector<std::string> names;
  std::map<Key, double> nominal;
  std::map<Key, std::vector<const TransferRow*>> held;
  for (const TransferRow& r : rows) {
    if (std::find(names.begin(), names.end(), r.optimizer) == names.end())
      names.push_back(r.optimizer);
    if (r.instance == 0)
      nominal[{r.optimizer, r.seed}] = r.value;
    else
      held[{r.optimizer, r.seed}].push_back(&r);
  }
  size_t instances = 0;
  for (const auto& [key, walks] : held) instances = std::max(instances, walks.size());
  Json optimizers = Json::array();
  for (const auto& name : names) {
    Json runs = Json::array();
    size_t walks = 0, feasible = 0;
    for (const auto& [key, of_run] : held) {
      if (key.first != name) continue;
      Json values = Json::array();
      for (const TransferRow* r : of_run) {
        values.push_back(JsonNumber(r->value));
        ++walks;
        feasible += r->feasible ? 1 : 0;
      }
      const auto own = nominal.find(key);
      runs.push_back({{"seed", key.second},
                      {"nominal", own == nominal.end() ? Json() : JsonNumber(own->second)},
                      {"held_out", values}});
    }
    if (runs.empty()) continue;
    optimizers.push_back(
        {{"name", name},
         {"feasible_share", static_cast<double>(feasible) / static_cast<double>(walks)},
         {"runs", runs}});
  }
  if (optimizers.empty()) return Json();
  Json gaits = Json::array();
  for (const char* name : {"manual", "paper_table2"}) {
    Json home;
    std::vector<double> held_out;
    size_t feasible = 0;
    for (const TransferRow& r : references) {
      if (r.optimizer != name) continue;
      if (r.instance == 0) {
        home = JsonNumber(r.value);
      } else if (r.instance <= static_cast<int>(instances)) {
        held_out.push_back(std::isnan(r.value) ? -INFINITY : r.value);
        feasible += r.feasible ? 1 : 0;
      }
    }
    if (held_out.empty()) continue;
    const double median = Quantile(held_out, 0.5);
    gaits.push_back(
        {{"name", name},
         {"nominal", home},
         {"held_out_median", std::isfinite(median) ? JsonNumber(median) : Json()},
         {"feasible_share", static_cast<double>(feasible) / static_cast<double>(held_out.size())}});
  }
  return {{"instances", instances}, {"optimizers", optimizers}, {"references", gaits}};
}

}  // namespace

Json TracePoints(const std::vector<double>& curve) {
  Json points = Json::array();
  double previous = std::nan("");
  for (size_t i = 0; i < curve.size(); ++i) {
    const double v = curve[i];
    const bool same = std::isnan(v) ? std::isnan(previous) : v == previous;
    if (!same) points.push_back(Json::array({static_cast<long>(i + 1), JsonNumber(v)}));
    previous = v;
  }
  return points;
}

bool HasFinishedRuns(const std::string& dir) {
  try {
    for (const auto& name : ReportedOptimizers(ReadManifest(dir), ManifestPath(dir)))
      if (!FinishedSeeds(dir, name).empty()) return true;
  } catch (const RecordError& e) {
    Damaged(dir, e);
  }
  return false;
}

Json CampaignPlotData(const std::string& dir, const PlotDataOptions& options) {
  const fs::path path = ManifestPath(dir);
  ReportSpec spec;
  std::vector<RunRecord> runs;
  Json manifest;
  std::vector<std::string> configured;
  long long seeds = 0;
  std::vector<TransferRow> transfer, transfer_references;
  try {
    spec = ReadReportSpec(dir);
    manifest = ReadRecordJson(path);
    const Json& config = RecordField(manifest, "config", V::object, path);
    seeds = RecordField(config, "seeds", V::number_integer, path).get<long long>();
    for (const auto& name : RecordField(config, "optimizers", V::array, path))
      configured.push_back(name.get<std::string>());
    runs = ReadRuns(dir, spec);
    transfer = ReadTransferCsv(dir);
    transfer_references = ReadTransferRows(TransferReferencesPath(dir));
  } catch (const RecordError& e) {
    Damaged(dir, e);
  }
  std::vector<std::string> names = RankedOptimizers(spec, runs);
  const size_t with_runs = names.size();
  if (!options.only.empty()) {
    objective::CheckNoRepeats(options.only, "optimizers");
    for (const auto& name : options.only) {
      if (!RunsOf(runs, name).empty()) continue;
      const std::string some = OptimizersWithRuns(spec, runs);
      throw InputError("optimizers", "", "",
                       "optimizers item '" + name + "' has no finished runs in " + dir +
                           ": expected some of " +
                           (some.empty() ? "(none has finished runs yet)" : some));
    }
    names.erase(std::remove_if(names.begin(), names.end(),
                               [&](const std::string& name) {
                                 return std::find(options.only.begin(), options.only.end(), name) ==
                                        options.only.end();
                               }),
                names.end());
  }
  Json optimizers = Json::array();
  for (const auto& name : names) {
    Json of_name = Json::array();
    for (const RunRecord* r : RunsOf(runs, name)) of_name.push_back(RunData(dir, spec, *r));
    const FinalStats stats = SummarizeFinals(spec, runs, name);
    optimizers.push_back(
        {{"name", name},
         {"external", std::find(configured.begin(), configured.end(), name) == configured.end()},
         {"median", JsonNumber(stats.median)},
         {"feasible_runs", stats.feasible},
         {"runs", of_name}});
  }
  long recorded = 0;
  for (const RunRecord& r : runs)
    recorded += std::find(configured.begin(), configured.end(), r.optimizer) != configured.end();
  const Json status = manifest.value("status", Json());
  Json data = {{"kind", "campaign"},
               {"version", 1},
               {"dir", dir},
               {"objective", spec.objective},
               {"dimension", spec.dimension},
               {"budget", spec.budget},
               {"seeds", seeds},
               {"maximize", spec.sense == objective::Sense::kMaximize},
               {"targets", spec.targets},
               {"objectives", spec.objectives.empty() ? 1 : spec.objectives.size()},
               {"status", status.is_string() ? status.get<std::string>() : "unknown"},
               {"runs_recorded", recorded},
               {"runs_expected", static_cast<long long>(configured.size()) * seeds},
               {"optimizers_with_runs", with_runs},
               {"subset", !options.only.empty()},
               {"optimizers", optimizers}};
  try {
    if (spec.objectives.size() == 2) {
      data["two_objective"] = TwoObjectiveData(path, manifest, spec, runs);
      if (options.weighted) data["weighted"] = WeightedData(*options.weighted, spec);
    }
  } catch (const RecordError& e) {
    Damaged(dir, e);
  }
  if (Json t = TransferData(transfer, transfer_references); !t.is_null()) data["transfer"] = t;
  // Lines the figures draw beside the curves: only those the objective's settings determine.
  Json lines = Json::array();
  try {
    for (const auto& line : objective::ReferenceLines(spec.objective, spec.objective_settings))
      lines.push_back({{"label", line.label}, {"value", JsonNumber(line.value)}});
  } catch (const InputError& e) {
    Damaged(dir, RecordError(path.string() + ": config.objective_settings: " + e.what()));
  }
  data["reference_lines"] = lines;
  AddReportCurves(spec, runs, data);
  return data;
}

}  // namespace gaitopt::results
