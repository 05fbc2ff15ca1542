#include "experiments/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <tuple>

#include "experiments/campaign.hpp"
#include "objective/checks.hpp"
#include "objective/evaluator.hpp"
#include "objective/gait_problem.hpp"
#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "objective/parse.hpp"
#include "objective/registry.hpp"
#include "objective/thread_pool.hpp"
#include "results/campaign_report.hpp"
#include "results/ranked_table.hpp"
#include "results/run_files.hpp"
#include "sim/instance.hpp"

namespace gaitopt::experiments {

using results::CsvNumber;
using results::ManifestPath;
using results::Pairwise;
using results::Quantile;
using results::ReadManifest;
using results::ReadReportSpec;
using results::ReadRunBest;
using results::ReadRuns;
using results::RecordError;
using results::ReportCost;
using results::ReportSpec;
using results::RunFolder;
using results::RunRecord;
using results::SignificantWins;
using results::StatsCsv;
using results::WriteFileAtomically;

namespace {

using objective::InputError;

// Median of a run's values with NaN (a failed walk) the worst; NaN when not finite.
double MedianOrNan(std::vector<double> values) {
  for (double& v : values)
    if (std::isnan(v)) v = -INFINITY;
  const double m = Quantile(values, 0.5);
  return std::isfinite(m) ? m : std::nan("");
}

double WorstOrNan(const std::vector<double>& values) {
  double worst = INFINITY;
  for (double v : values) worst = std::isnan(v) ? -INFINITY : std::min(worst, v);
  return std::isfinite(worst) ? worst : std::nan("");
}

using RunKey = std::pair<std::string, std::uint64_t>;

}  // namespace

std::optional<objective::InputError> TransferSpec::Validate() const {
  if (campaign.empty()) {
    return objective::FieldError("campaign", "", "a campaign folder",
                                 " is empty: expected a campaign folder");
  }
  if (instances < 1 || instances > 10000)
    return objective::OutOfRange("instances", std::to_string(instances),
                                 "1..10000 held-out robots");
  if (auto problem = objective::ThreadsError(threads)) return problem;
  return std::nullopt;
}

std::vector<TransferStats> SummarizeTransfer(const std::vector<std::string>& optimizers,
                                             const std::vector<TransferRow>& rows, int instances) {
  std::vector<TransferStats> out;
  for (const auto& name : optimizers) {
    std::map<std::uint64_t, std::vector<double>> held_out;
    std::map<std::uint64_t, double> nominal;
    std::size_t walks = 0, feasible = 0;
    for (const auto& r : rows) {
      if (r.optimizer != name) continue;
      if (r.instance == 0) {
        nominal[r.seed] = r.value;
      } else if (r.instance <= instances) {
        held_out[r.seed].push_back(r.value);
        ++walks;
        feasible += r.feasible ? 1 : 0;
      }
    }
    if (held_out.empty()) continue;
    TransferStats s;
    s.optimizer = name;
    s.runs = held_out.size();
    std::vector<double> nominals, medians, worsts;
    for (const auto& [seed, values] : held_out) {
      nominals.push_back(nominal.count(seed) ? nominal[seed] : std::nan(""));
      medians.push_back(MedianOrNan(values));
      worsts.push_back(WorstOrNan(values));
    }
    s.nominal = MedianOrNan(nominals);
    s.median = MedianOrNan(medians);
    s.worst = MedianOrNan(worsts);
    s.feasible_share = static_cast<double>(feasible) / static_cast<double>(walks);
    out.push_back(s);
  }
  return out;
}

std::vector<RunRecord> TransferRecords(const std::vector<TransferRow>& rows, int instances) {
  std::map<RunKey, std::vector<double>> held_out;
  std::vector<RunKey> order;
  for (const auto& r : rows) {
    if (r.instance < 1 || r.instance > instances) continue;
    const RunKey key{r.optimizer, r.seed};
    if (!held_out.count(key)) order.push_back(key);
    held_out[key].push_back(r.value);
  }
  std::vector<RunRecord> records;
  for (const auto& key : order) {
    RunRecord record;
    record.optimizer = key.first;
    record.seed = key.second;
    record.final_best_feasible = MedianOrNan(held_out[key]);
    records.push_back(record);
  }
  return records;
}

std::string TransferTable(const ReportSpec& spec, const std::vector<TransferStats>& stats,
                          const std::vector<RunRecord>& records) {
  std::vector<TransferStats> rows = stats;
  std::stable_sort(rows.begin(), rows.end(), [&](const TransferStats& l, const TransferStats& r) {
    return ReportCost(spec, l.median) < ReportCost(spec, r.median);
  });
  const auto pairs = Pairwise(spec, records);
  std::ostringstream out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-4s %-14s %4s %10s %10s %10s %9s %9s  %s\n", "rank", "optimizer",
                "runs", "nominal", "median", "worst", "drop", "feasible",
                "better on held-out robots than (Holm p < 0.05)");
  out << buf;
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string wins = SignificantWins(pairs, rows[i].optimizer);
    // The name and the wins are appended whole: a large field outgrows any fixed buffer.
    const std::string& name = rows[i].optimizer;
    std::snprintf(buf, sizeof buf, "%-4zu ", i + 1);
    out << buf << name << std::string(name.size() < 14 ? 14 - name.size() : 0, ' ');
    std::snprintf(buf, sizeof buf, " %4zu %10.4g %10.4g %10.4g %9.4g %8.0f%%  ", rows[i].runs,
                  rows[i].nominal, rows[i].median, rows[i].worst, rows[i].nominal - rows[i].median,
                  100 * rows[i].feasible_share);
    out << buf << (wins.empty() ? "" : "* ") << wins << "\n";
  }
  return out.str();
}

