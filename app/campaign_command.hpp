// The campaign machinery shared by compare and sweep.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/run_setup.hpp"
#include "results/campaign.hpp"
#include "results/campaign_report.hpp"

namespace gaitopt::app {

// One campaign to run, resolved and validated.
struct CampaignRequest {
  results::CampaignConfig config;
  nlohmann::json config_json;
  ObjectiveChoice choice;
  std::string out;
  int threads = 1;
  bool fresh = false, quiet = false, export_ioh = false;
  std::vector<std::string> command;
};

// Adds every option of compare (with --out).
void AddCampaignOptions(po::options_description& options);
// Resolves the options with explicit KEY=VALUE settings; throws UsageError on bad input.
CampaignRequest ResolveCampaign(const po::variables_map& vm,
                                const std::vector<std::pair<std::string, std::string>>& kv,
                                const std::string& out);
// Decides where the campaign is written (refusing a conflicting one); the existing manifest
// when resuming, null otherwise.
nlohmann::json PrepareCampaignFolder(std::string* out, const nlohmann::json& config, bool fresh);
// Runs (or resumes) the campaign and writes its records; returns the finished runs.
std::vector<results::RunRecord> ExecuteCampaign(CampaignRequest& request,
                                                const objective::Problem& problem);

}  // namespace gaitopt::app
