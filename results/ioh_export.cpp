#include "results/ioh_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "results/run_files.hpp"
#include "results/run_folder.hpp"
#include "results/summary_statistics.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;

void ExportIoh(const std::string& out, const ReportSpec& spec, const std::vector<RunRecord>& runs,
               const std::string& version) {
  // The layout of IOHexperimenter's v1 Analyzer logger (include/ioh/logger/analyzer.hpp) with
  // its default old data format: a double-quoted .info header, maximization = "T"/"F", run
  // entries ", instance:evaluations|best", and five space-separated .dat columns with the
  // header repeated for every run. gaitopt records best-so-far feasible values only, so
  // "current f(x)" is the improving value on improvement rows and None (IOHexperimenter's
  // missing value) on the closing row; af(x)+b equals f(x) (no transformation). Every run is
  // exported: one that never found a feasible value has only its closing row, with the worst
  // value as its best-so-far (-inf when maximizing, inf when minimizing: the starting best of
  // IOHexperimenter, its problem's initial_objective_value, printed as fmt prints it), so that
  // IOHanalyzer's success rates and ERT count it as summary.csv does.
  const bool maximize = spec.sense == objective::Sense::kMaximize;
  for (const auto& name : spec.optimizers) {
    const std::vector<const RunRecord*> mine = RunsOf(runs, name);
    if (mine.empty()) continue;
    const fs::path dir = fs::path(out) / "ioh" / SafeOptimizerName(name);
    const std::string data_dir = "data_f1_" + spec.objective;
    const std::string dat_name = "IOHprofiler_f1_DIM" + std::to_string(spec.dimension) + ".dat";
    fs::create_directories(dir / data_dir);
    std::ostringstream dat, info;
    info << "suite = \"gaitopt\", funcId = 1, funcName = \"" << spec.objective
         << "\", DIM = " << spec.dimension << ", maximization = \"" << (maximize ? 'T' : 'F')
         << "\", algId = \"" << name << "\", algInfo = \"gaitopt " << version
         << ", best feasible value"
         << (spec.variants.count(name) ? ", a variant of " + spec.variants.at(name) : "")
         << "\"\n%\n"
         << data_dir << "/" << dat_name;
    for (const RunRecord* r : mine) {
      dat << "\"function evaluation\" \"current f(x)\" \"best-so-far f(x)\" \"current af(x)+b\" "
             "\"best af(x)+b\"\n";
      double last = maximize ? -INFINITY : INFINITY;
      long last_row = 0;
      for (size_t i = 0; i < r->best_feasible.size(); ++i) {
        const double v = r->best_feasible[i];
        if (std::isnan(v) || v == last) continue;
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
