// The best-so-far trace of an archived run (best_so_far.csv): the best feasible value at each
// evaluation where it changed, which is all a reference field keeps of a run's trace.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace gaitopt::results {

// run.json's "trace" of an archived run, and the file that holds its trace.
inline constexpr const char* kBestSoFarTrace = "best_so_far";
inline constexpr const char* kBestSoFarFile = "best_so_far.csv";

// The changes of a best-so-far curve (best[i]: after i + 1 evaluations, NaN before the first
// feasible one): (evaluation, value) at the first evaluation of each new value.
std::vector<std::pair<long, double>> BestSoFarChanges(const std::vector<double>& best);

// best_so_far.csv text of the changes: "evaluation,best_feasible", one row per change.
std::string BestSoFarCsv(const std::vector<std::pair<long, double>>& changes);

// Reads best_so_far.csv and expands it to one value per evaluation (1..evaluations): NaN before
// the first row, then each row's value until the next. RecordError naming the file and line when
// it is missing, truncated, or a row is not an evaluation in 1..evaluations after the previous
// one with a number.
std::vector<double> ReadBestSoFar(const std::string& path, long evaluations);

}  // namespace gaitopt::results
