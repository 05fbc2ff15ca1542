#include "results/summary_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "results/run_files.hpp"

namespace gaitopt::results {

namespace {

// Final values of an optimizer's runs in the cost view (for rank statistics).
std::vector<double> FinalCosts(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                               const std::string& name) {
  std::vector<double> costs;
  for (const RunRecord* r : RunsOf(runs, name))
    costs.push_back(ReportCost(spec, r->final_best_feasible));
  return costs;
}

std::string Num(double v) { return CsvNumber(v); }

// Median of finite values with NaN (no feasible point) counted as the worst.
double MedianValue(const ReportSpec& spec, std::vector<double> values) {
  for (auto& v : values) v = ReportCost(spec, v);
  const double c = Quantile(values, 0.5);
  return std::isfinite(c) ? objective::ToCost(spec.sense, c) : std::nan("");
}

}  // namespace

// Cost view of a value: lower is better; a missing (NaN) value is the worst.
double ReportCost(const ReportSpec& spec, double v) {
  if (std::isnan(v)) return INFINITY;
  return objective::ToCost(spec.sense, v);
}

std::vector<const RunRecord*> RunsOf(const std::vector<RunRecord>& runs, const std::string& name) {
  std::vector<const RunRecord*> out;
  for (const auto& r : runs)
    if (r.optimizer == name) out.push_back(&r);
  return out;
}

std::string OptimizersWithRuns(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  std::string names;
  for (const auto& name : spec.optimizers)
    if (!RunsOf(runs, name).empty()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

namespace {

// The pair (a, b) tested on their final values, when both have runs (p_holm left at 1).
std::optional<PairStats> TestPair(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                                  const std::string& a, const std::string& b) {
  const auto ca = FinalCosts(spec, runs, a);
  const auto cb = FinalCosts(spec, runs, b);
  if (ca.empty() || cb.empty()) return std::nullopt;
  PairStats s{a, b, MannWhitneyU(ca, cb)};
  // A12 on costs negated: the probability that a's result is better than b's.
  std::vector<double> na, nb;
  for (double c : ca) na.push_back(-c);
  for (double c : cb) nb.push_back(-c);
  s.a12 = VarghaDelaneyA12(na, nb);
  return s;
}

void SetHolm(std::vector<PairStats>& pairs) {
  std::vector<double> p;
  for (const auto& s : pairs) p.push_back(s.test.p);
  const auto holm = HolmAdjust(p);
  for (size_t k = 0; k < pairs.size(); ++k) pairs[k].p_holm = holm[k];
}

}  // namespace

std::vector<PairStats> Pairwise(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  std::vector<PairStats> pairs;
  for (size_t i = 0; i < spec.optimizers.size(); ++i) {
    for (size_t j = i + 1; j < spec.optimizers.size(); ++j) {
      if (auto s = TestPair(spec, runs, spec.optimizers[i], spec.optimizers[j]))
        pairs.push_back(*s);
    }
  }
  SetHolm(pairs);
  return pairs;
}

std::vector<PairStats> AgainstControl(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                                      const std::string& control) {
  if (std::find(spec.optimizers.begin(), spec.optimizers.end(), control) == spec.optimizers.end() ||
      RunsOf(runs, control).empty()) {
    throw objective::InputError("control '" + control +
                                "' has no runs in this campaign: expected one of " +
                                OptimizersWithRuns(spec, runs));
  }
  std::vector<PairStats> pairs;
  for (const auto& other : spec.optimizers) {
    if (other == control) continue;
    if (auto s = TestPair(spec, runs, control, other)) pairs.push_back(*s);
  }
  SetHolm(pairs);
  return pairs;
}

FinalStats SummarizeFinals(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                           const std::string& optimizer) {
  std::vector<double> finals;
  for (const RunRecord* r : RunsOf(runs, optimizer)) finals.push_back(r->final_best_feasible);
  return SummarizeValues(spec, finals);
}

FinalStats SummarizeValues(const ReportSpec& spec, const std::vector<double>& of_runs) {
  const bool maximize = spec.sense == objective::Sense::kMaximize;
  const double worst = maximize ? -INFINITY : INFINITY;
  std::vector<double> values;
  FinalStats f;
  for (const double v : of_runs) {
    values.push_back(std::isnan(v) ? worst : v);
    f.feasible += !std::isnan(v);
  }
  f.runs = values.size();
  if (values.empty()) return f;
  auto finite = [](double v) { return std::isfinite(v) ? v : std::nan(""); };
  f.median = finite(Quantile(values, 0.5));
  f.q25 = finite(Quantile(values, 0.25));
  f.q75 = finite(Quantile(values, 0.75));
  f.iqr = f.q75 - f.q25;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  f.min = finite(*lo);
  f.max = finite(*hi);
  f.best = maximize ? f.max : f.min;
  f.worst = maximize ? f.min : f.max;
  f.mean = std::nan("");
  if (f.feasible == f.runs) {
    f.mean = 0;
    for (double v : values) f.mean += v / static_cast<double>(f.runs);
  }
  return f;
}

long BudgetCheckpoint(long budget, double fraction) {
  return std::max(1L, static_cast<long>(std::ceil(fraction * static_cast<double>(budget))));
}

double ValueAt(const RunRecord& run, long evaluation) {
  if (run.best_feasible.empty() || evaluation < 1) return std::nan("");
  const size_t at = std::min(static_cast<size_t>(evaluation), run.best_feasible.size());
  return run.best_feasible[at - 1];
}

bool ReachesTarget(const ReportSpec& spec, double value, double target) {
  return !std::isnan(value) && ReportCost(spec, value) <= objective::ToCost(spec.sense, target);
}

long FirstHit(const ReportSpec& spec, const RunRecord& run, double target) {
  for (size_t i = 0; i < run.best_feasible.size(); ++i)
    if (ReachesTarget(spec, run.best_feasible[i], target)) return static_cast<long>(i) + 1;
  return 0;
}

TargetHits SummarizeHits(const std::vector<long>& first_hits,
                         const std::vector<long>& evaluations) {
  TargetHits t;
  t.runs = first_hits.size();
  double spent = 0;
  std::vector<double> hits;
  for (size_t k = 0; k < first_hits.size(); ++k) {
    if (first_hits[k] > 0) {
      ++t.successes;
      hits.push_back(static_cast<double>(first_hits[k]));
      spent += static_cast<double>(first_hits[k]);
    } else {
      spent += static_cast<double>(evaluations[k]);
    }
  }
  t.median_evaluations = hits.empty() ? std::nan("") : Quantile(hits, 0.5);
  // ERT (COCO): evaluations spent by all runs until success or their end, per success.
  t.ert = t.successes ? spent / static_cast<double>(t.successes) : std::nan("");
  return t;
}

std::string SummaryCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  std::ostringstream out;
  out << "optimizer,runs,feasible_runs,median,iqr,q25,q75,min,max,mean";
  for (double f : kBudgetFractions) out << ",best_at_" << static_cast<int>(f * 100) << "pct";
  for (double t : spec.targets) {
    const std::string s = objective::FormatNumber(t);
    out << ",success_" << s << ",median_evals_" << s << ",ert_" << s;
  }
  out << ",median_wall_time_s\n";
  for (const auto& name : spec.optimizers) {
    const auto mine = RunsOf(runs, name);
    if (mine.empty()) continue;
    std::vector<double> walls;
    std::vector<long> used;
    for (const RunRecord* r : mine) {
      walls.push_back(r->wall_time_s);
      used.push_back(r->evaluations);
    }
    const FinalStats st = SummarizeFinals(spec, runs, name);
    out << name << "," << st.runs << "," << st.feasible << "," << Num(st.median) << ","
        << Num(st.iqr) << "," << Num(st.q25) << "," << Num(st.q75) << "," << Num(st.min) << ","
        << Num(st.max) << "," << Num(st.mean);
    for (double f : kBudgetFractions) {
      const long at = BudgetCheckpoint(spec.budget, f);
      std::vector<double> at_checkpoint;
      for (const RunRecord* r : mine) at_checkpoint.push_back(ValueAt(*r, at));
      out << "," << Num(MedianValue(spec, at_checkpoint));
    }
    for (double t : spec.targets) {
      std::vector<long> first_hits;
      for (const RunRecord* r : mine) first_hits.push_back(FirstHit(spec, *r, t));
      const TargetHits hits = SummarizeHits(first_hits, used);
      out << "," << Num(static_cast<double>(hits.successes) / static_cast<double>(hits.runs)) << ","
          << Num(hits.median_evaluations) << "," << Num(hits.ert);
    }
    out << "," << Num(Quantile(walls, 0.5)) << "\n";
  }
  return out.str();
}

namespace {

// stats.csv's columns for these pairs.
std::string PairsCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                     const std::vector<PairStats>& pairs) {
  std::ostringstream out;
  out << "optimizer_a,optimizer_b,n_a,n_b,median_a,median_b,u,p,exact,p_holm,significant,a12,"
         "a12_magnitude,better\n";
  for (const auto& s : pairs) {
    std::vector<double> va, vb;
    for (const RunRecord* r : RunsOf(runs, s.a)) va.push_back(r->final_best_feasible);
    for (const RunRecord* r : RunsOf(runs, s.b)) vb.push_back(r->final_best_feasible);
    const bool significant = s.p_holm < 0.05;
    out << s.a << "," << s.b << "," << va.size() << "," << vb.size() << ","
        << Num(MedianValue(spec, va)) << "," << Num(MedianValue(spec, vb)) << "," << Num(s.test.u)
        << "," << Num(s.test.p) << "," << (s.test.exact ? 1 : 0) << "," << Num(s.p_holm) << ","
        << (significant ? 1 : 0) << "," << Num(s.a12) << "," << A12Magnitude(s.a12) << ","
        << (s.a12 > 0.5   ? s.a
            : s.a12 < 0.5 ? s.b
                          : "")
        << "\n";
  }
  return out.str();
}

}  // namespace

std::string StatsCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  return PairsCsv(spec, runs, Pairwise(spec, runs));
}

