// The ranked table reporter: the terminal view of a campaign's records.
#pragma once

#include <string>
#include <vector>

#include "results/run_folder.hpp"
#include "results/summary_statistics.hpp"

namespace gaitopt::results {

// The optimizers of the spec that have runs, ranked by median final value, best first (ties
// keep the spec's order; a median that is not finite ranks last): the order of RankedTable's
// rows, which the figures and the plot data (plot_data.hpp) follow too.
std::vector<std::string> RankedOptimizers(const ReportSpec& spec,
                                          const std::vector<RunRecord>& runs);

// The ranked table for the terminal (by median final value, RankedOptimizers), significant
// differences marked.
std::string RankedTable(const ReportSpec& spec, const std::vector<RunRecord>& runs);

// The comparisons with a control (AgainstControl) for the terminal: a line with the control's
// median and the number of pairs, then per other optimizer its median, p, Holm p over the k - 1
// pairs, A12 (the control's) and the verdict.
std::string ControlTable(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                         const std::string& control);

// The optimizers `name` beats significantly (Holm p < 0.05) among `pairs`, as the ranked tables
// print them: "other (p=..., A12=...), ..."; empty when none.
std::string SignificantWins(const std::vector<PairStats>& pairs, const std::string& name);

// The fixed-target view at any targets (not the campaign's): CSV rows optimizer, target, runs,
// successes, median_evaluations, ert (SummarizeHits: COCO's ERT), in RankedOptimizers' order.
std::string TargetTableCsv(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                           const std::vector<double>& targets);

}  // namespace gaitopt::results
