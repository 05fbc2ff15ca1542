// Shared harness of the campaign-record fuzzers: a small valid campaign folder (sphere, dim 2,
// budget 3, optimizer random, seed 1) in a scratch folder, with one of its files replaced by the
// fuzz input, read back the way resume, plot and the summaries read it.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "results/campaign_report.hpp"
#include "tests/fuzz/fuzz_util.hpp"

namespace gaitopt::fuzz {

inline const char* kManifestText = R"({"config": {"optimizers": ["random"], "budget": 3, "seeds": 1,
 "first_seed": 1, "objective": "sphere", "dimension": 2, "objective_settings": {},
 "optimizer_options": {"random": {"random.batch": "16"}}, "targets": ["1", "0.01"]},
 "sense": "minimize", "status": "complete",
 "sessions": []})";
inline const char* kRunText = R"({"optimizer": "random", "options": {}, "objective": "sphere",
 "dimension": 2, "objective_settings": {}, "seed": 1, "budget": 3, "threads": 1,
 "evaluations": 3, "termination": "budget", "message": "", "best_value": 0.5,
 "best_feasible_value": 0.5, "wall_time_s": 0.001, "evaluation_time_s": 0.0005, "context": {}})";
inline const char* kTraceText =
    "evaluation,value,penalized,best,best_feasible,feasible\n"
    "1,0.75,0.75,0.75,0.75,1\n2,0.5,0.5,0.5,0.5,1\n3,1.25,1.25,0.5,0.5,1\n";
inline const char* kBestText = R"({"objective": "sphere", "x": [0.5, 0.5], "value": 0.5,
 "feasible": true})";

// Which file of the campaign the input replaces.
enum class Record { kManifest, kRun, kTrace, kBest };

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// The scratch campaign folder of this process (in /dev/shm when there is one).
inline const std::filesystem::path& ScratchFolder() {
  namespace fs = std::filesystem;
  static const fs::path root = [] {
    const fs::path shm = "/dev/shm";
    const fs::path base = fs::exists(shm) ? shm : fs::temp_directory_path();
    return base / ("gaitopt-fuzz-" + std::to_string(getpid()));
  }();
  return root;
}

// Writes the campaign with `input` as the chosen record and reads it back; only RecordError
// (naming the damaged file) may come out.
inline void ReadCampaignWith(Record record, const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  const fs::path& root = ScratchFolder();
  const fs::path run_dir = root / "runs" / "random" / "1";
  fs::create_directories(run_dir);
  const std::string input(reinterpret_cast<const char*>(data), size);
  WriteText(root / "manifest.json", record == Record::kManifest ? input : kManifestText);
  WriteText(run_dir / "run.json", record == Record::kRun ? input : kRunText);
  WriteText(run_dir / "trace.csv", record == Record::kTrace ? input : kTraceText);
  WriteText(run_dir / "best.json", record == Record::kBest ? input : kBestText);
  const char* names[] = {"manifest.json", "run.json", "trace.csv", "best.json"};
  try {
    const results::ReportSpec spec = results::ReadReportSpec(root.string());
    const auto runs = results::ReadRuns(root.string(), spec);
    // What summary.csv, stats.csv and the table compute from the records read.
    Expect(runs.size() <= 1, "more runs than folders");
    for (const auto& r : runs)
      Expect(static_cast<long>(r.best_feasible.size()) == r.evaluations,
             "trace rows != evaluations");
    results::SummaryCsv(spec, runs);
    results::StatsCsv(spec, runs);
    results::RankedTable(spec, runs);
  } catch (const results::RecordError& e) {
    const std::string what = e.what();
    Expect(what.find(names[static_cast<int>(record)]) != std::string::npos,
           "error does not name " + std::string(names[static_cast<int>(record)]) + ": " + what);
  } catch (const std::exception& e) {
    Fail(std::string("unexpected exception: ") + e.what());
  }
}

}  // namespace gaitopt::fuzz
