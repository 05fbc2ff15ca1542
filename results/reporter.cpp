#include "results/reporter.hpp"

#include <filesystem>
#include <utility>

#include "results/ioh_export.hpp"
#include "results/summary_statistics.hpp"

namespace gaitopt::results {

void SummaryReporter::Report(const std::string& dir, const ReportSpec& spec,
                             const std::vector<RunRecord>& runs) {
  WriteSummaryFiles(dir, spec, runs);
}

void IohReporter::Report(const std::string& dir, const ReportSpec& spec,
                         const std::vector<RunRecord>& runs) {
  ExportIoh(dir, spec, runs, version_);
}

std::vector<std::shared_ptr<CampaignReporter>> DefaultReporters(const std::string& dir,
                                                                bool export_ioh,
                                                                const std::string& version) {
  std::vector<std::shared_ptr<CampaignReporter>> reporters = {std::make_shared<SummaryReporter>()};
  if (export_ioh || std::filesystem::exists(std::filesystem::path(dir) / "ioh"))
    reporters.push_back(std::make_shared<IohReporter>(version));
  return reporters;
}

void WriteReports(const std::string& dir, const ReportSpec& spec,
                  const std::vector<RunRecord>& runs,
                  const std::vector<std::shared_ptr<CampaignReporter>>& reporters) {
  for (const auto& reporter : reporters) reporter->Report(dir, spec, runs);
}

}  // namespace gaitopt::results
