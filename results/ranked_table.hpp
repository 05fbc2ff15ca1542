// The ranked table reporter: the terminal view of a campaign's records.
#pragma once

#include <string>
#include <vector>

#include "results/run_folder.hpp"

namespace gaitopt::results {

// The ranked table for the terminal (by median final value), significant differences marked.
std::string RankedTable(const ReportSpec& spec, const std::vector<RunRecord>& runs);

}  // namespace gaitopt::results
