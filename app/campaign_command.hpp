// The options shared by compare and sweep, and the campaign's progress display.
#pragma once

#include <string>

#include "app/cli.hpp"
#include "experiments/campaign.hpp"

namespace gaitopt::app {

// Adds every option of compare (with --out).
void AddCampaignOptions(po::options_description& options);
// The campaign the options describe (checked by experiments::RunCampaign); throws UsageError on
// what only the command line can get wrong (a malformed list or number).
experiments::CampaignSpec CampaignSpecFrom(const po::variables_map& vm,
                                           const std::vector<std::string>& command);

}  // namespace gaitopt::app
