#include "results/suite_report.hpp"

#include <algorithm>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "results/files.hpp"
#include "results/manifest.hpp"
#include "results/ranked_table.hpp"
#include "results/statistics.hpp"
#include "results/summary_statistics.hpp"

namespace gaitopt::results {

SuiteProblemRecords ReadSuiteProblem(const std::string& name, const std::string& campaign) {
  SuiteProblemRecords p;
  p.name = name;
  p.spec = ReadReportSpec(campaign);
  p.runs = ReadRuns(campaign, p.spec);
  if (p.spec.objectives.size() == 2) std::tie(p.spec, p.runs) = HypervolumeView(p.spec, p.runs);
  return p;
}

std::vector<SuiteCell> SuiteTable(const std::vector<SuiteProblemRecords>& problems) {
  std::vector<SuiteCell> cells;
  for (const auto& p : problems) {
    const std::vector<std::string> ranked = RankedOptimizers(p.spec, p.runs);
    for (size_t k = 0; k < ranked.size(); ++k) {
      const FinalStats stats = SummarizeFinals(p.spec, p.runs, ranked[k]);
      SuiteCell cell{p.name, ranked[k], k + 1, ranked.size(), 0, stats.median, stats.runs};
      cell.normalized_rank =
          ranked.size() > 1 ? static_cast<double>(k) / static_cast<double>(ranked.size() - 1) : 0;
      cells.push_back(cell);
    }
  }
  return cells;
}

std::vector<std::string> CommonOptimizers(const std::vector<SuiteProblemRecords>& problems) {
  std::vector<std::string> common;
  if (problems.empty()) return common;
  for (const auto& name : RankedOptimizers(problems[0].spec, problems[0].runs)) {
    bool everywhere = true;
    for (const auto& p : problems) everywhere = everywhere && !RunsOf(p.runs, name).empty();
    if (everywhere) common.push_back(name);
  }
  return common;
}

std::vector<double> SuiteEcdfFractions() {
  std::vector<double> fractions;
  for (int i = 0; i <= 50; ++i) fractions.push_back(std::pow(10.0, -3.0 + 3.0 * i / 50.0));
  fractions.back() = 1.0;
  return fractions;
}

std::vector<SuiteEcdf> AggregatedEcdf(const std::vector<SuiteProblemRecords>& problems,
                                      const std::vector<std::string>& optimizers) {
  const std::vector<double> fractions = SuiteEcdfFractions();
  std::vector<SuiteEcdf> out;
  for (const auto& name : optimizers) {
    SuiteEcdf ecdf{name, std::vector<double>(fractions.size(), 0.0), 0};
    std::vector<size_t> reached(fractions.size(), 0);
    for (const auto& p : problems) {
      std::vector<long> at;
      for (const double f : fractions) at.push_back(BudgetCheckpoint(p.spec.budget, f));
      for (const RunRecord* r : RunsOf(p.runs, name)) {
        for (const double target : p.spec.targets) {
          const long hit = FirstHit(p.spec, *r, target);
          ++ecdf.triples;
          for (size_t i = 0; i < at.size(); ++i) reached[i] += hit > 0 && hit <= at[i];
        }
      }
    }
    for (size_t i = 0; i < fractions.size(); ++i)
      ecdf.values[i] =
          ecdf.triples ? static_cast<double>(reached[i]) / static_cast<double>(ecdf.triples) : NAN;
    out.push_back(ecdf);
  }
  return out;
}

namespace {

// Ranks 1..n of costs (lower is better), ties sharing their mean rank.
std::vector<double> Ranks(const std::vector<double>& costs) {
  std::vector<size_t> order(costs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return costs[a] < costs[b]; });
  std::vector<double> ranks(costs.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && costs[order[j + 1]] == costs[order[i]]) ++j;
    const double mean = (static_cast<double>(i + 1) + static_cast<double>(j + 1)) / 2.0;
    for (size_t k = i; k <= j; ++k) ranks[order[k]] = mean;
    i = j + 1;
  }
  return ranks;
}

}  // namespace