TransferOutcome RunTransfer(const TransferSpec& spec) {
  if (auto problem = spec.Validate()) throw InputError(*problem);
  const std::string& dir = spec.campaign;
  if (!std::filesystem::is_directory(dir))
    throw InputError("campaign '" + dir + "' is not a folder: expected a campaign folder");
  const nlohmann::json manifest = ReadManifest(dir);
  const ReportSpec report = ReadReportSpec(dir);
  const objective::ObjectiveEntry* entry = objective::FindObjective(report.objective);
  if (!entry || !entry->instances || entry->objectives != 1) {
    throw InputError("campaign '" + dir + "' optimizes " + report.objective +
                     ": transfer walks gaits on robots, it needs a gait campaign");
  }
  // The campaign's settings, as recorded.
  objective::GaitSettings settings;
  const nlohmann::json recorded = manifest.value("config", nlohmann::json::object())
                                      .value("objective_settings", nlohmann::json::object());
  for (const auto& [key, value] : recorded.items()) {
    if (!value.is_string())
      throw RecordError(ManifestPath(dir) + ": objective setting " + key + " is not text");
    if (auto problem = objective::ApplySetting(settings, key, value.get<std::string>()))
      throw RecordError(ManifestPath(dir) + ": " + problem->what());
  }
  if (settings.suite.instance >= sim::kFirstHeldOutInstance) {
    throw InputError(
        "campaign '" + dir + "' was trained on objective.instance = " +
        std::to_string(settings.suite.instance) + ", a held-out robot (held-out numbers start at " +
        std::to_string(sim::kFirstHeldOutInstance) + "): its transfer would not be held out");
  }
  const std::vector<RunRecord> runs = ReadRuns(dir, report);
  if (runs.empty()) throw InputError("campaign '" + dir + "' has no finished run to transfer");

  // The campaign's own robot (the nominal one for a robust campaign) and the held-out ones, all
  // normalized by the nominal robot's manual gait.
  objective::GaitSettings own = settings;
  own.suite.robust = objective::RobustMode::kNone;
  std::vector<std::unique_ptr<objective::GaitProblem>> robots;
  robots.push_back(std::make_unique<objective::GaitProblem>(objective::MakeGaitProblem(own)));
  for (int j = 1; j <= spec.instances; ++j) {
    objective::GaitSettings held_out = own;
    held_out.suite.instance = sim::kFirstHeldOutInstance + j - 1;
    robots.push_back(
        std::make_unique<objective::GaitProblem>(held_out, robots.front()->ManualWalk()));
  }

  objective::Evaluator* evaluator = spec.evaluator;
  std::optional<objective::ThreadPool> own_pool;
  if (!evaluator) evaluator = &own_pool.emplace(spec.threads);
  // Every robot declared by its settings, so that other ranks rebuild it (destroyed first).
  std::vector<std::unique_ptr<objective::DeclaredProblem>> declared;
  if (spec.evaluator) {
    for (const auto& robot : robots) {
      const objective::ObjectiveSpec built_from = objective::ResolveObjective(
          report.objective, std::nullopt, robot->RecordedSettings(), nullptr);
      declared.push_back(
          std::make_unique<objective::DeclaredProblem>(*spec.evaluator, *robot, built_from));
    }
  }

  TransferOutcome outcome;
  std::vector<TransferRow> rows = ReadTransferCsv(dir);
  std::map<std::tuple<std::string, std::uint64_t, int>, bool> have;
  for (const auto& r : rows) have[{r.optimizer, r.seed, r.instance}] = true;
  std::map<std::string, std::size_t> rank;
  for (std::size_t i = 0; i < report.optimizers.size(); ++i) rank[report.optimizers[i]] = i;
  // Runs in groups of at least two walks per worker (one run unless the workers are many), each
  // group's walks one batch over the robots; one atomic rewrite of transfer.csv per group.
  const std::size_t group_walks = 2 * static_cast<std::size_t>(evaluator->Workers());
  std::size_t next = 0;
  while (next < runs.size()) {
    std::vector<const objective::Problem*> problems;
    std::vector<std::vector<double>> xs;
    std::vector<TransferRow> fresh;
    while (next < runs.size() && problems.size() < group_walks) {
      const RunRecord& run = runs[next++];
      std::vector<int> missing;
      for (int j = 0; j <= spec.instances; ++j) {
        if (have.count({run.optimizer, run.seed, j})) {
          ++outcome.skipped;
        } else {
          missing.push_back(j);
        }
      }
      if (missing.empty()) continue;
      if (problems.empty() && spec.stop && spec.stop->load()) {
        throw Interrupted(
            "interrupted: transfer.csv holds every finished run's rows; rerun the "
            "same command to resume",
            0, 0);
      }
      const std::vector<double> x = ReadRunBest(RunFolder(dir, run.optimizer, run.seed));
      for (int j : missing) {
        problems.push_back(robots[j].get());
        xs.push_back(x);
        TransferRow r;
        r.optimizer = run.optimizer;
        r.seed = run.seed;
        r.instance = j;
        r.robot = robots[j]->Settings().suite.instance;
        fresh.push_back(r);
      }
    }
    if (problems.empty()) break;
    const std::vector<objective::Evaluation> walks = evaluator->EvaluateEach(problems, xs);
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      const objective::Evaluation& e = walks[i];
      TransferRow& r = fresh[i];
      r.value = e.value;
      r.penalized = e.penalized;
      r.feasible = e.feasible;
      r.violation_m = e.constraints.at(0);
      r.distance_m = e.metrics.at(2);
      r.sway_m = e.metrics.at(3);
      r.min_height_m = e.metrics.at(4);
      r.failure = e.failure;
      have[{r.optimizer, r.seed, r.instance}] = true;
      rows.push_back(std::move(r));
    }
    outcome.simulated += static_cast<long>(fresh.size());
    // By optimizer (the campaign's order), seed, instance.
    std::stable_sort(rows.begin(), rows.end(), [&](const TransferRow& a, const TransferRow& b) {
      const std::size_t ra = rank.count(a.optimizer) ? rank[a.optimizer] : rank.size();
      const std::size_t rb = rank.count(b.optimizer) ? rank[b.optimizer] : rank.size();
      return std::tie(ra, a.optimizer, a.seed, a.instance) <
             std::tie(rb, b.optimizer, b.seed, b.instance);
    });
    WriteFileAtomically(results::TransferPath(dir), results::TransferCsv(rows));
  }
  outcome.rows = rows;
  outcome.stats = SummarizeTransfer(report.optimizers, rows, spec.instances);
  const std::vector<RunRecord> records = TransferRecords(rows, spec.instances);
  outcome.table = TransferTable(report, outcome.stats, records);
  std::ostringstream summary;
  summary << "optimizer,runs,instances,nominal_median,heldout_median,heldout_worst_median,"
             "feasible_share\n";
  for (const auto& s : outcome.stats) {
    summary << s.optimizer << "," << s.runs << "," << spec.instances << "," << CsvNumber(s.nominal)
            << "," << CsvNumber(s.median) << "," << CsvNumber(s.worst) << ","
            << CsvNumber(s.feasible_share) << "\n";
  }
  WriteFileAtomically(dir + "/transfer_summary.csv", summary.str());
  WriteFileAtomically(dir + "/transfer_stats.csv", StatsCsv(report, records));
  return outcome;
}

}  // namespace gaitopt::experiments
