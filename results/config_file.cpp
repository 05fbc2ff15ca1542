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
