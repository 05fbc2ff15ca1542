// Reporters: what turns a campaign's run records into its report files. The runner produces the
// records; reporters read them and write (Google Benchmark's runner/reporter split). The
// campaign runners (experiments/campaign, experiments/external_run) call WriteReports with the
// default reporters and the ones a library user adds (CampaignSpec::reporters).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "results/run_folder.hpp"

namespace gaitopt::results {

// Writes one kind of report of a campaign from its records.
class CampaignReporter {
 public:
  virtual ~CampaignReporter() = default;
  // A short name ("summary", "ioh"), for messages.
  virtual std::string Name() const = 0;
  // Writes the reports of the campaign in `dir` (each file atomically, results/files.hpp); called
  // after every session, so the reports always hold every recorded run. Throws on failure (the
  // campaign is then marked failed and the error reported).
  virtual void Report(const std::string& dir, const ReportSpec& spec,
                      const std::vector<RunRecord>& runs) = 0;
};

// summary.csv, stats.csv, the control comparisons and the two-objective files
// (WriteSummaryFiles).
class SummaryReporter : public CampaignReporter {
 public:
  std::string Name() const override { return "summary"; }
  void Report(const std::string& dir, const ReportSpec& spec,
              const std::vector<RunRecord>& runs) override;
};

// The IOHprofiler export in DIR/ioh/ (ExportIoh), stamped with gaitopt's version.
class IohReporter : public CampaignReporter {
 public:
  explicit IohReporter(std::string version) : version_(std::move(version)) {}
  std::string Name() const override { return "ioh"; }
  void Report(const std::string& dir, const ReportSpec& spec,
              const std::vector<RunRecord>& runs) override;

 private:
  std::string version_;
};

// The reporters of a campaign in `dir`: the summary always; the IOH export when asked for
// (`export_ioh`) or when the folder already holds one (an export made earlier is kept up to date).
std::vector<std::shared_ptr<CampaignReporter>> DefaultReporters(const std::string& dir,
                                                                bool export_ioh,
                                                                const std::string& version);

// Runs every reporter on the campaign in `dir`, in order.
void WriteReports(const std::string& dir, const ReportSpec& spec,
                  const std::vector<RunRecord>& runs,
                  const std::vector<std::shared_ptr<CampaignReporter>>& reporters);

}  // namespace gaitopt::results
