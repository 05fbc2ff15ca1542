// Config files (`--config FILE`: a JSON object of settings and optimizer options) and the presets
// that ship (share/gaitopt/data/presets/NAME.json): configurations named by what they are for, such
// as `robust-gait`, the robust-gait recipe of the docs.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace gaitopt::results {

/// The settings a config file's text holds: a JSON object of KEY: value, each value a number
/// (written back as its shortest round-trip text), a string or a boolean ("true"/"false"), in key
/// order; the key "recipe" is the file's recipe (ParseRecipeText), not a setting.
/// objective::InputError naming `path` for text that is not such an object.
std::vector<std::pair<std::string, std::string>> ParseConfigText(const std::string& text,
                                                                 const std::string& path);

/// A preset's recipe: how a campaign runs the configuration as it was found, beyond its settings
/// ("recipe": {"optimizers": "A,B", "budget": N, "seeds": K}, each optional). A command's own
/// --optimizers, --budget and --seeds override it.
struct Recipe {
  std::string optimizers;  // "" when the recipe names none
  long budget = 0;         // 0 when it names none
  int seeds = 0;           // 0 when it names none
  bool Empty() const { return optimizers.empty() && budget == 0 && seeds == 0; }
};

/// The recipe of a config file's text (empty when it has none). InputError naming `path` and the
/// field for a recipe that is not an object of those three, a budget below 1, seeds outside
/// 1..100000 or optimizers that are not a non-empty string.
Recipe ParseRecipeText(const std::string& text, const std::string& path);

/// The recipe of ConfigFilePath(config).
Recipe ReadRecipe(const std::string& config);

/// The presets that ship, sorted by name.
std::vector<std::string> PresetNames();

/// The file a `--config` argument names: `config` itself when it is an existing file, holds a
/// '/' or ends in ".json"; otherwise the shipped preset of that name. InputError (field "config")
/// naming the presets when there is no such preset.
std::string ConfigFilePath(const std::string& config);

/// The settings of ConfigFilePath(config): what `--config` applies (before any `--set`).
std::vector<std::pair<std::string, std::string>> ReadConfig(const std::string& config);

}  // namespace gaitopt::results
