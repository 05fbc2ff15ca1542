#include "results/ranked_table.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "results/files.hpp"
#include "results/summary_statistics.hpp"

namespace gaitopt::results {

std::string SignificantWins(const std::vector<PairStats>& pairs, const std::string& name) {
  std::string wins;
  for (const auto& s : pairs) {
    if (s.p_holm >= 0.05) continue;
    const bool a_better = s.a12 > 0.5;
    if ((s.a == name && a_better) || (s.b == name && !a_better)) {
      const std::string& other = s.a == name ? s.b : s.a;
      char numbers[64];
      std::snprintf(numbers, sizeof numbers, " (p=%.3g, A12=%.2f)", s.p_holm,
                    s.a == name ? s.a12 : 1 - s.a12);
      wins += (wins.empty() ? "" : ", ") + other + numbers;
    }
  }
  return wins;
}

namespace {

struct Row {
  std::string name;
  FinalStats stats;
};

std::vector<Row> RankedRows(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  std::vector<Row> rows;
  for (const auto& name : spec.optimizers) {
    if (!RunsOf(runs, name).empty()) rows.push_back({name, SummarizeFinals(spec, runs, name)});
  }
  std::stable_sort(rows.begin(), rows.end(), [&](const Row& l, const Row& r) {
    return ReportCost(spec, l.stats.median) < ReportCost(spec, r.stats.median);
  });
  return rows;
}

}  // namespace

std::vector<std::string> RankedOptimizers(const ReportSpec& spec,
                                          const std::vector<RunRecord>& runs) {
  std::vector<std::string> names;
  for (const auto& row : RankedRows(spec, runs)) names.push_back(row.name);
  return names;
}

std::string RankedTable(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  const std::vector<Row> rows = RankedRows(spec, runs);
  const auto pairs = Pairwise(spec, runs);
  std::ostringstream out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-4s %-14s %12s %12s %12s %12s %8s  %s\n", "rank", "optimizer",
                "median", "IQR", "best", "worst", "feasible",
                "significantly better than (Holm p < 0.05)");
  out << buf;
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string wins = SignificantWins(pairs, rows[i].name);
    // The wins are appended whole: with a large field they outgrow any fixed buffer.
    const std::string& name = rows[i].name;
    std::snprintf(buf, sizeof buf, "%-4zu ", i + 1);
    out << buf << name << std::string(name.size() < 14 ? 14 - name.size() : 0, ' ');
    std::snprintf(buf, sizeof buf, " %12.6g %12.6g %12.6g %12.6g %5zu/%-2zu  ",
                  rows[i].stats.median, rows[i].stats.iqr, rows[i].stats.best, rows[i].stats.worst,
                  rows[i].stats.feasible, rows[i].stats.runs);
    out << buf << (wins.empty() ? "" : "* ") << wins << "\n";
  }
  return out.str();
}

std::string ControlTable(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                         const std::string& control) {
  const auto pairs = AgainstControl(spec, runs, control);
  const double control_median = SummarizeFinals(spec, runs, control).median;
  std::ostringstream out;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                " (median %.6g) against each other optimizer, Holm over %zu pairs\n",
                control_median, pairs.size());
  out << control << buf;
  std::snprintf(buf, sizeof buf, "%-26s %12s %10s %10s %6s  %s\n", "optimizer", "median", "p",
                "Holm p", "A12", "verdict");
  out << buf;
  for (const auto& s : pairs) {
    const char* verdict = s.p_holm >= 0.05 ? "not significant"
                          : s.a12 > 0.5    ? "control better"
                                           : "control worse";
    std::snprintf(buf, sizeof buf, " %12.6g %10.3g %10.3g %6.2f  %s\n",
                  SummarizeFinals(spec, runs, s.b).median, s.test.p, s.p_holm, s.a12, verdict);
    out << s.b << std::string(s.b.size() < 26 ? 26 - s.b.size() : 0, ' ') << buf;
  }
  return out.str();
}

std::string TargetTableCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                           const std::vector<double>& targets) {
  std::string csv = "optimizer,target,runs,successes,median_evaluations,ert\n";
  for (const auto& name : RankedOptimizers(spec, runs)) {
    const std::vector<const RunRecord*> mine = RunsOf(runs, name);
    std::vector<long> used;
    for (const RunRecord* r : mine) used.push_back(r->evaluations);
    for (const double t : targets) {
      std::vector<long> first;
      for (const RunRecord* r : mine) first.push_back(FirstHit(spec, *r, t));
      const TargetHits hits = SummarizeHits(first, used);
      csv += name + "," + CsvNumber(t) + "," + std::to_string(hits.runs) + "," +
             std::to_string(hits.successes) + "," + CsvNumber(hits.median_evaluations) + "," +
             CsvNumber(hits.ert) + "\n";
    }
  }
  return csv;
}

}  // namespace gaitopt::results
