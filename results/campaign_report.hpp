// What a campaign's records are read with and reported as, in one include: the run folder
// (RecordRun, ReadRun, ReadRuns), the manifest (ReadReportSpec) and the reporters computed from
// the records alone (summary statistics, ranked table, IOHprofiler export).
#pragma once

#include "results/ioh_export.hpp"
#include "results/manifest.hpp"
#include "results/ranked_table.hpp"
#include "results/run_folder.hpp"
#include "results/summary_statistics.hpp"