SuiteFriedman SuiteScores(const std::vector<SuiteProblemRecords>& problems,
                          const std::vector<std::string>& optimizers) {
  SuiteFriedman f;
  f.problems = problems.size();
  f.optimizers = optimizers.size();
  const size_t k = optimizers.size();
  const double n = static_cast<double>(problems.size());
  std::vector<double> rank_sum(k, 0.0), normalized_sum(k, 0.0);
  const std::vector<SuiteCell> cells = SuiteTable(problems);
  for (const auto& p : problems) {
    std::vector<double> costs;
    for (const auto& name : optimizers)
      costs.push_back(ReportCost(p.spec, SummarizeFinals(p.spec, p.runs, name).median));
    const std::vector<double> ranks = Ranks(costs);
    for (size_t j = 0; j < k; ++j) {
      rank_sum[j] += ranks[j];
      for (const auto& c : cells)
        if (c.problem == p.name && c.optimizer == optimizers[j])
          normalized_sum[j] += c.normalized_rank;
    }
  }
  double sum_squares = 0;
  for (size_t j = 0; j < k; ++j) {
    const double mean = n > 0 ? rank_sum[j] / n : NAN;
    f.scores.push_back({optimizers[j], n > 0 ? normalized_sum[j] / n : NAN, mean, NAN, NAN});
    sum_squares += mean * mean;
  }
  const double kd = static_cast<double>(k);
  if (k >= 2 && n >= 1) {
    // Demsar (2006), eq. 1, with the mean ranks R_j.
    f.chi2 = 12.0 * n / (kd * (kd + 1.0)) * (sum_squares - kd * (kd + 1.0) * (kd + 1.0) / 4.0);
    f.chi2 = std::max(0.0, f.chi2);
    f.p = boost::math::gamma_q((kd - 1.0) / 2.0, f.chi2 / 2.0);
  } else {
    f.chi2 = NAN;
    f.p = NAN;
  }
  std::stable_sort(f.scores.begin(), f.scores.end(), [](const SuiteScore& a, const SuiteScore& b) {
    return a.mean_rank < b.mean_rank;
  });
  if (k >= 2 && n >= 1) {
    // Demsar (2006), eq. 2: each against the best, Holm over the k - 1 comparisons.
    const double se = std::sqrt(kd * (kd + 1.0) / (6.0 * n));
    std::vector<double> p;
    for (size_t j = 1; j < k; ++j) {
      const double z = (f.scores[j].mean_rank - f.scores[0].mean_rank) / se;
      p.push_back(std::erfc(std::fabs(z) / std::sqrt(2.0)));
    }
    const std::vector<double> holm = HolmAdjust(p);
    for (size_t j = 1; j < k; ++j) {
      f.scores[j].p = p[j - 1];
      f.scores[j].holm_p = holm[j - 1];
    }
  }
  return f;
}

