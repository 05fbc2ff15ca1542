#include "results/best_so_far.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "objective/parse.hpp"
#include "results/record_json.hpp"
#include "results/record_table.hpp"

namespace gaitopt::results {

std::vector<std::pair<long, double>> BestSoFarChanges(const std::vector<double>& best) {
  std::vector<std::pair<long, double>> changes;
  for (size_t i = 0; i < best.size(); ++i) {
    const double v = best[i];
    if (std::isnan(v)) continue;
    if (changes.empty() || changes.back().second != v)
      changes.emplace_back(static_cast<long>(i + 1), v);
  }
  return changes;
}

std::string BestSoFarCsv(const std::vector<std::pair<long, double>>& changes) {
  std::string csv = "evaluation,best_feasible\n";
  for (const auto& [evaluation, value] : changes)
    csv += std::to_string(evaluation) + "," + objective::FormatNumber(value) + "\n";
  return csv;
}

std::vector<double> ReadBestSoFar(const std::string& path, long evaluations) {
  const std::string text = ReadRecordText(path);
  if (text.empty() || text.back() != '\n')
    throw RecordError(path + " is truncated (its last line is incomplete)");
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (line != "evaluation,best_feasible")
    throw RecordError(path + ": the header is '" + line + "': expected evaluation,best_feasible");
  std::vector<double> best(static_cast<size_t>(evaluations),
                           std::numeric_limits<double>::quiet_NaN());
  long previous = 0, row = 1;
  while (std::getline(in, line)) {
    ++row;
    const std::string where = path + " line " + std::to_string(row);
    const auto cells = SplitCells(line);
    const auto evaluation = cells.size() == 2 ? objective::ParseInteger(cells[0]) : std::nullopt;
    const auto value = cells.size() == 2 ? objective::ParseReal(cells[1]) : std::nullopt;
    if (!evaluation || !value || *evaluation <= previous || *evaluation > evaluations) {
      throw RecordError(where + " is '" + line +
                        "': expected EVALUATION,VALUE with EVALUATION in " +
                        std::to_string(previous + 1) + ".." + std::to_string(evaluations));
    }
    // Each row's value holds from its evaluation on, until the next row's.
    std::fill(best.begin() + (*evaluation - 1), best.end(), *value);
    previous = *evaluation;
  }
  return best;
}

}  // namespace gaitopt::results
