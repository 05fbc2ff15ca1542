// A preset as a recipe: the optimizers, budget and seeds a preset or config file carries beside
// its settings (results::Recipe), applied to a campaign where its command line names none.
#pragma once

#include <string>
#include <vector>

#include "experiments/campaign.hpp"

namespace gaitopt::experiments {

// `spec` with the recipe of the preset or config file `config` (results::ReadRecipe: its
// optimizers, budget and seeds) in every one of those fields that `given` does not name (the
// command line's own win); the fields it took are recorded (CampaignConfig::preset,
// from_preset). A config without a recipe returns `spec` unchanged. InputError for a bad recipe.
CampaignSpec WithRecipe(const std::string& config, CampaignSpec spec,
                        const std::vector<std::string>& given);

}  // namespace gaitopt::experiments
