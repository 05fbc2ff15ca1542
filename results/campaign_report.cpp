#include "results/campaign_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "objective/objective_factory.hpp"
#include "objective/parse.hpp"
#include "results/campaign.hpp"
#include "results/external_run.hpp"
#include "results/run_files.hpp"
#include "results/statistics.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;

namespace {

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path.string() + " is missing or not readable");
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

nlohmann::json ReadJson(const fs::path& path) {
  const std::string text = ReadText(path);
  if (text.empty()) throw RecordError(path.string() + " is empty");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw RecordError(path.string() + " is not valid JSON: " + e.what());
  }
}

// A field of a record, of the expected JSON type; RecordError naming the file otherwise.
const nlohmann::json& Field(const nlohmann::json& j, const char* key, nlohmann::json::value_t type,
                            const fs::path& path) {
  using V = nlohmann::json::value_t;
  const auto it = j.is_object() ? j.find(key) : j.end();
  bool ok = it != j.end();
  if (ok) {
    const V t = it->type();
    if (type == V::number_float) {
      ok = it->is_number();
    } else if (type == V::number_unsigned) {
      ok = it->is_number_unsigned() || (t == V::number_integer && it->get<long long>() >= 0);
    } else if (type == V::number_integer) {
      ok = it->is_number_integer();
    } else {
      ok = t == type;
    }
  }
  if (!ok) {
    throw RecordError(path.string() + ": field '" + key + "' is missing or of the wrong type" +
                      (it != j.end() ? " (" + it->dump() + ")" : ""));
  }
  return *it;
}

// Splits one CSV line (no quoting is ever written by gaitopt).
std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// Cost view of a value: lower is better; a missing (NaN) value is the worst.
double Cost(const ReportSpec& spec, double v) {
  if (std::isnan(v)) return INFINITY;
  return objective::ToCost(spec.sense, v);
}

std::vector<const RunRecord*> RunsOf(const std::vector<RunRecord>& runs, const std::string& name) {
  std::vector<const RunRecord*> out;
  for (const auto& r : runs)
    if (r.optimizer == name) out.push_back(&r);
  return out;
}

// Final values of an optimizer's runs in the cost view (for rank statistics).
std::vector<double> FinalCosts(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                               const std::string& name) {
  std::vector<double> costs;
  for (const RunRecord* r : RunsOf(runs, name)) costs.push_back(Cost(spec, r->final_best_feasible));
  return costs;
}

bool Reached(const ReportSpec& spec, double value, double target) {
  return !std::isnan(value) && Cost(spec, value) <= objective::ToCost(spec.sense, target);
}

std::string Num(double v) { return CsvNumber(v); }

struct PairStats {
  std::string a, b;
  MannWhitney test;
  double p_holm = 1, a12 = 0.5;
};

std::vector<PairStats> Pairwise(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  std::vector<PairStats> pairs;
  for (size_t i = 0; i < spec.optimizers.size(); ++i) {
    for (size_t j = i + 1; j < spec.optimizers.size(); ++j) {
      const auto ca = FinalCosts(spec, runs, spec.optimizers[i]);
      const auto cb = FinalCosts(spec, runs, spec.optimizers[j]);
      if (ca.empty() || cb.empty()) continue;
      PairStats s{spec.optimizers[i], spec.optimizers[j], MannWhitneyU(ca, cb)};
      // A12 on costs negated: the probability that a's result is better than b's.
      std::vector<double> na, nb;
      for (double c : ca) na.push_back(-c);
      for (double c : cb) nb.push_back(-c);
      s.a12 = VarghaDelaneyA12(na, nb);
      pairs.push_back(s);
    }
  }
  std::vector<double> p;
  for (const auto& s : pairs) p.push_back(s.test.p);
  const auto holm = HolmAdjust(p);
  for (size_t k = 0; k < pairs.size(); ++k) pairs[k].p_holm = holm[k];
  return pairs;
}

// Median of finite values with NaN (no feasible point) counted as the worst.
double MedianValue(const ReportSpec& spec, std::vector<double> values) {
  for (auto& v : values) v = Cost(spec, v);
  const double c = Quantile(values, 0.5);
  return std::isfinite(c) ? objective::ToCost(spec.sense, c) : std::nan("");
}

}  // namespace

