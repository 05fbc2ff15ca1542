// The ranked table reporter: the terminal view of a campaign's records.
#pragma once

#include <string>
#include <vector>

#include "results/run_folder.hpp"
#include "results/summary_statistics.hpp"

namespace gaitopt::results {

// The ranked table for the terminal (by median final value), significant differences marked.
std::string RankedTable(const ReportSpec& spec, const std::vector<RunRecord>& runs);

// The optimizers `name` beats significantly (Holm p < 0.05) among `pairs`, as the ranked tables
// print them: "other (p=..., A12=...), ..."; empty when none.
std::string SignificantWins(const std::vector<PairStats>& pairs, const std::string& name);

}  // namespace gaitopt::results
