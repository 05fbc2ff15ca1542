// The IOHprofiler export reporter: a campaign's records in the format IOHanalyzer reads.
#pragma once

#include <string>
#include <vector>

#include "results/run_folder.hpp"

namespace gaitopt::results {

// Writes DIR/ioh/<optimizer>/IOHprofiler_f1_<objective>.info and its data_f1_*/.dat file.
void ExportIoh(const std::string& out, const ReportSpec& spec, const std::vector<RunRecord>& runs,
               const std::string& version);

}  // namespace gaitopt::results