ReportSpec ReadReportSpec(const std::string& out) {
  using V = nlohmann::json::value_t;
  const fs::path path = fs::path(out) / "manifest.json";
  const nlohmann::json manifest = ReadJson(path);
  const nlohmann::json& c = Field(manifest, "config", V::object, path);
  ReportSpec spec;
  for (const auto& name : Field(c, "optimizers", V::array, path)) {
    // Names become folder names: registry names and A>B chains only (no path separators).
    if (!name.is_string() || name.get<std::string>().empty() ||
        name.get<std::string>().find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
            "0123456789_->.") != std::string::npos)
      throw RecordError(path.string() + ": config.optimizers holds " + name.dump());
    spec.optimizers.push_back(name.get<std::string>());
  }
  if (spec.optimizers.empty()) throw RecordError(path.string() + ": config.optimizers is empty");
  spec.optimizers = ReportedOptimizers(manifest);  // the external runs after the built-in ones
  spec.budget = Field(c, "budget", V::number_integer, path).get<long>();
  if (spec.budget < 1) throw RecordError(path.string() + ": config.budget is not >= 1");
  spec.objective = Field(c, "objective", V::string, path).get<std::string>();
  const long long dimension = Field(c, "dimension", V::number_integer, path).get<long long>();
  if (dimension < 1 || dimension > 100000)
    throw RecordError(path.string() + ": config.dimension is not in 1..100000");
  spec.dimension = static_cast<int>(dimension);
  const auto sense = manifest.contains("sense") && manifest["sense"].is_string()
                         ? objective::ParseSense(manifest["sense"].get<std::string>())
                         : std::nullopt;
  if (!sense) {
    throw RecordError(path.string() +
                      " records no sense (maximize or minimize): it was written by an "
                      "older gaitopt; rerun the same command to resume it and record it");
  }
  spec.sense = *sense;
  for (const auto& t : Field(c, "targets", V::array, path)) {
    const auto v = t.is_string() ? objective::ParseReal(t.get<std::string>()) : std::nullopt;
    if (!v) throw RecordError(path.string() + ": config.targets holds " + t.dump());
    spec.targets.push_back(*v);
  }
  return spec;
}

ReportSpec ReportSpecOf(const CampaignConfig& config, objective::Sense sense) {
  ReportSpec spec;
  spec.optimizers = config.optimizers;
  spec.budget = config.budget;
  spec.objective = config.objective;
  spec.dimension = config.dimension;
  spec.sense = sense;
  spec.targets = config.targets;
  return spec;
}