std::string ControlCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                       const std::string& control) {
  return PairsCsv(spec, runs, AgainstControl(spec, runs, control));
}

std::string ControlCsvName(const std::string& control) {
  return "stats_vs_" + SafeOptimizerName(control) + ".csv";
}

std::pair<ReportSpec, std::vector<RunRecord>> HypervolumeView(const ReportSpec& spec,
                                                              const std::vector<RunRecord>& runs) {
  ReportSpec view = spec;
  view.sense = objective::Sense::kMaximize;
  view.targets.clear();
  std::vector<RunRecord> copies = runs;
  for (auto& r : copies) {
    r.best_feasible = r.hypervolume;
    r.final_best_feasible = r.final_hypervolume;
  }
  return {view, copies};
}

namespace {

// Per optimizer the final values' runs, median, iqr, q25, q75, min, max of a view.
std::string FinalsCsv(const ReportSpec& view, const std::vector<RunRecord>& copies) {
  std::ostringstream out;
  out << "optimizer,runs,median,iqr,q25,q75,min,max\n";
  for (const auto& name : view.optimizers) {
    const FinalStats st = SummarizeFinals(view, copies, name);
    if (st.runs == 0) continue;
    out << name << "," << st.runs << "," << Num(st.median) << "," << Num(st.iqr) << ","
        << Num(st.q25) << "," << Num(st.q75) << "," << Num(st.min) << "," << Num(st.max) << "\n";
  }
  return out.str();
}

}  // namespace

