// Reading a campaign's run files back, and what is computed from them alone: summary.csv,
// stats.csv, the ranked table and the IOHprofiler export.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "objective/problem.hpp"

namespace gaitopt::results {

// One finished run, as read from its files.
struct RunRecord {
  std::string optimizer;
  std::uint64_t seed = 0;
  long evaluations = 0;
  double wall_time_s = 0;
  std::string termination;
  // best_feasible[i]: best feasible value after i + 1 evaluations (NaN before the first).
  std::vector<double> best_feasible;
  // Final best feasible value (NaN when the run found none).
  double final_best_feasible = 0;
  // Part of wall_time_s spent inside the objective's evaluations.
  double evaluation_time_s = 0;
};

// What the report needs to know about the campaign (from manifest.json).
struct ReportSpec {
  std::vector<std::string> optimizers;
  long budget = 0;
  objective::Sense sense = objective::Sense::kMaximize;
  std::string objective;
  int dimension = 0;
  std::vector<double> targets;
};

// A damaged or inconsistent campaign record; the message names the file and what is wrong.
class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads DIR/manifest.json's configuration. Throws RecordError naming the file when it is
// missing, not JSON, or lacks a field.
ReportSpec ReadReportSpec(const std::string& out);
// Reads and checks the finished run of (optimizer, seed) in `folder`: run.json valid JSON with
// this optimizer, seed, budget, objective and dimension and at most `budget` evaluations;
// trace.csv complete (header, one whole row per evaluation, numbered, last line ended); best.json
// valid for the objective. Throws RecordError naming the damaged file: no half-written run is
// ever returned.
RunRecord ReadRun(const std::string& folder, const ReportSpec& spec, const std::string& optimizer,
                  std::uint64_t seed);
// Seeds of the optimizer's run folders that hold a run.json (finished runs), ascending.
std::vector<std::uint64_t> FinishedSeeds(const std::string& out, const std::string& optimizer);
// Reads every finished run (run.json present) of the campaign in DIR with ReadRun.
std::vector<RunRecord> ReadRuns(const std::string& out, const ReportSpec& spec);

// Statistics of one optimizer's final best feasible values. A run without a feasible point
// counts as the worst possible value (-inf when maximizing, +inf when minimizing); a statistic
// that is not finite is NaN, and the mean needs every run feasible.
struct FinalStats {
  size_t runs = 0, feasible = 0;
  double median = 0, q25 = 0, q75 = 0, iqr = 0, min = 0, max = 0, mean = 0;
  // min/max in the problem's sense.
  double best = 0, worst = 0;
};
FinalStats SummarizeFinals(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                           const std::string& optimizer);

// Per-optimizer summary table (CSV text); see README for the columns.
std::string SummaryCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs);
// Pairwise two-sided Mann-Whitney U on the final best feasible values, Holm-corrected, A12.
std::string StatsCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs);
// The ranked table for the terminal, significant differences marked.
std::string RankedTable(const ReportSpec& spec, const std::vector<RunRecord>& runs);
// Writes DIR/ioh/<optimizer>/IOHprofiler_f1_<objective>.info and its data_f1_*/.dat file.
void ExportIoh(const std::string& out, const ReportSpec& spec, const std::vector<RunRecord>& runs,
               const std::string& version);

}  // namespace gaitopt::results
