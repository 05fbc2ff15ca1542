#include "results/config_file.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <system_error>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "results/share.hpp"
#include "results/walk_page.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;
using objective::InputError;

std::vector<std::pair<std::string, std::string>> ParseConfigText(const std::string& text,
                                                                 const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // also a number that overflows a double
    throw InputError("config file " + path + " is not valid JSON: " + e.what());
  }
  if (!j.is_object())
    throw InputError("config file " + path + " must hold a JSON object of KEY: value");
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, value] : j.items()) {
    if (key == "recipe") continue;  // ParseRecipeText's
    if (value.is_string()) {
      out.emplace_back(key, value.get<std::string>());
    } else if (value.is_number()) {
      out.emplace_back(key, objective::FormatNumber(value.get<double>()));
    } else if (value.is_boolean()) {
      out.emplace_back(key, value.get<bool>() ? "true" : "false");
    } else {
      throw InputError("config file " + path + ": value of '" + key +
                       "' must be a number, string or boolean, got " + value.dump());
    }
  }
  return out;
}

Recipe ParseRecipeText(const std::string& text, const std::string& path) {
  ParseConfigText(text, path);  // the same checks of the file as a whole
  const nlohmann::json j = nlohmann::json::parse(text);
  Recipe recipe;
  if (!j.contains("recipe")) return recipe;
  const nlohmann::json& r = j["recipe"];
  const auto bad = [&](const std::string& field, const std::string& expected) {
    return InputError("config file " + path + ": recipe." + field + " = " +
                      (r.contains(field) ? r[field].dump() : r.dump()) + " is invalid: expected " +
                      expected);
  };
  if (!r.is_object()) throw bad("", "an object of optimizers, budget and seeds");
  for (const auto& [key, value] : r.items()) {
    if (key == "optimizers") {
      if (!value.is_string() || value.get<std::string>().empty())
        throw bad(key, "the optimizers as text, A,B,...");
      recipe.optimizers = value.get<std::string>();
    } else if (key == "budget") {
      if (!value.is_number_integer() || value.get<long long>() < 1)
        throw bad(key, "an integer >= 1");
      recipe.budget = static_cast<long>(value.get<long long>());
    } else if (key == "seeds") {
      if (!value.is_number_integer() || value.get<long long>() < 1 ||
          value.get<long long>() > 100000)
        throw bad(key, "an integer in 1..100000");
      recipe.seeds = static_cast<int>(value.get<long long>());
    } else {
      throw InputError("config file " + path + ": recipe." + key +
                       " is unknown: expected optimizers, budget or seeds");
    }
  }
  return recipe;
}

Recipe ReadRecipe(const std::string& config) {
  const std::string path = ConfigFilePath(config);
  return ParseRecipeText(ReadTextFile(path, "config file"), path);
}

std::vector<std::string> PresetNames() { return ShippedJsonNames("presets"); }

std::string ConfigFilePath(const std::string& config) {
  std::error_code ec;
  if (NamesAPath(config) || fs::is_regular_file(config, ec)) return config;
  const fs::path preset = fs::path(ShareDir()) / "data" / "presets" / (config + ".json");
  if (fs::is_regular_file(preset, ec)) return preset.string();
  std::string known;
  for (const auto& name : PresetNames()) known += (known.empty() ? "" : ", ") + name;
  throw objective::InputError(
      "config", config, "a file or a preset",
      "config '" + config + "' is neither a file nor a shipped preset: expected a JSON file or " +
          (known.empty() ? "a preset (none ships in " + ShareDir() + "/data/presets)"
                         : "one of the presets " + known));
}

std::vector<std::pair<std::string, std::string>> ReadConfig(const std::string& config) {
  const std::string path = ConfigFilePath(config);
  return ParseConfigText(ReadTextFile(path, "config file"), path);
}

}  // namespace gaitopt::results