RunRecord ReadRun(const std::string& folder, const ReportSpec& spec, const std::string& optimizer,
                  std::uint64_t seed) {
  using V = nlohmann::json::value_t;
  const fs::path dir(folder);
  const fs::path run_path = dir / "run.json";
  const nlohmann::json run = ReadJson(run_path);
  RunRecord r;
  r.optimizer = optimizer;
  r.seed = seed;
  const auto recorded_optimizer = Field(run, "optimizer", V::string, run_path).get<std::string>();
  if (recorded_optimizer != optimizer) {
    throw RecordError(run_path.string() + ": optimizer '" + recorded_optimizer + "', expected '" +
                      optimizer + "' (the folder's)");
  }
  const auto recorded_seed = Field(run, "seed", V::number_unsigned, run_path).get<std::uint64_t>();
  if (recorded_seed != seed) {
    throw RecordError(run_path.string() + ": seed " + std::to_string(recorded_seed) +
                      ", expected " + std::to_string(seed) + " (the folder's)");
  }
  const long budget = Field(run, "budget", V::number_integer, run_path).get<long>();
  if (budget != spec.budget) {
    throw RecordError(run_path.string() + ": budget " + std::to_string(budget) +
                      " differs from manifest.json's " + std::to_string(spec.budget));
  }
  if (Field(run, "dimension", V::number_integer, run_path).get<long long>() != spec.dimension ||
      Field(run, "objective", V::string, run_path).get<std::string>() != spec.objective) {
    throw RecordError(run_path.string() + ": objective or dimension differs from manifest.json's");
  }
  r.evaluations = Field(run, "evaluations", V::number_integer, run_path).get<long>();
  if (r.evaluations < 0 || r.evaluations > spec.budget) {
    throw RecordError(run_path.string() + ": evaluations " + std::to_string(r.evaluations) +
                      " is not in 0.." + std::to_string(spec.budget));
  }
  r.wall_time_s = Field(run, "wall_time_s", V::number_float, run_path).get<double>();
  r.evaluation_time_s =
      run.contains("evaluation_time_s")
          ? Field(run, "evaluation_time_s", V::number_float, run_path).get<double>()
          : 0.0;
  r.termination = Field(run, "termination", V::string, run_path).get<std::string>();

  // trace.csv: the header, then exactly one complete row per evaluation, numbered 1, 2, ...
  const fs::path trace_path = dir / "trace.csv";
  const std::string trace = ReadText(trace_path);
  if (trace.empty() || trace.back() != '\n')
    throw RecordError(trace_path.string() + " is truncated (its last line is incomplete)");
  std::istringstream in(trace);
  std::string line;
  std::getline(in, line);
  const auto header = SplitCsv(line);
  if (header.size() < 6 || header[0] != "evaluation")
    throw RecordError(trace_path.string() + ": the header line is not a trace's");
  const size_t column = static_cast<size_t>(
      std::find(header.begin(), header.end(), "best_feasible") - header.begin());
  if (column == header.size())
    throw RecordError(trace_path.string() + ": the header has no best_feasible column");
  long row = 0;
  while (std::getline(in, line)) {
    ++row;
    const std::string where = trace_path.string() + " line " + std::to_string(row + 1);
    const auto cells = SplitCsv(line);
    if (cells.size() != header.size()) {
      throw RecordError(where + " has " + std::to_string(cells.size()) + " cells: expected " +
                        std::to_string(header.size()));
    }
    const auto index = objective::ParseInteger(cells[0]);
    if (!index || *index != row)
      throw RecordError(where + ": evaluation '" + cells[0] + "', expected " + std::to_string(row));
    const std::string& cell = cells[column];
    const auto v = cell.empty() ? std::optional<double>(std::nan("")) : objective::ParseReal(cell);
    if (!v) throw RecordError(where + ": best_feasible '" + cell + "' is not a number");
    r.best_feasible.push_back(*v);
  }
  if (row != r.evaluations) {
    throw RecordError(trace_path.string() + " has " + std::to_string(row) + " rows but " +
                      run_path.string() + " counts " + std::to_string(r.evaluations) +
                      " evaluations");
  }
  r.final_best_feasible = r.best_feasible.empty() ? std::nan("") : r.best_feasible.back();

  // best.json: written before run.json, so a complete run has it.
  const fs::path best_path = dir / "best.json";
  const nlohmann::json best = ReadJson(best_path);
  if (Field(best, "objective", V::string, best_path).get<std::string>() != spec.objective)
    throw RecordError(best_path.string() + ": objective differs from manifest.json's");
  if (best.contains("x")) {
    const auto& x = Field(best, "x", V::array, best_path);
    if (static_cast<long long>(x.size()) != spec.dimension)
      throw RecordError(best_path.string() + ": x has " + std::to_string(x.size()) +
                        " values, expected " + std::to_string(spec.dimension));
    for (const auto& v : x)
      if (!v.is_number()) throw RecordError(best_path.string() + ": x holds " + v.dump());
  }
  return r;
}

std::vector<std::uint64_t> FinishedSeeds(const std::string& out, const std::string& optimizer) {
  const fs::path dir = fs::path(RunFolder(out, optimizer, 0)).parent_path();
  std::vector<std::uint64_t> seeds;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return seeds;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    // Run folders are named by their seed alone; anything else is not a run.
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.size() > 20 ||
        name.find_first_not_of("0123456789") != std::string::npos)
      continue;
    if (!fs::exists(entry.path() / "run.json")) continue;  // unfinished: not a record
    if (const auto seed = objective::ParseInteger(name); seed && *seed >= 0)
      seeds.push_back(static_cast<std::uint64_t>(*seed));
  }
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

std::vector<RunRecord> ReadRuns(const std::string& out, const ReportSpec& spec) {
  std::vector<RunRecord> runs;
  for (const auto& name : spec.optimizers)
    for (std::uint64_t seed : FinishedSeeds(out, name))
      runs.push_back(ReadRun(RunFolder(out, name, seed), spec, name, seed));
  return runs;
}