std::string HypervolumeCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  const auto [view, copies] = HypervolumeView(spec, runs);
  return FinalsCsv(view, copies);
}

std::string HypervolumeStatsCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  const auto [view, copies] = HypervolumeView(spec, runs);
  return StatsCsv(view, copies);
}

std::vector<Costs2> CampaignFront(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  if (spec.objectives.size() != 2) return {};
  const auto reference = objective::ToCosts(spec.objective_senses, spec.reference_point);
  Front2D front({reference[0], reference[1]});
  for (const auto& r : runs)
    for (const Costs2& p : r.final_front) front.Insert(p);
  return front.Points();
}

std::pair<ReportSpec, std::vector<RunRecord>> IgdPlusView(const ReportSpec& spec,
                                                          const std::vector<RunRecord>& runs) {
  const std::vector<Costs2> reference = CampaignFront(spec, runs);
  ReportSpec view = spec;
  view.sense = objective::Sense::kMinimize;
  view.targets.clear();
  std::vector<RunRecord> copies = runs;
  for (auto& r : copies) {
    r.final_best_feasible = IgdPlus2D(r.final_front, reference);
    r.best_feasible.assign(1, r.final_best_feasible);
  }
  return {view, copies};
}

std::string IgdPlusCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  const auto [view, copies] = IgdPlusView(spec, runs);
  return FinalsCsv(view, copies);
}

std::string IgdPlusStatsCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  const auto [view, copies] = IgdPlusView(spec, runs);
  return StatsCsv(view, copies);
}

std::string FrontCsv(const ReportSpec& spec, const std::vector<Costs2>& front) {
  std::ostringstream out;
  out << spec.objectives.at(0) << "," << spec.objectives.at(1) << "\n";
  for (const Costs2& p : front) {
    out << Num(objective::ToCost(spec.objective_senses.at(0), p.f0)) << ","
        << Num(objective::ToCost(spec.objective_senses.at(1), p.f1)) << "\n";
  }
  return out.str();
}

void WriteSummaryFiles(const std::string& dir, const ReportSpec& spec,
                       const std::vector<RunRecord>& runs) {
  WriteFileAtomically(dir + "/summary.csv", SummaryCsv(spec, runs));
  WriteFileAtomically(dir + "/stats.csv", StatsCsv(spec, runs));
  for (const auto& control : spec.controls) {
    if (!RunsOf(runs, control).empty())
      WriteFileAtomically(dir + "/" + ControlCsvName(control), ControlCsv(spec, runs, control));
  }
  if (spec.objectives.size() != 2) return;
  WriteFileAtomically(dir + "/hypervolume.csv", HypervolumeCsv(spec, runs));
  WriteFileAtomically(dir + "/hypervolume_stats.csv", HypervolumeStatsCsv(spec, runs));
  WriteFileAtomically(dir + "/reference_front.csv", FrontCsv(spec, CampaignFront(spec, runs)));
  WriteFileAtomically(dir + "/igd_plus.csv", IgdPlusCsv(spec, runs));
  WriteFileAtomically(dir + "/igd_plus_stats.csv", IgdPlusStatsCsv(spec, runs));
}

}  // namespace gaitopt::results
