// A campaign's transfer.csv (gaitopt transfer): one row per walk of a run's best gait on a robot,
// written and read back here only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gaitopt::results {

// One walk of one run's best gait on one robot: a row of transfer.csv.
struct TransferRow {
  std::string optimizer;
  std::uint64_t seed = 0;
  // 0: the campaign's own (nominal or training) robot; j >= 1: held-out robot j.
  int instance = 0;
  // The robot's instance number (sim::DrawInstance): the campaign's objective.instance for 0,
  // sim::kFirstHeldOutInstance + j - 1 for held-out robot j.
  std::int64_t robot = 0;
  // Fitness (NaN when the walk failed), penalized value, feasibility, height violation (m).
  double value = 0, penalized = 0, violation_m = 0;
  bool feasible = false;
  double distance_m = 0, sway_m = 0, min_height_m = 0;
  std::string failure;
};

// DIR/transfer.csv.
std::string TransferPath(const std::string& campaign);
// DIR/transfer_references.csv: the reference gaits' walks on the same robots, in transfer.csv's
// format, each gait a row group with `optimizer` its label ("manual": Table 1; "paper_table2":
// the paper's GA-optimized gait of Table 2) and seed 0.
std::string TransferReferencesPath(const std::string& campaign);
// The text of transfer.csv: the header, then one row per walk in the order given (numbers in
// round-trip precision, the failure reason without separators).
std::string TransferCsv(const std::vector<TransferRow>& rows);
// Reads DIR/transfer.csv (empty when absent); RecordError naming the file and the line for a
// damaged row.
std::vector<TransferRow> ReadTransferCsv(const std::string& campaign);
// The same for the file at `path` (e.g. TransferReferencesPath(DIR)).
std::vector<TransferRow> ReadTransferRows(const std::string& path);

}  // namespace gaitopt::results