FinalStats SummarizeFinals(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                           const std::string& optimizer) {
  const bool maximize = spec.sense == objective::Sense::kMaximize;
  const double worst = maximize ? -INFINITY : INFINITY;
  std::vector<double> values;
  FinalStats f;
  for (const RunRecord* r : RunsOf(runs, optimizer)) {
    const double v = r->final_best_feasible;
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

std::string SummaryCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  const double fractions[] = {0.1, 0.25, 0.5, 1.0};
  std::ostringstream out;
  out << "optimizer,runs,feasible_runs,median,iqr,q25,q75,min,max,mean";
  for (double f : fractions) out << ",best_at_" << static_cast<int>(f * 100) << "pct";
  for (double t : spec.targets) {
    const std::string s = objective::FormatNumber(t);
    out << ",success_" << s << ",median_evals_" << s << ",ert_" << s;
  }
  out << ",median_wall_time_s\n";
  for (const auto& name : spec.optimizers) {
    const auto mine = RunsOf(runs, name);
    if (mine.empty()) continue;
    std::vector<double> walls;
    for (const RunRecord* r : mine) walls.push_back(r->wall_time_s);
    const FinalStats st = SummarizeFinals(spec, runs, name);
    out << name << "," << st.runs << "," << st.feasible << "," << Num(st.median) << ","
        << Num(st.iqr) << "," << Num(st.q25) << "," << Num(st.q75) << "," << Num(st.min) << ","
        << Num(st.max) << "," << Num(st.mean);
    for (double f : fractions) {
      const long at =
          std::max(1L, static_cast<long>(std::ceil(f * static_cast<double>(spec.budget))));
      std::vector<double> at_checkpoint;
      for (const RunRecord* r : mine)
        at_checkpoint.push_back(
            r->best_feasible.empty()
                ? std::nan("")
                : r->best_feasible[std::min<size_t>(at, r->best_feasible.size()) - 1]);
      out << "," << Num(MedianValue(spec, at_checkpoint));
    }
    for (double t : spec.targets) {
      long successes = 0;
      double spent = 0;
      std::vector<double> hits;
      for (const RunRecord* r : mine) {
        long hit = 0;
        for (size_t i = 0; i < r->best_feasible.size(); ++i) {
          if (Reached(spec, r->best_feasible[i], t)) {
            hit = static_cast<long>(i) + 1;
            break;
          }
        }
        if (hit) {
          ++successes;
          hits.push_back(static_cast<double>(hit));
          spent += static_cast<double>(hit);
        } else {
          spent += static_cast<double>(r->evaluations);
        }
      }
      // ERT (COCO): evaluations spent by all runs until success or their end, per success.
      out << "," << Num(static_cast<double>(successes) / static_cast<double>(mine.size())) << ","
          << (hits.empty() ? "" : Num(Quantile(hits, 0.5))) << ","
          << (successes ? Num(spent / static_cast<double>(successes)) : "");
    }
    out << "," << Num(Quantile(walls, 0.5)) << "\n";
  }
  return out.str();
}

std::string StatsCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  std::ostringstream out;
  out << "optimizer_a,optimizer_b,n_a,n_b,median_a,median_b,u,p,exact,p_holm,significant,a12,"
         "a12_magnitude,better\n";
  for (const auto& s : Pairwise(spec, runs)) {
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

std::string RankedTable(const ReportSpec& spec, const std::vector<RunRecord>& runs) {
  struct Row {
    std::string name;
    FinalStats stats;
  };
  std::vector<Row> rows;
  for (const auto& name : spec.optimizers) {
    if (!RunsOf(runs, name).empty()) rows.push_back({name, SummarizeFinals(spec, runs, name)});
  }
  std::stable_sort(rows.begin(), rows.end(), [&](const Row& l, const Row& r) {
    return Cost(spec, l.stats.median) < Cost(spec, r.stats.median);
  });
  const auto pairs = Pairwise(spec, runs);
  std::ostringstream out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-4s %-14s %12s %12s %12s %12s %8s  %s\n", "rank", "optimizer",
                "median", "IQR", "best", "worst", "feasible",
                "significantly better than (Holm p < 0.05)");
  out << buf;
  for (size_t i = 0; i < rows.size(); ++i) {
    std::string wins;
    for (const auto& s : pairs) {
      if (s.p_holm >= 0.05) continue;
      const bool a_better = s.a12 > 0.5;
      if ((s.a == rows[i].name && a_better) || (s.b == rows[i].name && !a_better)) {
        const std::string& other = s.a == rows[i].name ? s.b : s.a;
        char item[128];
        std::snprintf(item, sizeof item, "%s%s (p=%.3g, A12=%.2f)", wins.empty() ? "" : ", ",
                      other.c_str(), s.p_holm, s.a == rows[i].name ? s.a12 : 1 - s.a12);
        wins += item;
      }
    }
    std::snprintf(buf, sizeof buf, "%-4zu %-14s %12.6g %12.6g %12.6g %12.6g %5zu/%-2zu  %s%s\n",
                  i + 1, rows[i].name.c_str(), rows[i].stats.median, rows[i].stats.iqr,
                  rows[i].stats.best, rows[i].stats.worst, rows[i].stats.feasible,
                  rows[i].stats.runs, wins.empty() ? "" : "* ", wins.c_str());
    out << buf;
  }
  return out.str();
}

void ExportIoh(const std::string& out, const ReportSpec& spec, const std::vector<RunRecord>& runs,
               const std::string& version) {
  // The layout of IOHexperimenter's v1 Analyzer logger (include/ioh/logger/analyzer.hpp) with
  // its default old data format: a double-quoted .info header, maximization = "T"/"F", run
  // entries ", instance:evaluations|best", and five space-separated .dat columns with the
  // header repeated for every run. gaitopt records best-so-far feasible values only, so
  // "current f(x)" is the improving value on improvement rows and None (IOHexperimenter's
  // missing value) on the closing row; af(x)+b equals f(x) (no transformation).
  const bool maximize = spec.sense == objective::Sense::kMaximize;
  for (const auto& name : spec.optimizers) {
    std::vector<const RunRecord*> mine;
    // A run without a feasible value has no best to report (IOHexperimenter logs none).
    for (const RunRecord* r : RunsOf(runs, name))
      if (!std::isnan(r->final_best_feasible)) mine.push_back(r);
    if (mine.empty()) continue;
    std::string safe = name;
    std::replace(safe.begin(), safe.end(), '>', '+');
    const fs::path dir = fs::path(out) / "ioh" / safe;
    const std::string data_dir = "data_f1_" + spec.objective;
    const std::string dat_name = "IOHprofiler_f1_DIM" + std::to_string(spec.dimension) + ".dat";
    fs::create_directories(dir / data_dir);
    std::ostringstream dat, info;
    info << "suite = \"gaitopt\", funcId = 1, funcName = \"" << spec.objective
         << "\", DIM = " << spec.dimension << ", maximization = \"" << (maximize ? 'T' : 'F')
         << "\", algId = \"" << name << "\", algInfo = \"gaitopt " << version
         << ", best feasible value\"\n%\n"
         << data_dir << "/" << dat_name;
    for (const RunRecord* r : mine) {
      dat << "\"function evaluation\" \"current f(x)\" \"best-so-far f(x)\" \"current af(x)+b\" "
             "\"best af(x)+b\"\n";
      double last = std::nan("");
      long last_row = 0;
      for (size_t i = 0; i < r->best_feasible.size(); ++i) {
        const double v = r->best_feasible[i];
        if (std::isnan(v) || (!std::isnan(last) && v == last)) continue;
        char row[160];
        std::snprintf(row, sizeof row, "%zu %.10e %.10e %.10e %.10e\n", i + 1, v, v, v, v);
        dat << row;
        last = v;
        last_row = static_cast<long>(i) + 1;
      }
      if (last_row != r->evaluations) {
        char row[160];
        std::snprintf(row, sizeof row, "%ld None %.10e None %.10e\n", r->evaluations, last, last);
        dat << row;
      }
      char item[96];
      std::snprintf(item, sizeof item, ", 1:%ld|%.10e", r->evaluations, last);
      info << item;
    }
    info << "\n";
    WriteFileAtomically((dir / data_dir / dat_name).string(), dat.str());
    WriteFileAtomically((dir / ("IOHprofiler_f1_" + spec.objective + ".info")).string(),
                        info.str());
  }
}

}  // namespace gaitopt::results