namespace {

bool IsMine(const std::vector<std::string>& mine, const std::string& name) {
  return std::find(mine.begin(), mine.end(), name) != mine.end();
}

// A number with up to 4 significant digits for the terminal.
std::string Short(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

void WriteSuiteFiles(const std::string& dir, const std::vector<SuiteProblemRecords>& problems,
                     const std::vector<std::string>& mine) {
  std::ostringstream table;
  table << "problem,optimizer,mine,rank,of,normalized_rank,median,runs\n";
  for (const auto& c : SuiteTable(problems)) {
    table << c.problem << "," << c.optimizer << "," << IsMine(mine, c.optimizer) << "," << c.rank
          << "," << c.of << "," << CsvNumber(c.normalized_rank) << "," << CsvNumber(c.median) << ","
          << c.runs << "\n";
  }
  const std::vector<std::string> common = CommonOptimizers(problems);
  const std::vector<double> fractions = SuiteEcdfFractions();
  std::ostringstream ecdf;
  ecdf << "optimizer,fraction,ecdf,triples\n";
  for (const auto& e : AggregatedEcdf(problems, common)) {
    for (size_t i = 0; i < fractions.size(); ++i) {
      ecdf << e.optimizer << "," << CsvNumber(fractions[i]) << "," << CsvNumber(e.values[i]) << ","
           << e.triples << "\n";
    }
  }
  std::ostringstream score;
  score << "optimizer,mine,mean_normalized_rank,mean_rank,p,holm_p,friedman_chi2,friedman_df,"
           "friedman_p,problems\n";
  if (common.size() >= 2) {
    const SuiteFriedman f = SuiteScores(problems, common);
    for (const auto& s : f.scores) {
      score << s.optimizer << "," << IsMine(mine, s.optimizer) << ","
            << CsvNumber(s.mean_normalized_rank) << "," << CsvNumber(s.mean_rank) << ","
            << CsvNumber(s.p) << "," << CsvNumber(s.holm_p) << "," << CsvNumber(f.chi2) << ","
            << f.optimizers - 1 << "," << CsvNumber(f.p) << "," << f.problems << "\n";
    }
  }
  namespace fs = std::filesystem;
  WriteFileAtomically((fs::path(dir) / "suite.csv").string(), table.str());
  WriteFileAtomically((fs::path(dir) / "suite_ecdf.csv").string(), ecdf.str());
  WriteFileAtomically((fs::path(dir) / "suite_score.csv").string(), score.str());
}

std::string SuiteTableText(const std::vector<SuiteProblemRecords>& problems,
                           const std::vector<std::string>& mine) {
  const std::vector<std::string> common = CommonOptimizers(problems);
  const std::vector<SuiteCell> cells = SuiteTable(problems);
  std::ostringstream out;
  char buf[128];
  std::snprintf(buf, sizeof buf, "%-24s", "optimizer");
  out << buf;
  for (const auto& p : problems) {
    std::snprintf(buf, sizeof buf, " %18s", p.name.substr(0, 18).c_str());
    out << buf;
  }
  out << "  mean normalized rank\n";
  const SuiteFriedman f = common.size() >= 2 ? SuiteScores(problems, common) : SuiteFriedman{};
  std::vector<std::string> rows;
  for (const auto& s : f.scores) rows.push_back(s.optimizer);
  for (const auto& name : mine)
    if (std::find(rows.begin(), rows.end(), name) == rows.end()) rows.push_back(name);
  for (const auto& name : rows) {
    std::snprintf(buf, sizeof buf, "%-24s",
                  ((IsMine(mine, name) ? "* " : "  ") + name).substr(0, 24).c_str());
    out << buf;
    double normalized = 0;
    size_t on = 0;
    for (const auto& p : problems) {
      std::string cell = "-";
      for (const auto& c : cells) {
        if (c.problem != p.name || c.optimizer != name) continue;
        cell = std::to_string(c.rank) + "/" + std::to_string(c.of) + " " + Short(c.median);
        normalized += c.normalized_rank;
        ++on;
      }
      std::snprintf(buf, sizeof buf, " %18s", cell.c_str());
      out << buf;
    }
    out << "  " << (on == problems.size() ? Short(normalized / static_cast<double>(on)) : "-")
        << "\n";
  }
  if (common.size() >= 2) {
    out << "Friedman test over " << f.problems << " problems of the " << f.optimizers
        << " optimizers on every one: chi2 = " << Short(f.chi2) << ", df " << f.optimizers - 1
        << ", p = " << Short(f.p) << "; best mean rank " << f.scores[0].optimizer << " ("
        << Short(f.scores[0].mean_rank) << ")";
    std::string decided;
    for (size_t j = 1; j < f.scores.size(); ++j)
      if (f.scores[j].holm_p < 0.05)
        decided += (decided.empty() ? "" : ", ") + f.scores[j].optimizer;
    out << (decided.empty() ? ", better than none after Holm correction (p < 0.05)"
                            : ", better than " + decided + " after Holm correction (p < 0.05)")
        << "\n";
  }
  return out.str();
}

}  // namespace gaitopt::results
