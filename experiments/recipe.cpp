#include "experiments/recipe.hpp"

#include <algorithm>

#include "objective/parse.hpp"
#include "results/config_file.hpp"

namespace gaitopt::experiments {

CampaignSpec WithRecipe(const std::string& config, CampaignSpec spec,
                        const std::vector<std::string>& given) {
  const results::Recipe recipe = results::ReadRecipe(config);
  const auto free = [&](const char* field) {
    return std::find(given.begin(), given.end(), field) == given.end();
  };
  std::vector<std::string> taken;
  if (!recipe.optimizers.empty() && free("optimizers")) {
    spec.optimizers = objective::SplitList(recipe.optimizers, "optimizers");
    taken.push_back("optimizers");
  }
  if (recipe.budget > 0 && free("budget")) {
    spec.budget = recipe.budget;
    taken.push_back("budget");
  }
  if (recipe.seeds > 0 && free("seeds")) {
    spec.seeds = recipe.seeds;
    taken.push_back("seeds");
  }
  if (!taken.empty()) {
    spec.preset = config;
    spec.from_preset = taken;
  }
  return spec;
}

}  // namespace gaitopt::experiments
