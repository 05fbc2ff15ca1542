#include "experiments/campaign_folder.hpp"

#include <algorithm>

#include "objective/input_error.hpp"
#include "results/folder_identity.hpp"

namespace gaitopt::experiments {

using results::FolderKind;
using results::PrepareResultFolder;

// The configuration keys that only change the reports (summaries, statistics), not the runs:
// a campaign resumed with other values recomputes its reports from the runs it has.
const char* const kReportingKeys[] = {"targets"};

nlohmann::json CampaignIdentity(nlohmann::json config) {
  if (config.is_object())
    for (const char* key : kReportingKeys) config.erase(key);
  return config;
}

std::optional<std::vector<std::string>> ExtendedOptimizers(const nlohmann::json& recorded,
                                                           const nlohmann::json& extended) {
  if (!recorded.is_object() || !extended.is_object() || recorded == extended) return std::nullopt;
  for (const char* key : {"optimizers", "optimizer_options"})
    if (!recorded.contains(key) || !extended.contains(key)) return std::nullopt;
  // Everything but the optimizers and their options must be the same.
  nlohmann::json old_rest = recorded, new_rest = extended;
  for (auto* rest : {&old_rest, &new_rest}) {
    rest->erase("optimizers");
    rest->erase("optimizer_options");
    rest->erase("variants");
  }
  if (old_rest != new_rest) return std::nullopt;
  const nlohmann::json old_variants = recorded.value("variants", nlohmann::json::object());
  const nlohmann::json new_variants = extended.value("variants", nlohmann::json::object());
  const nlohmann::json& old_names = recorded["optimizers"];
  const nlohmann::json& new_names = extended["optimizers"];
  const nlohmann::json& old_options = recorded["optimizer_options"];
  const nlohmann::json& new_options = extended["optimizer_options"];
  if (!old_names.is_array() || !new_names.is_array() || !old_options.is_object() ||
      !new_options.is_object())
    return std::nullopt;
  for (const auto& name : old_names) {
    if (!name.is_string()) return std::nullopt;
    if (std::find(new_names.begin(), new_names.end(), name) == new_names.end()) return std::nullopt;
    const std::string key = name.get<std::string>();
    if (old_options.value(key, nlohmann::json()) != new_options.value(key, nlohmann::json()))
      return std::nullopt;
    // A recorded variant keeps its base (and an optimizer stays no variant).
    if (old_variants.value(key, nlohmann::json()) != new_variants.value(key, nlohmann::json()))
      return std::nullopt;
  }
  std::vector<std::string> added;
  for (const auto& name : new_names) {
    if (!name.is_string()) return std::nullopt;
    if (std::find(old_names.begin(), old_names.end(), name) == old_names.end())
      added.push_back(name.get<std::string>());
  }
  if (added.empty()) return std::nullopt;  // the same optimizers in another order
  return added;
}

nlohmann::json PrepareCampaignFolder(std::string* out, const nlohmann::json& config, bool fresh,
                                     bool extend, std::vector<std::string>* added) {
  const nlohmann::json identity = CampaignIdentity(config);
  if (added) added->clear();
  const FolderKind kind{
      "campaign", "manifest.json", [&](const nlohmann::json& manifest, const std::string& path) {
        if (!manifest.is_object() || !manifest.contains("config") ||
            !manifest.value("sessions", nlohmann::json()).is_array()) {
          throw objective::InputError(path +
                                      " lacks the config or sessions of a campaign manifest "
                                      "(edited?): the folder is not a readable campaign");
        }
        const nlohmann::json recorded = CampaignIdentity(manifest["config"]);
        const auto extension = ExtendedOptimizers(recorded, identity);
        if (!extension) return recorded;
        std::string names;
        for (const auto& name : *extension) names += (names.empty() ? "" : ", ") + name;
        if (!extend && !fresh) {
          throw objective::InputError(
              "out", "", "",
              "out '" + *out + "' holds a campaign of the same configuration without " + names +
                  " (" + path +
                  "): set `extend` to add their runs to it (keeping the runs it has), `fresh` "
                  "to start afresh next to it, or give another `out`");
        }
        if (!extend) return recorded;  // fresh: a new folder next to it
        if (added) *added = *extension;
        return identity;  // resumed as this campaign
      }};
  // Reporting settings may differ: a resumed campaign recomputes its reports.
  return PrepareResultFolder(out, identity, kind, fresh);
}

}  // namespace gaitopt::experiments
