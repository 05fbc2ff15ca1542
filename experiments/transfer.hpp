// The transfer report: every run's best gait of a gait campaign walked again on held-out robot
// instances (never used for training), to see whose gaits overfit the simulated robot.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "objective/evaluator.hpp"
#include "objective/input_error.hpp"
#include "results/run_folder.hpp"
#include "results/transfer_records.hpp"

namespace gaitopt::experiments {

// A transfer of a campaign's best gaits: what `gaitopt transfer` says, as values.
struct TransferSpec {
  // A finished or partial gait campaign folder (its finished runs are transferred).
  std::string campaign;
  // Held-out robots N, [1, 10000]: instances sim::kFirstHeldOutInstance + 0 .. N - 1.
  int instances = 50;
  // Threads, 1..256 (the rows do not depend on it).
  int threads = 1;
  // When set (a signal), the work stops after the run in progress is written; RunTransfer then
  // throws Interrupted. Null: never stopped.
  const std::atomic<bool>* stop = nullptr;
  // Walks the gaits instead of a pool of `threads` of its own (e.g. the MPI pool of every rank,
  // to which every robot is declared); the rows do not depend on it.
  objective::Evaluator* evaluator = nullptr;

  // The first problem in words ("instances 0 is out of range ..."), or nullopt when valid.
  std::optional<objective::InputError> Validate() const;
};

// A row of transfer.csv (results/transfer_records, its one writer and reader).
using results::TransferRow;

// Per optimizer, over its runs: the fitness of the best gait on the campaign's robot (median
// over runs), the median over runs of each run's median and worst held-out fitness (a failed
// walk counts as the worst), the share of held-out walks that are feasible.
struct TransferStats {
  std::string optimizer;
  std::size_t runs = 0;
  double nominal = 0, median = 0, worst = 0, feasible_share = 0;
};

// What a transfer left in the campaign folder.
struct TransferOutcome {
  // Every row of transfer.csv (those of earlier sessions included), by run then instance.
  std::vector<TransferRow> rows;
  // Walks simulated by this call, and the ones already in transfer.csv (skipped).
  long simulated = 0, skipped = 0;
  std::vector<TransferStats> stats;
  // The terminal table with the Holm-corrected Mann-Whitney comparisons.
  std::string table;
};

// Walks every finished run's best feasible gait (best.json; the best one when none is feasible)
// on the campaign's robot and held-out robots 1..N, appending the missing rows to
// DIR/transfer.csv (rewritten atomically after each group of runs, so an interrupted transfer
// leaves whole rows and a rerun skips them), then writes DIR/transfer_summary.csv and
// DIR/transfer_stats.csv. The held-out robots are drawn from the campaign's instance ranges
// (objective.instance_*) with instance numbers from sim::kFirstHeldOutInstance on, which no
// training setting reaches (objective.instance and objective.instances stay below it). Throws
// objective::InputError for a campaign that is not a gait campaign, was trained on a held-out
// number, or has no finished run; results::RecordError for a damaged transfer.csv.
TransferOutcome RunTransfer(const TransferSpec& spec);

// Reads DIR/transfer.csv (empty when absent); results::RecordError naming the file for a damaged
// row.
using results::ReadTransferCsv;
// The statistics of rows restricted to held-out robots 1..instances, in `optimizers` order.
std::vector<TransferStats> SummarizeTransfer(const std::vector<std::string>& optimizers,
                                             const std::vector<TransferRow>& rows, int instances);
// The per-run transferred fitness (median held-out fitness, a failed walk the worst) as run
// records, for the pairwise statistics (results::Pairwise, results::StatsCsv) of
// summary_statistics.hpp.
std::vector<results::RunRecord> TransferRecords(const std::vector<TransferRow>& rows,
                                                int instances);
// The terminal table: one line per optimizer by median transferred fitness, significant
// differences (Holm p < 0.05) named.
std::string TransferTable(const results::ReportSpec& spec, const std::vector<TransferStats>& stats,
                          const std::vector<results::RunRecord>& records);

}  // namespace gaitopt::experiments
